"""The stages as functions on real frames: filter, repair, boundary curves, sweep, check. Expected
values come from the input arrays (distances, midpoints, the hierarchy) and, for the check, from a
brute-force intersection in NumPy."""

import os
import unittest

import numpy as np

import sweepwatch as sw
from support import SCENARIOS, data_file, scenario_and_sweep

J = {name: i for i, name in enumerate(sw.JOINTS)}


def walk():
    rec = sw.read(data_file("mocap/cmu/07_01.bvh"), placement=np.array(
        [[1, 0, 0, 0.3], [0, 1, 0, -0.5], [0, 0, 1, 0.0], [0, 0, 0, 1]], dtype=float))
    return rec


class FilterAndRepair(unittest.TestCase):
    def setUp(self):
        self.frame = walk()[100]

    def test_a_real_frame_passes(self):
        r = sw.filter(self.frame)
        self.assertTrue(r.accepted)
        self.assertEqual(r.status, "accepted")
        self.assertEqual(r.reason, "")
        self.assertEqual(r.segments_checked, 11)  # every segment has both ends observed

    def test_a_wild_wrist_is_rejected_with_the_measured_length(self):
        f = self.frame.copy()
        p = f.joints
        f.observe("r_wrist", p[J["r_wrist"]] + [0.0, 0.45, 0.0])
        r = sw.filter(f)
        self.assertFalse(r)
        self.assertEqual(r.status, "segment out of tolerance")
        self.assertEqual(r.segment, "r_forearm")
        measured = np.linalg.norm(f.joints[J["r_wrist"]] - p[J["r_elbow"]])  # oracle: the arrays
        limits = sw.Profile().segments["r_forearm"]
        self.assertAlmostEqual(r.measured, measured, places=12)
        self.assertEqual((r.nominal, r.tolerance), (limits["nominal"], limits["tolerance"]))
        self.assertEqual(r.reason, "r_forearm out of tolerance")
        self.assertEqual(r.detail, "r_forearm %.3f m, nominal %.3f ± %.3f m" % (measured, limits["nominal"], limits["tolerance"]))
        # A profile that allows it accepts the same frame.
        wide = sw.Profile()
        wide.set_segment("r_forearm", tolerance=1.0)
        self.assertTrue(sw.filter(f, wide).accepted)

    def test_repair_maps_onto_the_nearest_present_ancestor(self):
        f = self.frame.copy()
        for j in ("r_wrist", "r_elbow", "l_ankle", "nose"):
            f.clear(j)
        r = sw.repair(f)
        self.assertTrue(r.ok)
        self.assertEqual(r.status, "repaired")
        self.assertEqual(r.joints_repaired, 4)
        # wrist -> elbow -> shoulder, ankle -> knee (§3.4, Fig. 5)
        self.assertEqual(r.mapping["r_wrist"], "r_shoulder")
        self.assertEqual(r.mapping["r_elbow"], "r_shoulder")
        self.assertEqual(r.mapping["l_ankle"], "l_knee")
        self.assertIn("nose", r.mapping)
        p = r.frame.joints
        np.testing.assert_array_equal(p[J["r_wrist"]], self.frame.joints[J["r_shoulder"]])
        np.testing.assert_array_equal(p[J["l_ankle"]], self.frame.joints[J["l_knee"]])
        # The nose from the observed eyes: their mean.
        np.testing.assert_allclose(p[J["nose"]], 0.5 * (p[J["r_eye"]] + p[J["l_eye"]]), rtol=0, atol=1e-12)
        self.assertTrue(np.all(r.frame.status[[J["r_wrist"], J["nose"]]] == sw.REPAIRED))
        self.assertEqual(r.frame.mapped_to[J["r_wrist"]], J["r_shoulder"])
        # The input frame is left alone.
        self.assertTrue(np.isnan(f.joints[J["r_wrist"]]).all())

    def test_repair_needs_the_neck_and_hips(self):
        for j, status in (("neck", "neck missing"), ("r_hip", "r_hip missing"), ("l_hip", "l_hip missing")):
            f = self.frame.copy()
            f.clear(j)
            r = sw.repair(f)
            self.assertFalse(r.ok)
            self.assertEqual(r.status, status)


