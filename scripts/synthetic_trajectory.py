#!/usr/bin/env python3
"""Expands a joint-space waypoint table into a controller-style joint log (data/robot/synthetic/).

Input: a CSV of waypoints, one per line, `t, q1, ..., q6` (seconds, radians; `#` lines are
comments). Between consecutive waypoints every joint follows the minimum-jerk profile
q(u) = q_a + (q_b - q_a)(10u^3 - 15u^4 + 6u^5), u = (t - t_a)/(t_b - t_a) (Flash & Hogan 1985),
so the robot starts and ends each segment at rest with zero acceleration; two equal waypoints
make a dwell. Output: the same format as the real UR5 logs' log_q_actual.csv (`t, q1..q6`, no
header), sampled at 125 Hz like the UR controller. Nothing here is recorded: the trajectories are
synthetic.

Usage: scripts/synthetic_trajectory.py WAYPOINTS.csv OUT.csv
"""
import sys

RATE_HZ = 125.0


def read_waypoints(path):
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            values = [float(v) for v in line.split(",")]
            if len(values) != 7:
                sys.exit(f"{path}:{number}: expected t and six joint angles, got {len(values)} numbers")
            if rows and values[0] <= rows[-1][0]:
                sys.exit(f"{path}:{number}: waypoint times must increase")
            rows.append(values)
    if len(rows) < 2:
        sys.exit(f"{path}: need at least two waypoints")
    return rows


def min_jerk(u):
    return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)


def expand(rows):
    t0, t1 = rows[0][0], rows[-1][0]
    out = []
    n = int((t1 - t0) * RATE_HZ + 1e-9)
    times = [t0 + i / RATE_HZ for i in range(n + 1)]
    if times[-1] < t1 - 1e-9:
        times.append(t1)  # the last waypoint itself
    segment = 0
    for t in times:
        while segment + 2 < len(rows) and t > rows[segment + 1][0]:
            segment += 1
        a, b = rows[segment], rows[segment + 1]
        u = min(1.0, max(0.0, (t - a[0]) / (b[0] - a[0])))
        s = min_jerk(u)
        out.append([t] + [qa + (qb - qa) * s for qa, qb in zip(a[1:], b[1:])])
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    samples = expand(read_waypoints(sys.argv[1]))
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        for row in samples:
            f.write(", ".join(f"{v:.6f}" for v in row) + "\n")


if __name__ == "__main__":
    main()
