#include "sweepwatch/sim/tracker_simulator.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A robot far away (it occludes nothing) holding still.
TaskSchedule still_far(RobotModel& ur) {
  ur.T_world_base = Eigen::Translation3d(20.0, 20.0, 0.0) * Eigen::Isometry3d::Identity();
  RobotTask t;
  t.trajectory.t = {0.0, 100.0};
  t.trajectory.q = {JointVector::Zero(), JointVector::Zero()};
  return {t};
}

TEST(TrackerSimulator, SameSeedSameFramesOtherSeedOtherFrames) {
  RobotModel ur = ur5();
  const TaskSchedule s = still_far(ur);
  TrackerModel m;
  const Recording a = simulate_tracker(test::cmu_walk(), ur, s, m);
  const Recording b = simulate_tracker(test::cmu_walk(), ur, s, m);
  m.seed = 2;
  const Recording c = simulate_tracker(test::cmu_walk(), ur, s, m);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    for (Joint j : kAllJoints) {
      ASSERT_EQ(a.frames[i][j].status, b.frames[i][j].status);
      if (a.frames[i][j].present()) {
        ASSERT_EQ(a.frames[i][j].position, b.frames[i][j].position);
      }
      if (a.frames[i][j].present() && c.frames[i][j].present() && a.frames[i][j].position != c.frames[i][j].position) differs = true;
    }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(a.frames[1].timestamp - a.frames[0].timestamp, 1.0 / 27.0, 1e-12);
}

TEST(TrackerSimulator, SeveralCamerasDeliverEachItsOwnFramesInOrderOfArrival) {
  // Oracle: each camera alone through simulate_tracker (the single-camera form).
  RobotModel ur = ur5();
  const TaskSchedule s = still_far(ur);
  TrackerModel a;
  TrackerModel b;
  b.camera_id = 1;
  b.seed = 5;
  b.rate_hz = 30.0;
  b.start_offset_s = 0.01;
  b.latency_s = 0.05;
  b.noise_limb_m = 0.03;
  b.camera_position = Eigen::Vector3d(-2.0, 1.5, 2.2);
  const std::vector<TrackerModel> cameras = {a, b};
  std::vector<TrackerStats> stats;
  const std::vector<CameraDelivery> merged = simulate_cameras(test::cmu_walk(), ur, s, cameras, &stats);
  const Recording alone_a = simulate_tracker(test::cmu_walk(), ur, s, a);
  const Recording alone_b = simulate_tracker(test::cmu_walk(), ur, s, b);
  ASSERT_EQ(merged.size(), alone_a.frames.size() + alone_b.frames.size());
  ASSERT_EQ(stats.size(), 2U);
  EXPECT_EQ(stats[1].frames, alone_b.frames.size());
  std::size_t ia = 0, ib = 0;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const CameraDelivery& d = merged[i];
    if (i > 0) {
      EXPECT_LE(merged[i - 1].arrival_s, d.arrival_s);
    }
    const bool is_b = d.frame.camera_id == 1;
    const SkeletonFrame& expected = is_b ? alone_b.frames[ib++] : alone_a.frames[ia++];
    EXPECT_EQ(d.frame.timestamp, expected.timestamp);
    EXPECT_DOUBLE_EQ(d.arrival_s, expected.timestamp + (is_b ? 0.05 : 0.0));
    for (Joint j : kAllJoints) {
      ASSERT_EQ(d.frame[j].status, expected[j].status);
      if (expected[j].present()) {
        ASSERT_EQ(d.frame[j].position, expected[j].position);
      }
    }
  }
  const double t0 = test::cmu_walk().frames.front().timestamp;
  EXPECT_DOUBLE_EQ(alone_b.frames[3].timestamp, t0 + 0.01 + 3.0 / 30.0);
  EXPECT_EQ(alone_b.frames[3].camera_id, 1U);
  // The camera's pose: at its position, looking at look_at.
  const Eigen::Isometry3d T = T_world_camera(b);
  EXPECT_LT((T.translation() - b.camera_position).norm(), 1e-12);
  EXPECT_LT((T.linear().col(2) - (b.look_at - b.camera_position).normalized()).norm(), 1e-12);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  // Two cameras with one id, or a negative latency, are refused.
  TrackerModel twin = a;
  EXPECT_THROW(simulate_cameras(test::cmu_walk(), ur, s, std::vector<TrackerModel>{a, twin}), std::invalid_argument);
  twin.camera_id = 2;
  twin.latency_s = -0.01;
  EXPECT_THROW(simulate_cameras(test::cmu_walk(), ur, s, std::vector<TrackerModel>{a, twin}), std::invalid_argument);
}

