#!/usr/bin/env python3
"""Reproduces the figures table of EVALUATION.md ("Figures": 42 runs, contacts predicted, lead
times, false alarms, frames rejected) from Python, notebook style, and plots the lead time of
every contact run (lead_times.svg of `sweepwatch eval`) when matplotlib is installed.

  PYTHONPATH=build/python /usr/bin/python3 docs/evaluation_figures.py [--plot lead_times.png]

One to three minutes on a 2-core machine: every run of evaluation/suite.yaml (7 scenarios x 2
placements x 3 trackers), each against its own ground truth, as `sweepwatch eval` runs them
(without the dither test).
"""

import os
import re
import sys
import time

import sweepwatch as sw

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))

# %% Every run of the suite: one dict of metrics per run (the columns of runs.csv).
t0 = time.time()
runs = sw.evaluate(os.path.join(ROOT, "evaluation", "suite.yaml"),
                   progress=lambda done, total, run: print("\r[%d/%d] %-60s" % (done, total, run["name"]), end="", file=sys.stderr))
print(file=sys.stderr)

# %% The table, summed here from the per-run dicts.
contact = [r for r in runs if r["true_contact"]]
clear = [r for r in runs if not r["true_contact"]]
leads = [r["lead_time"] for r in contact if r["predicted"]]
row = [
    len(runs),
    len(contact),
    sum(r["predicted"] for r in contact),
    sum(r["stopped_blind"] for r in contact),
    sum(r["missed"] for r in contact),
    "%.3f s / %.3f s" % (sum(leads) / len(leads), min(leads)),
    len(clear),
    sum(r["first_stop"] is not None for r in clear),
    sum(r["false_alarm_frames"] for r in runs),
    sum(r["frames"] for r in runs),
    sum(r["frames_rejected"] for r in runs),
    sum(r["joints_repaired"] for r in runs),
]
header = ["runs", "with true contact", "predicted in time", "stopped blind (no data)", "missed", "lead time mean / min",
          "runs without contact", "of those with a stop", "false-alarm frames", "frames", "rejected", "joints repaired"]
ours = "| " + " | ".join(str(x) for x in row) + " |"
print("| " + " | ".join(header) + " |")
print(ours)

# %% The same row as EVALUATION.md states it.
with open(os.path.join(ROOT, "EVALUATION.md")) as f:
    text = f.read()
stated = re.search(r"^\| runs \|.*\n\|[-|]+\n(\|.*\|)$", text, re.M).group(1)
print("EVALUATION.md:", stated)
print("identical" if stated == ours else "DIFFERENT", "(%.0f s)" % (time.time() - t0))

# %% Lead time of the first stop before each true contact (red: not predicted), if matplotlib is there.
if "--plot" in sys.argv:
    out = sys.argv[sys.argv.index("--plot") + 1]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (Debian: python3-matplotlib): no plot")
    else:
        fig, ax = plt.subplots(figsize=(8, 0.25 * len(contact) + 1))
        ax.barh([r["name"] for r in contact], [r["lead_time"] if r["predicted"] else 0.0 for r in contact],
                color=["tab:blue" if r["predicted"] else "tab:red" for r in contact])
        ax.set_xlabel("lead time of the first stop before the true contact (s)")
        ax.invert_yaxis()
        fig.tight_layout()
        fig.savefig(out)
        print("wrote", out)
