#!/usr/bin/env python3
"""Per-frame cost of Monitor.process called from Python against the C++ cycle (not in ctest).

For every bundled scenario, the same camera frames go three ways through a fresh monitor over the
same robot sweep, interleaved over ROUNDS rounds (the VM's speed drifts):
  cpp     Monitor::process in a C++ loop, each call timed with steady_clock (sweepwatch._time_process)
  frame   Monitor.process(frame) from Python, each call timed with time.perf_counter_ns
  arrays  Monitor.process(t, joints, confidence) with NumPy rows, timed the same way
The difference per frame is paired (the same frame of the same round; the cycle is deterministic).
The binding's own cost is measured apart: a frame whose time does not increase is dropped at once by
the monitor, so calling process with it again and again times the call itself.
Target (issue 17): Python <= 2 x C++ + 10 us, on the mean and on p99.

  PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_process.py [ROUNDS]
"""

import os
import sys
import time

import numpy as np

import sweepwatch as sw

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.join(HERE, "..", "..", "scenarios")
clock = time.perf_counter_ns


def python_loop(scenario, robot, frames, arrays):
    m = sw.Monitor(scenario, robot)
    ns = []
    if arrays:
        T, J, C = scenario.camera.t, scenario.camera.joints, scenario.camera.confidence
        for i in range(len(T)):
            t, j, c = T[i], J[i], C[i]
            t0 = clock()
            m.process(t, j, c)
            ns.append(clock() - t0)
    else:
        for f in frames:
            t0 = clock()
            m.process(f)
            ns.append(clock() - t0)
    return ns


def call_only(scenario, robot, arrays, n=20000):
    m = sw.Monitor(scenario, robot)
    f = scenario.camera[0]
    t, j, c = scenario.camera.t[0], scenario.camera.joints[0], scenario.camera.confidence[0]
    assert m.process(f).accepted
    assert m.process(f).reason == "frame time not increasing, dropped"
    ns = []
    for _ in range(n):
        t0 = clock()
        if arrays:
            m.process(t, j, c)
        else:
            m.process(f)
        ns.append(clock() - t0)
    return ns


def us(ns):
    a = np.asarray(ns, dtype=float) / 1e3
    return "%10.1f %10.1f %10.1f" % (a.mean(), np.percentile(a, 50), np.percentile(a, 99))


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    runs = []
    for name in sorted(f for f in os.listdir(SCENARIOS) if f.endswith(".yaml")):
        s = sw.load_scenario(os.path.join(SCENARIOS, name))
        runs.append((s, s.robot_sweep(), list(s.camera)))
    t = {"cpp": [], "frame": [], "arrays": []}
    ways = {
        "cpp": lambda s, robot, frames: list(sw._time_process(s, robot)),
        "frame": lambda s, robot, frames: python_loop(s, robot, frames, False),
        "arrays": lambda s, robot, frames: python_loop(s, robot, frames, True),
    }
    order = list(ways)
    for k in range(rounds):
        for s, robot, frames in runs:
            got = {}
            for way in order[k % 3:] + order[:k % 3]:  # each way first in turn: drift does not favour one
                got[way] = ways[way](s, robot, frames)
            for way in order:
                t[way] += got[way]
    call = {way: call_only(runs[0][0], runs[0][1], way == "arrays") for way in ("frame", "arrays")}
    n = len(t["cpp"])
    cpp = np.asarray(t["cpp"]) / 1e3
    print("%d scenarios, %d frames x %d rounds = %d calls per way; load average %s" %
          (len(runs), n // rounds, rounds, n, open("/proc/loadavg").read().split()[0]))
    print("%-48s %10s %10s %10s" % ("per call (us)", "mean", "p50", "p99"))
    print("%-48s %s" % ("C++ Monitor::process, C++ loop", us(t["cpp"])))
    for way, label in (("frame", "Monitor.process(frame) from Python"), ("arrays", "Monitor.process(t, joints, confidence)")):
        py = np.asarray(t[way]) / 1e3
        ok = py.mean() <= 2 * cpp.mean() + 10 and np.percentile(py, 99) <= 2 * np.percentile(cpp, 99) + 10
        print("%-48s %s   paired Python - C++: mean %.1f, p50 %.1f us; <= 2 x C++ + 10 us: %s" %
              (label, us(t[way]), (py - cpp).mean(), np.median(py - cpp), "met" if ok else "MISSED"))
    for way, label in (("frame", "call alone (frame dropped at once), Frame"), ("arrays", "call alone (frame dropped at once), arrays")):
        print("%-48s %s" % (label, us(call[way])))


if __name__ == "__main__":
    main()
