#!/usr/bin/env python3
"""Per-frame cost of Monitor.process called from Python against the C++ cycle (not in ctest).

For every bundled scenario, the same camera frames go three ways through a fresh monitor over the
same robot sweep, interleaved over ROUNDS rounds (the VM's speed drifts):
  cpp     Monitor::process in a C++ loop, each call timed with steady_clock (sweepwatch._time_process)
  frame   Monitor.process(frame) from Python, each call timed with time.perf_counter_ns
  arrays  Monitor.process(t, joints, confidence) with NumPy rows, timed the same way
and the overhead per call is also read directly: the Python-side time minus the monitor's own
measurement of the same call (Event.timing['total_ms']). Target (issue 17): Python <= 2 x C++ + 10 us.

  PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_process.py [ROUNDS]
"""

import os
import sys
import time

import numpy as np

import sweepwatch as sw

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.join(HERE, "..", "..", "scenarios")


def python_loop(scenario, robot, frames, arrays):
    m = sw.Monitor(scenario, robot)
    ns, overhead = [], []
    clock = time.perf_counter_ns
    if arrays:
        T, J, C = scenario.camera.t, scenario.camera.joints, scenario.camera.confidence
        for i in range(len(T)):
            t, j, c = T[i], J[i], C[i]
            t0 = clock()
            e = m.process(t, j, c)
            dt = clock() - t0
            ns.append(dt)
            overhead.append(dt - 1e6 * e.timing["total_ms"])
    else:
        for f in frames:
            t0 = clock()
            e = m.process(f)
            dt = clock() - t0
            ns.append(dt)
            overhead.append(dt - 1e6 * e.timing["total_ms"])
    return ns, overhead


def stats(ns):
    a = np.asarray(ns, dtype=float) / 1e3  # us
    return a.mean(), np.percentile(a, 50), np.percentile(a, 99)


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    runs = []
    for name in sorted(f for f in os.listdir(SCENARIOS) if f.endswith(".yaml")):
        s = sw.load_scenario(os.path.join(SCENARIOS, name))
        runs.append((s, s.robot_sweep(), list(s.camera)))
    times = {"cpp": [], "frame": [], "arrays": []}
    overhead = {"frame": [], "arrays": []}
    for _ in range(rounds):
        for s, robot, frames in runs:
            times["cpp"] += list(sw._time_process(s, robot))
            for way in ("frame", "arrays"):
                ns, over = python_loop(s, robot, frames, way == "arrays")
                times[way] += ns
                overhead[way] += over
    n = len(times["cpp"])
    cm, c50, c99 = stats(times["cpp"])
    print("%d scenarios, %d frames x %d rounds = %d calls per way" % (len(runs), n // rounds, rounds, n))
    print("%-42s %10s %10s %10s" % ("", "mean us", "p50 us", "p99 us"))
    print("%-42s %10.1f %10.1f %10.1f" % ("C++ Monitor::process (C++ loop)", cm, c50, c99))
    for way, label in (("frame", "Python Monitor.process(frame)"), ("arrays", "Python Monitor.process(t, joints, conf)")):
        m, p50, p99 = stats(times[way])
        om, o50, o99 = stats(overhead[way])
        ok = m <= 2 * cm + 10 and p99 <= 2 * c99 + 10
        print("%-42s %10.1f %10.1f %10.1f   overhead per call mean %.1f, p50 %.1f, p99 %.1f us; <= 2 x C++ + 10 us: %s"
              % (label, m, p50, p99, om, o50, o99, "met" if ok else "MISSED"))


if __name__ == "__main__":
    main()
