"""The robot on the real UR5's controller logs: forward kinematics against the logged TCP, the
trajectory reader, the robot's sweep and its cache."""

import os
import tempfile
import unittest
import warnings

import numpy as np

import sweepwatch as sw
from support import MOVEMENTS, csv_rows, data_file


def rotation_from_axis_angle(rv):
    """Rodrigues' formula, for the controller's rx, ry, rz (oracle independent of the library)."""
    angle = np.linalg.norm(rv)
    k = rv / angle
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


class ForwardKinematics(unittest.TestCase):
    def test_ur5_flange_matches_the_controllers_logged_tcp(self):
        ur5 = sw.robot("ur5")
        worst_position = worst_angle = 0.0
        compared = 0
        for m in MOVEMENTS:
            q, _ = csv_rows(data_file("robot/ur5_recorded/%s/log_q_actual.csv" % m), 7)
            tcp, _ = csv_rows(data_file("robot/ur5_recorded/%s/log_tool_vector.csv" % m), 7)
            q, tcp = np.array(q), np.array(tcp)
            # The logs are sampled together but may differ in length: pair rows by nearest time.
            j = np.clip(np.searchsorted(tcp[:, 0], q[:, 0]), 1, len(tcp) - 1)
            j -= np.abs(tcp[j - 1, 0] - q[:, 0]) < np.abs(tcp[j, 0] - q[:, 0])
            keep = np.abs(tcp[j, 0] - q[:, 0]) <= 0.002
            poses = ur5.flange_in_base(q[keep, 1:])
            self.assertEqual(poses.shape, (keep.sum(), 4, 4))
            logged = tcp[j[keep]]
            worst_position = max(worst_position, np.linalg.norm(poses[:, :3, 3] - logged[:, 1:4], axis=1).max())
            for P, row in zip(poses[::25], logged[::25]):
                R = rotation_from_axis_angle(row[4:7])
                c = np.clip((np.trace(P[:3, :3].T @ R) - 1) / 2, -1, 1)
                worst_angle = max(worst_angle, np.arccos(c))
            compared += keep.sum()
        print("\nUR5 FK vs the controller's TCP: worst %.2f um, %.2e rad over %d rows" % (worst_position * 1e6, worst_angle, compared))
        self.assertGreater(compared, 8000)
        self.assertLess(worst_position, 5e-6)
        self.assertLess(worst_angle, 1e-3)

    def test_fk_gives_the_bodies_and_the_flange_in_the_world(self):
        ur5 = sw.robot("ur5")
        q = np.array([0.3, -1.2, 1.1, -0.4, 1.5, 0.2])
        base = np.array([[0, -1, 0, 0.1], [1, 0, 0, 0.2], [0, 0, 1, 0.8], [0, 0, 0, 1]], dtype=float)
        ur5.base = base
        frames = ur5.fk(q)
        self.assertEqual(frames.shape, (7, 4, 4))
        np.testing.assert_allclose(frames[6], base @ ur5.flange_in_base(q), atol=1e-12)
        for T in frames:
            np.testing.assert_allclose(T[:3, :3].T @ T[:3, :3], np.eye(3), atol=1e-12)
        # Joint 1 of a UR turns the whole arm about the base's vertical axis.
        ur5.base = np.eye(4)
        turn = 0.7
        Rz = np.array([[np.cos(turn), -np.sin(turn), 0], [np.sin(turn), np.cos(turn), 0], [0, 0, 1]])
        a, b = ur5.fk(q), ur5.fk(q + [turn, 0, 0, 0, 0, 0])
        np.testing.assert_allclose(b[:, :3, 3], a[:, :3, 3] @ Rz.T, atol=1e-12)
        np.testing.assert_allclose(b[:, :3, :3], Rz @ a[:, :3, :3], atol=1e-12)
        with self.assertRaisesRegex(ValueError, r"shape \(6,\)"):
            ur5.fk(q[:5])
        with self.assertRaisesRegex(ValueError, "finite"):
            ur5.fk([0, 0, np.nan, 0, 0, 0])
        with self.assertRaisesRegex(ValueError, "rigid"):
            ur5.base = 2 * base
        with self.assertRaisesRegex(ValueError, "ur5e"):
            sw.robot("ur6")