TEST(TrackerSimulator, NoiseHasTheConfiguredSpreadAndExtremitiesAreNoisier) {
  RobotModel ur = ur5();
  const TaskSchedule s = still_far(ur);
  TrackerModel m;
  m.occlusion = false;
  m.dropout_probability = 0.0;
  // The walk at the camera rate, noise-free, as reference.
  TrackerModel exact = m;
  exact.noise_torso_m = exact.noise_limb_m = exact.noise_extremity_m = 0.0;
  const Recording truth = simulate_tracker(test::cmu_walk(), ur, s, exact);
  const Recording noisy = simulate_tracker(test::cmu_walk(), ur, s, m);
  auto spread = [&](std::initializer_list<Joint> joints) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < truth.frames.size(); ++i)
      for (Joint j : joints) {
        sum += (noisy.frames[i][j].position - truth.frames[i][j].position).squaredNorm();
        n += 3;
      }
    return std::sqrt(sum / static_cast<double>(n));
  };
  const double torso = spread({Joint::Neck, Joint::RHip, Joint::LHip});
  const double hands = spread({Joint::RWrist, Joint::LWrist, Joint::RAnkle, Joint::LAnkle});
  EXPECT_NEAR(torso, m.noise_torso_m, 0.15 * m.noise_torso_m);
  EXPECT_NEAR(hands, m.noise_extremity_m, 0.15 * m.noise_extremity_m);
  EXPECT_GT(hands, torso);
}

TEST(TrackerSimulator, JointsBehindARobotLinkAreOccludedOrWild) {
  // A UR5 stands straight up between the camera and the walker's path: joints whose line of
  // sight crosses a link are not delivered, or delivered far away (wild), never quietly.
  RobotModel ur = ur5();
  const SkeletonFrame& mid = test::cmu_walk().frames[150];
  const Eigen::Vector3d chest = mid[Joint::Neck].position;
  TrackerModel m;
  m.camera_position = chest + Eigen::Vector3d(2.0, 0.0, 0.0);
  m.dropout_probability = 0.0;
  ur.T_world_base = Eigen::Translation3d(chest.x() + 1.0, chest.y(), 0.0) * Eigen::Isometry3d::Identity();
  RobotTask t;
  t.trajectory.t = {0.0, 100.0};
  const JointVector up = (JointVector() << 0.0, -M_PI / 2, 0.0, -M_PI / 2, 0.0, 0.0).finished();
  t.trajectory.q = {up, up};
  TrackerStats stats;
  const Recording seen = simulate_tracker(test::cmu_walk(), ur, {t}, m, &stats);
  EXPECT_GT(stats.joints_occluded, 0U);
  EXPECT_GT(stats.joints_wild, 0U);
  std::size_t missing = 0;
  for (const SkeletonFrame& f : seen.frames) missing += f.count(JointStatus::Missing);
  EXPECT_EQ(missing, stats.joints_occluded);
}