class CurvesSweepCheck(unittest.TestCase):
    def test_boundary_curves_and_the_torso_frame(self):
        f = walk()[100]
        c = sw.boundary_curves(f)
        self.assertEqual(len(c), 27 + 5 * 6)
        self.assertEqual(c.curves[0], (0, 27, True))
        self.assertEqual(len(c.curves), 6)
        self.assertTrue(np.all(np.isfinite(c.points)))
        p = f.joints
        T = c.torso_frame
        # eqs 1-7: origin at the neck, u_x towards the hips' midpoint, u_z normal to neck and hips.
        np.testing.assert_allclose(T[:3, 3], p[J["neck"]], atol=1e-12)
        mid = 0.5 * (p[J["r_hip"]] + p[J["l_hip"]])
        np.testing.assert_allclose(T[:3, 0], (mid - p[J["neck"]]) / np.linalg.norm(mid - p[J["neck"]]), atol=1e-12)
        np.testing.assert_allclose(T[:3, :3].T @ T[:3, :3], np.eye(3), atol=1e-12)
        self.assertAlmostEqual(np.linalg.det(T[:3, :3]), 1.0, places=12)
        self.assertAlmostEqual(float(T[:3, 2] @ (p[J["r_hip"]] - p[J["neck"]])), 0.0, places=12)
        # Every point lies near the body: within 0.35 m of some joint.
        d = np.linalg.norm(c.points[:, None, :] - p[None, :, :], axis=2).min(axis=1)
        self.assertLess(d.max(), 0.35)
        # Labels name body parts of the primary curve's right arm first (BP1-BP6).
        self.assertEqual(sw.BODY_PARTS[c.body_part[0]], "r_upper_arm")
        g = f.copy()
        g.clear("r_wrist")
        with self.assertRaisesRegex(ValueError, "repaired frame"):
            sw.boundary_curves(g)

    def test_sweep_of_two_poses_covers_each_pose_at_its_time(self):
        rec = walk()
        poses = [rec[100], rec[104]]
        t0, t1 = 10.0, 10.0 + 4 / 120.0
        h = 0.01
        s = sw.sweep(poses, [t0, t1], grid=h)
        self.assertAlmostEqual(s.t_min, t0)
        self.assertAlmostEqual(s.t_max, t1)
        iv = s.intervals
        self.assertEqual(len(iv), s.interval_count)
        self.assertEqual(s.centres.shape, (len(s), 3))
        self.assertTrue(np.all(iv["t_begin"] <= iv["t_end"]))
        index = {tuple(v): k for k, v in enumerate(s.indices)}
        np.testing.assert_allclose(s.centres, (s.indices + 0.5) * h, atol=1e-12)
        for pose, t in ((poses[0], t0), (poses[1], t1)):
            for p in sw.boundary_curves(pose).points:  # oracle: each curve point's voxel, floor(p / h)
                k = index[tuple(np.floor(p / h).astype(int))]
                rows = iv[iv["voxel"] == k]
                self.assertTrue(np.any((rows["t_begin"] <= t + 1e-9) & (rows["t_end"] >= t - 1e-9)), (p, t))
        with self.assertRaisesRegex(ValueError, "sweep failed: .*time"):
            sw.sweep(poses, [t1, t0])
        with self.assertRaisesRegex(ValueError, "differ in length"):
            sw.sweep(poses, [t0])
        with self.assertRaisesRegex(ValueError, "spacing|grid"):
            sw.sweep(poses, [t0, t1], grid=0.001)

    def test_check_agrees_with_brute_force_and_with_the_monitor(self):
        s, robot = scenario_and_sweep(os.path.join(SCENARIOS, "task2-hammering-in-front-collision.yaml"))
        m = sw.Monitor(s, robot)
        for f in s.camera:
            e = m.process(f)
            if e.collision is not None:
                break
        self.assertIsNotNone(e.collision)
        human = m.human_sweep()
        c = sw.check(human, robot)
        self.assertTrue(c)
        self.assertEqual(c.t, e.collision["t"])
        self.assertNotIn("voxels", e.collision)  # the monitor's sweep stops at the earliest contact
        self.assertEqual(c.link, e.collision["link"])
        self.assertEqual(c.body_part, e.collision["body_part"])
        np.testing.assert_array_equal(c.location, e.collision["location"])
        # Brute force: voxels in both, intervals overlapping; contact at the later of two starts.
        hk, rk = human.keys, robot.keys
        hi, ri = human.intervals, robot.intervals  # sorted by voxel: a voxel's rows are one slice

        def rows(iv, v):
            return iv[np.searchsorted(iv["voxel"], v, "left"):np.searchsorted(iv["voxel"], v, "right")]

        earliest, hits = np.inf, 0
        for key in np.intersect1d(hk, rk):
            a = rows(hi, np.searchsorted(hk, key))
            b = rows(ri, np.searchsorted(rk, key))
            hit = False
            for x in a:
                overlap = (b["t_begin"] <= x["t_end"]) & (x["t_begin"] <= b["t_end"])
                if overlap.any():
                    hit = True
                    earliest = min(earliest, np.maximum(x["t_begin"], b["t_begin"][overlap]).min())
            hits += hit
        self.assertEqual(c.t, earliest)
        self.assertEqual(c.voxels, hits)
        self.assertEqual(len(c.colliding), hits)
        coarse = sw.robot_sweep(sw.robot("ur5"), sw.Trajectory([0.0, 1.0], np.zeros((2, 6))), grid=0.02)
        with self.assertRaisesRegex(ValueError, "grid"):
            sw.check(human, coarse)

if __name__ == "__main__":
    unittest.main()