class Trajectories(unittest.TestCase):
    def test_read_trajectory_matches_the_csv_and_warns_of_a_cut_last_line(self):
        for m in MOVEMENTS:
            with self.subTest(m):
                path = data_file("robot/ur5_recorded/%s/log_q_actual.csv" % m)
                rows, cut = csv_rows(path, 7)
                with warnings.catch_warnings(record=True) as w:
                    warnings.simplefilter("always")
                    tr = sw.read_trajectory(path)
                self.assertEqual([str(x.message) for x in w], ["%s:%d: last line cut short: dropped" % (path, cut)] if cut else [])
                rows = np.array(rows)
                np.testing.assert_array_equal(tr.t, rows[:, 0])
                np.testing.assert_array_equal(tr.q, rows[:, 1:])
                np.testing.assert_allclose(tr.at(0.5 * (tr.t[3] + tr.t[4])), 0.5 * (rows[3, 1:] + rows[4, 1:]), atol=1e-15)
        self.assertTrue(any(csv_rows(data_file("robot/ur5_recorded/%s/log_q_actual.csv" % m), 7)[1] for m in MOVEMENTS))

    def test_bad_csv_names_file_line_and_column(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "q.csv")
            with open(path, "w") as f:
                f.write("0.0, 0, 0, 0, 0, 0, 0\n0.1, 0, 0, zero, 0, 0, 0\n0.2, 0, 0, 0, 0, 0, 0\n")
            with self.assertRaises(sw.InputError) as c:
                sw.read_trajectory(path)
            self.assertEqual((c.exception.file, c.exception.line), (path, 2))
            self.assertTrue(str(c.exception).startswith(path + ":2:"), str(c.exception))
            self.assertIn("column", str(c.exception))
        with self.assertRaisesRegex(ValueError, "not after"):
            sw.Trajectory([0.0, 0.0], np.zeros((2, 6)))
        with self.assertRaisesRegex(ValueError, r"\(N, 6\)"):
            sw.Trajectory([0.0, 1.0], np.zeros((2, 5)))


class RobotSweep(unittest.TestCase):
    def test_the_flange_is_swept_where_fk_puts_it_and_the_cache_round_trips(self):
        ur5 = sw.robot("ur5")
        full = sw.read_trajectory(data_file("robot/ur5_recorded/Movement_No1/log_q_actual.csv"))
        n = np.searchsorted(full.t, full.t[0] + 3.0)
        tr = sw.Trajectory(full.t[:n], full.q[:n])
        h = 0.02
        s = sw.robot_sweep(ur5, tr, grid=h, start=100.0)
        self.assertGreater(len(s), 1000)
        self.assertAlmostEqual(s.t_min, 100.0, delta=0.05)
        self.assertAlmostEqual(s.t_max, 100.0 + tr.duration, delta=0.05)
        iv = s.intervals
        self.assertTrue(set(np.unique(iv["label"])) <= set(range(6)))
        # The flange closes link 6's tube: its voxel, or a neighbour, is occupied near the waypoint's time.
        index = {tuple(v): k for k, v in enumerate(s.indices)}
        offsets = np.array(list(np.ndindex(3, 3, 3))) - 1
        for i in range(0, n, 40):
            p = ur5.fk(tr.q[i])[6][:3, 3]
            t = 100.0 + tr.t[i] - tr.t[0]
            v = np.floor(p / h).astype(int)
            near = [index[tuple(c)] for c in v + offsets if tuple(c) in index]
            rows = iv[np.isin(iv["voxel"], near)]
            self.assertTrue(np.any((rows["t_begin"] <= t + 0.15) & (rows["t_end"] >= t - 0.15)), (i, p, t))
        with tempfile.TemporaryDirectory() as tmp:
            cache = os.path.join(tmp, "m1.sweep")
            a = sw.robot_sweep(ur5, tr, grid=h, start=100.0, cache=cache)
            self.assertTrue(os.path.exists(cache))
            b = sw.robot_sweep(ur5, tr, grid=h, start=100.0, cache=cache)
            np.testing.assert_array_equal(a.keys, s.keys)
            np.testing.assert_array_equal(b.keys, s.keys)
            np.testing.assert_array_equal(b.intervals, s.intervals)
            with self.assertRaisesRegex(sw.InputError, "start") as c:
                sw.robot_sweep(ur5, tr, grid=h, start=101.0, cache=cache)
            self.assertEqual(c.exception.file, cache)


if __name__ == "__main__":
    unittest.main()
