"""Readers, frames and recordings on the repository's real clips; bad input raises with the
library's message (file, line, field)."""

import json
import math
import os
import tempfile
import unittest

import numpy as np

import sweepwatch as sw
from support import DATA, SOURCE, bvh_header, data_file

J = {name: i for i, name in enumerate(sw.JOINTS)}


class ReadRealClips(unittest.TestCase):
    def test_bvh_frames_and_times_match_the_file_header(self):
        # CMU (cgspeed) files start with an added T-pose that the reader drops; bvh11 files do not.
        for rel, dropped in [("mocap/cmu/07_01.bvh", 1), ("mocap/cmu/62_08.bvh", 1), ("mocap/cmu/79_13.bvh", 1),
                             ("mocap/bvh11/scaled_131_01.bvh", 0)]:
            with self.subTest(rel):
                path = data_file(rel)
                frames, frame_time, _ = bvh_header(path)
                rec = sw.read(path)
                self.assertEqual(rec.format, "bvh")
                self.assertEqual(len(rec), frames - dropped)
                self.assertEqual(rec.joints.shape, (frames - dropped, 18, 3))
                self.assertEqual(rec.confidence.shape, (frames - dropped, 18))
                np.testing.assert_allclose(np.diff(rec.t), frame_time, rtol=0, atol=1e-9)
                self.assertTrue(np.all(rec.status == sw.OBSERVED))  # motion capture: every joint seen
                self.assertTrue(np.all(np.isfinite(rec.joints)))
                self.assertTrue(np.all(rec.confidence == 1.0))
                # Z up: the neck above the hips above the lower foot in every frame (131_01 crouches).
                z = rec.joints[:, :, 2]
                hips = 0.5 * (z[:, J["r_hip"]] + z[:, J["l_hip"]])
                self.assertTrue(np.all(z[:, J["neck"]] > hips + 0.2))
                self.assertTrue(np.all(hips > np.minimum(z[:, J["r_ankle"]], z[:, J["l_ankle"]]) + 0.2))

    def test_upper_body_text_holds_the_files_numbers_and_nan_for_the_rest(self):
        path = data_file("skeleton/openpose_realsense_assembly/Task1/Human1/trial1.txt")
        table = np.loadtxt(path)  # oracle: the numbers as written
        rec = sw.read(path, rate=30)
        self.assertEqual(len(rec), table.shape[0])
        np.testing.assert_allclose(rec.t, np.arange(table.shape[0]) / 30.0, rtol=0, atol=1e-12)
        order = ["l_wrist", "r_wrist", "l_elbow", "r_elbow", "l_shoulder", "r_shoulder"]
        for k, name in enumerate(order):
            np.testing.assert_array_equal(rec.joints[:, J[name]], table[:, 3 * k:3 * k + 3])
        neck = 0.5 * (table[:, 12:15] + table[:, 15:18])  # synthesised: the shoulders' midpoint
        np.testing.assert_allclose(rec.joints[:, J["neck"]], neck, rtol=0, atol=1e-15)
        others = [i for i, n in enumerate(sw.JOINTS) if n not in order + ["neck"]]
        self.assertTrue(np.all(np.isnan(rec.joints[:, others])))
        self.assertTrue(np.all(rec.status[:, others] == sw.MISSING))
        self.assertTrue(np.all(rec.confidence[:, others] == 0.0))

    def test_frames_index_and_iterate_as_copies(self):
        rec = sw.read(data_file("mocap/cmu/07_01.bvh"))
        f = rec[10]
        np.testing.assert_array_equal(f.joints, rec.joints[10])
        self.assertEqual(f.t, rec.t[10])
        np.testing.assert_array_equal(rec[-1].joints, rec.joints[-1])
        self.assertEqual(sum(1 for _ in rec), len(rec))
        f.clear("r_wrist")  # a copy: the recording keeps its joint
        self.assertTrue(np.isnan(f.joints[J["r_wrist"]]).all())
        self.assertEqual(f.status[J["r_wrist"]], sw.MISSING)
        self.assertFalse(np.isnan(rec[10].joints[J["r_wrist"]]).any())
        with self.assertRaisesRegex(IndexError, "316 frames"):
            rec[316]

    def test_written_recording_reads_back_identically(self):
        for rel, kw in [("mocap/cmu/62_08.bvh", {}), ("skeleton/openpose_realsense_assembly/Task2/Human1/trial1.txt", {"rate": 15})]:
            with self.subTest(rel), tempfile.TemporaryDirectory() as tmp:
                rec = sw.read(data_file(rel), **kw)
                out = os.path.join(tmp, "clip.jsonl")
                sw.write(rec, out)
                with open(out) as f:
                    lines = [json.loads(line) for line in f]
                self.assertEqual(len(lines), len(rec))
                first = lines[0]["joints"]
                self.assertEqual(len(first), 18)
                for i in range(18):  # null exactly where the joint is missing
                    self.assertEqual(first[i] is None, bool(np.isnan(rec.joints[0, i]).all()))
                back = sw.read(out)
                self.assertEqual(back.format, "sweepwatch-jsonl")
                np.testing.assert_array_equal(back.t, rec.t)
                np.testing.assert_array_equal(back.joints, rec.joints)  # NaN where NaN, bits otherwise
                np.testing.assert_array_equal(back.status, rec.status)

    def test_recording_from_arrays(self):
        src = sw.read(data_file("mocap/cmu/07_01.bvh"))
        joints = src.joints.copy()
        joints[5, J["l_wrist"]] = np.nan
        rec = sw.Recording.from_arrays(src.t, joints, rate=120.0)
        self.assertEqual(len(rec), len(src))
        self.assertEqual(rec[5].status[J["l_wrist"]], sw.MISSING)
        self.assertEqual(rec.rate, 120.0)
        np.testing.assert_array_equal(rec.joints, joints)
        rec2 = sw.Recording([src[0], src[1]], source="two")
        self.assertEqual(len(rec2), 2)