TEST(TrackerSimulator, NoisyScenariosStillAgreeWithTheGroundTruth) {
  // The bundled contact and clear runs of task 2 through a simulated tracker: the stop still
  // comes before the contact, the clear run stays clear.
  for (const char* name : {"task2-hammering-in-front-collision", "task2-hammering-in-front-clear", "task1-mixing-across-clear"}) {
    Scenario s = load_scenario(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / (std::string(name) + ".yaml"));
    TrackerModel m;
    m.camera_position = Eigen::Vector3d(2.0, 2.5, 1.8);
    m.look_at = Eigen::Vector3d(0.0, 0.5, 1.0);
    m.seed = 7;
    TrackerStats stats;
    s.camera = simulate_tracker(s.human, s.robot, s.schedule, m, &stats);
    const GroundTruth gt = scenario_ground_truth(s);  // the true motion, not the tracker's frames
    const ReplaySummary r = replay(s, sweep_schedule(s));
    EXPECT_GT(stats.joints_occluded + stats.joints_dropped, 0U) << name;
    if (gt.collides()) {
      ASSERT_TRUE(r.first_stop_s.has_value()) << name;
      EXPECT_LT(*r.first_stop_s, gt.first_contact()) << name;
    } else {
      EXPECT_FALSE(r.first_stop_s.has_value()) << name << " stopped at " << r.first_stop_s.value_or(0);
    }
  }
}

}  // namespace
}  // namespace sweepwatch


namespace sweepwatch {
namespace {

TEST(Evaluation, SuiteExpandsToEveryCombination) {
  test::TempDir dir;
  test::write_file(dir / "s.yaml", std::string("sweepwatch_suite: 1\nname: t\nscenarios: [") + SWEEPWATCH_SOURCE_DIR +
                                       "/scenarios/task1-mixing-across-clear.yaml, " + SWEEPWATCH_SOURCE_DIR +
                                       "/scenarios/task1-mixing-across-collision.yaml]\n"
                                       "placements: [[0, 0], [0.1, 0], [0, 0.1]]\n"
                                       "trackers:\n  - {name: clean}\n  - {name: noisy, seeds: [1, 2]}\ndither: false\n");
  const Suite s = load_suite(dir / "s.yaml");
  EXPECT_EQ(s.runs.size(), 2U * 3U * 3U);
  EXPECT_FALSE(s.dither);
  test::write_file(dir / "bad.yaml", "sweepwatch_suite: 1\nplacements: [[0]]\nscenarios: [a.yaml]\n");
  EXPECT_THROW(load_suite(dir / "bad.yaml"), InputError);
  test::write_file(dir / "none.yaml", "sweepwatch_suite: 1\n");
  EXPECT_THROW(load_suite(dir / "none.yaml"), InputError);
}

TEST(Evaluation, RunMetricsOfTheCleanHammeringContactRun) {
  // The figures of this run as reviewed in EVALUATION.md: the ground truth's first contact
  // (`sweepwatch truth`: 2.956 s, right hand on link 6, 2 ms steps: the union of every bone and the
  // 18-point model, whose hand sphere touches first here) and the first stop for a predicted
  // collision at the camera frame of 2.674989 s, so the lead is 2.956 − 2.674989 = 0.281011 s.
  // (Before the graded reaction: a stop at 1.116662 s, 0.25 s to a contact the ground truth does
  // not have; those frames slow the robot now.)
  const Scenario hit = load_scenario(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios/task2-hammering-in-front-collision.yaml");
  const RunMetrics m = evaluate_run(hit, sweep_schedule(hit));
  EXPECT_TRUE(m.true_contact);
  EXPECT_EQ(m.truth_model, TruthBodyModel::WholeBody);
  EXPECT_NEAR(m.first_contact_s, 2.956, 1e-9);
  ASSERT_TRUE(m.first_stop_s.has_value());
  EXPECT_NEAR(*m.first_stop_s, 2.6749893, 1e-6);
  EXPECT_NEAR(m.lead_time_s, 0.2810107, 1e-6);
  EXPECT_EQ(m.outcome, RunOutcome::PredictedInTime);
  EXPECT_EQ(m.frames, 202U);
  EXPECT_EQ(m.stop_frames, 110U);
  EXPECT_EQ(m.slow_frames, 49U);  // 52 with split caps: three frames slowed for their 0.25 s artefact
  EXPECT_EQ(m.false_alarm_frames, 5U);
  EXPECT_EQ(m.frames_rejected, 0U);
}

}  // namespace
}  // namespace sweepwatch
