"""sweepwatch.evaluate on part of the evaluation suite: every run's metrics equal the row of the
same name in the committed evaluation/results/runs.csv (written by `sweepwatch eval`)."""

import csv
import math
import os
import unittest

import sweepwatch as sw
from support import HERE, SOURCE

INTS = ["frames", "stop_frames", "false_alarm_frames", "slow_frames", "no_data_events", "frames_rejected",
        "joints_repaired", "joints_occluded", "joints_wild"]
# runs.csv column: (loop dict key, open-loop column or None)
CLOSED = {"closed_contacts_moving": "contacts_moving", "closed_contacts_stopped": "contacts_stopped",
          "closed_productivity": "productivity", "closed_stopped_s": "stopped_s", "closed_slowed_s": "slowed_s",
          "closed_stop_frames": "stop_frames"}
OPEN = {"contacts_moving": "contacts_moving", "contacts_stopped": "contacts_stopped", "stopped_s": "stopped_s",
        "slowed_s": "slowed_s"}
TARGETS = ["no_contact_while_moving", "no_missed_contact", "no_stop_when_clear", "productivity"]


def close(a, b):
    return math.isclose(a, b, rel_tol=1e-5, abs_tol=1e-6)


class Evaluate(unittest.TestCase):
    def test_small_suite_reproduces_the_committed_runs(self):
        with open(os.path.join(SOURCE, "evaluation", "results", "runs.csv")) as f:
            committed = {row["run"]: row for row in csv.DictReader(f)}
        seen = []
        runs = sw.evaluate(os.path.join(HERE, "data", "small_suite.yaml"), progress=lambda done, total, run: seen.append((done, total)))
        self.assertEqual(len(runs), 8)
        self.assertEqual(seen[-1], (8, 8))
        for r in runs:
            with self.subTest(r["name"]):
                row = committed[r["name"]]
                for k in INTS:
                    self.assertEqual(r[k], int(row[k]), k)
                self.assertEqual(r["true_contact"], row["true_contact"] == "1")
                self.assertEqual(r["missed"], row["missed"] == "1")
                self.assertEqual(r["stopped_blind"], row["stopped_blind"] == "1")
                self.assertTrue(math.isclose(r["min_distance"], float(row["min_distance_m"]), rel_tol=1e-5, abs_tol=1e-6))
                if r["true_contact"]:
                    self.assertAlmostEqual(r["first_contact"], float(row["first_contact_s"]), places=6)
                if row["first_stop_s"]:
                    self.assertAlmostEqual(r["first_stop"], float(row["first_stop_s"]), places=6)
                else:
                    self.assertIsNone(r["first_stop"])
                if row["lead_time_s"]:
                    self.assertAlmostEqual(r["lead_time"], float(row["lead_time_s"]), places=6)
                else:
                    self.assertIsNone(r["lead_time"])
                for column, key in OPEN.items():
                    self.assertTrue(close(r["open_loop"][key], float(row[column])), column)
                self.assertIsNotNone(r["closed_loop"])
                for column, key in CLOSED.items():
                    self.assertTrue(close(r["closed_loop"][key], float(row[column])), column)
                if row["closed_first_stop_s"]:
                    self.assertAlmostEqual(r["closed_loop"]["first_stop"], float(row["closed_first_stop_s"]), places=5)
                else:
                    self.assertIsNone(r["closed_loop"]["first_stop"])
                self.assertTrue(close(r["closed_loop"]["min_distance"], float(row["closed_min_distance_m"])))
                self.assertTrue(close(r["robot_margin"], float(row["robot_margin_m"])))
                self.assertEqual(r["closest_part"], row["closest_part"])
                self.assertEqual(r["closest_link"], int(row["closest_link"]))
                self.assertTrue(close(r["closest_link_speed"], float(row["closest_link_speed_mps"])))
                for k in TARGETS:
                    self.assertEqual(r["targets"][k] or "", row["target_" + k], k)
        self.assertTrue(any(r["predicted"] for r in runs))
        self.assertTrue(any(r["frames_rejected"] for r in runs))

    def test_bad_suite(self):
        with self.assertRaisesRegex(sw.InputError, "no such file|cannot|open"):
            sw.evaluate(os.path.join(HERE, "data", "no_suite.yaml"))


if __name__ == "__main__":
    unittest.main()