class BadInput(unittest.TestCase):
    def test_truncated_jsonl_names_file_and_line(self):
        path = os.path.join(SOURCE, "tests", "data", "truncated.jsonl")
        with self.assertRaises(sw.InputError) as c:
            sw.read(path)
        e = c.exception
        self.assertIsInstance(e, ValueError)
        self.assertRegex(str(e), r"truncated\.jsonl:3: column \d+: not valid JSON")
        self.assertEqual(e.line, 3)
        self.assertTrue(e.file.endswith("truncated.jsonl"))
        self.assertTrue(str(e).startswith(e.file + ":3: "))

    def test_truncated_bvh_names_the_line_and_the_channel_counts(self):
        path = data_file("mocap/cmu/07_01.bvh")
        _, _, channels = bvh_header(path)
        with open(path) as f:
            lines = f.read().split("\n")
        with tempfile.TemporaryDirectory() as tmp:
            cut = os.path.join(tmp, "walk.bvh")
            line = len(lines) - 10  # a motion line cut in the middle
            text = lines[line - 1]
            half = " ".join(text.split()[:channels // 2])
            with open(cut, "w") as f:
                f.write("\n".join(lines[:line - 1] + [half] + lines[line:]))
            with self.assertRaises(sw.InputError) as c:
                sw.read(cut)
            self.assertEqual(c.exception.line, line)
            self.assertIn("%s:%d:" % (cut, line), str(c.exception))
            self.assertIn("expected %d channel values, found %d" % (channels, channels // 2), str(c.exception))

    def test_text_format_requires_a_rate(self):
        path = data_file("skeleton/openpose_realsense_assembly/Task1/Human1/trial1.txt")
        with self.assertRaisesRegex(sw.InputError, "rate") as c:
            sw.read(path)
        self.assertEqual(c.exception.file, path)
        with self.assertRaisesRegex(ValueError, "rate must be > 0"):
            sw.read(path, rate=0)

    def test_missing_file(self):
        with self.assertRaisesRegex(sw.InputError, "no such file"):
            sw.read(os.path.join(DATA, "nothing-here.bvh"))

    def test_frame_arrays_are_checked(self):
        good = sw.read(data_file("mocap/cmu/07_01.bvh")).joints[0]
        with self.assertRaisesRegex(ValueError, r"shape \(18, 3\).*got \(17, 3\)"):
            sw.Frame(0.0, good[:17])
        with self.assertRaisesRegex(ValueError, r"got \(54,\)"):
            sw.Frame(0.0, good.ravel())
        bad = good.copy()
        bad[4, 1] = np.nan
        with self.assertRaisesRegex(ValueError, r"joints\[4\] \(r_wrist\).*three NaN"):
            sw.Frame(0.0, bad)
        bad[4] = [0.0, np.inf, 0.0]
        with self.assertRaisesRegex(ValueError, r"joints\[4\]"):
            sw.Frame(0.0, bad)
        with self.assertRaisesRegex(ValueError, r"confidence\[2\] = 1.5 \(r_shoulder\)"):
            sw.Frame(0.0, good, np.r_[np.ones(2), 1.5, np.ones(15)])
        with self.assertRaisesRegex(ValueError, r"confidence must have shape \(18,\)"):
            sw.Frame(0.0, good, np.ones(17))
        with self.assertRaisesRegex(ValueError, "finite"):
            sw.Frame(math.nan, good)
        with self.assertRaises(TypeError):
            sw.Frame(0.0, "joints")
        with self.assertRaisesRegex(ValueError, "unknown joint 'r_hand'"):
            sw.Frame(0.0, good).clear("r_hand")
        with self.assertRaisesRegex(ValueError, r"not after frame 0"):
            sw.Recording.from_arrays([0.0, 0.0], np.stack([good, good]))
        with self.assertRaisesRegex(ValueError, r"\(N, 18, 3\)"):
            sw.Recording.from_arrays([0.0, 1.0], np.stack([good]))


if __name__ == "__main__":
    unittest.main()
