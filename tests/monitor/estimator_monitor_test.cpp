// The monitor in PredictionMode::Estimator (issue 13) against oracles: the present pose it sweeps
// from, measured against the true CMU walk seen by simulated cameras; the replay of a scenario with
// several cameras, with one falling silent; and the uncertainty margin's law by hand.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/prediction/uncertainty_margin.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/tracker_simulator.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

MonitorSettings fusing_settings(const std::vector<TrackerModel>& cameras) {
  MonitorSettings s;
  s.prediction.mode = PredictionMode::Estimator;
  s.estimator.cameras.clear();
  for (const TrackerModel& m : cameras) s.estimator.cameras.push_back({{m.noise_torso_m, m.noise_limb_m, m.noise_extremity_m}});
  return s;
}

struct PoseError {
  double rms_m = 0.0;            ///< over the joints asked for, where observed
  std::size_t events = 0;        ///< accepted events measured
  std::size_t not_observed = 0;  ///< of those joints, carried or repaired instead of observed
  std::array<std::uint32_t, 3> gated_r_elbow{};  ///< per camera: right elbows the estimator gated
};

// Every delivery that `keep` lets through, in order of arrival, into a monitor over an empty robot
// sweep; after 0.4 s of warm-up the present pose of every accepted event (MonitorEvent::repaired,
// the estimate at the cycle's time) against the true walk at that time.
template <typename Keep>
PoseError present_pose_error(const std::vector<TrackerModel>& cameras, const std::vector<CameraDelivery>& in, Keep keep,
                             std::initializer_list<Joint> joints) {
  const SweptVolume robot(kDefaultGridSpacing_m, 0.1);
  Monitor monitor(fusing_settings(cameras), robot);
  const double t0 = test::cmu_walk().frames.front().timestamp;
  std::array<Eigen::Vector3d, kJointCount> truth;
  PoseError out;
  double sum = 0.0;
  std::size_t n = 0;
  for (const CameraDelivery& d : in) {
    if (!keep(d.frame)) continue;
    const MonitorEvent& e = monitor.process(d.frame);
    if (!e.frame_accepted || e.time < t0 + 0.4) continue;
    ++out.events;
    joint_positions_at(test::cmu_walk(), e.time, truth);
    for (Joint j : joints) {
      if (!e.repaired[j].observed()) {
        ++out.not_observed;
        continue;
      }
      sum += (e.repaired[j].position - truth[index(j)]).squaredNorm();
      ++n;
    }
  }
  for (std::uint32_t c = 0; c < monitor.estimator()->camera_count() && c < out.gated_r_elbow.size(); ++c)
    out.gated_r_elbow[c] = monitor.estimator()->counts(c).gated_by_joint[index(Joint::RElbow)];
  out.rms_m = n > 0 ? std::sqrt(sum / static_cast<double>(n)) : std::numeric_limits<double>::infinity();
  return out;
}

constexpr std::initializer_list<Joint> kLimbs = {Joint::RShoulder, Joint::RElbow, Joint::RWrist, Joint::LShoulder,
                                                 Joint::LElbow,    Joint::LWrist, Joint::RKnee,  Joint::LKnee};

std::vector<CameraDelivery> walk_seen_by(const std::vector<TrackerModel>& cameras) {
  return simulate_cameras(test::cmu_walk(), ur5(), {}, cameras);
}

TEST(EstimatorMonitor, TwoCamerasWithDifferentNoiseFusedGiveALowerErrorThanEachAlone) {
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 21, 0.0), test::plain_camera(1, 1.8, 22, 0.018)};
  const std::vector<CameraDelivery> in = walk_seen_by(cams);
  const PoseError fused = present_pose_error(cams, in, [](const SkeletonFrame&) { return true; }, kLimbs);
  const PoseError a = present_pose_error(cams, in, [](const SkeletonFrame& f) { return f.camera_id == 0; }, kLimbs);
  const PoseError b = present_pose_error(cams, in, [](const SkeletonFrame& f) { return f.camera_id == 1; }, kLimbs);
  ::testing::Test::RecordProperty("fused_rms_mm", std::to_string(1e3 * fused.rms_m));
  ::testing::Test::RecordProperty("camera_a_rms_mm", std::to_string(1e3 * a.rms_m));
  ::testing::Test::RecordProperty("camera_b_rms_mm", std::to_string(1e3 * b.rms_m));
  EXPECT_GT(fused.events, 100U);
  EXPECT_LT(fused.rms_m, a.rms_m);
  EXPECT_LT(fused.rms_m, b.rms_m);
  EXPECT_LT(a.rms_m, b.rms_m);  // the oracle sees the noise it was given
}

TEST(EstimatorMonitor, ACameraWithAConstantTenCentimetreBiasOnOneJointIsOutvoted) {
  // Three cameras; camera 2 reports the right elbow 10 cm off along x in every frame.
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 31, 0.0), test::plain_camera(1, 1.0, 32, 0.011),
                                          test::plain_camera(2, 1.0, 33, 0.022)};
  std::vector<CameraDelivery> in = walk_seen_by(cams);
  for (CameraDelivery& d : in)
    if (d.frame.camera_id == 2 && d.frame[Joint::RElbow].observed()) d.frame[Joint::RElbow].position.x() += 0.10;
  const PoseError fused = present_pose_error(cams, in, [](const SkeletonFrame&) { return true; }, {Joint::RElbow});
  const PoseError biased = present_pose_error(cams, in, [](const SkeletonFrame& f) { return f.camera_id == 2; }, {Joint::RElbow});
  const PoseError honest = present_pose_error(cams, in, [](const SkeletonFrame& f) { return f.camera_id != 2; }, {Joint::RElbow});
  std::size_t biased_elbows = 0;
  for (const CameraDelivery& d : in) biased_elbows += d.frame.camera_id == 2 && d.frame[Joint::RElbow].observed() ? 1 : 0;
  EXPECT_GT(biased.rms_m, 0.08);  // alone, the biased camera is believed
  // With the others it is outvoted: the fused elbow stays nearer the truth than to the biased
  // camera (half the bias), and that camera's elbow is gated in most of its frames, the others' rarely.
  EXPECT_LT(fused.rms_m, 0.05);
  EXPECT_LT(honest.rms_m, fused.rms_m + 1e-9);  // what the bias still costs: never less than without it
  EXPECT_GT(fused.gated_r_elbow[2], 0.8 * static_cast<double>(biased_elbows));
  EXPECT_LT(fused.gated_r_elbow[0] + fused.gated_r_elbow[1], 0.2 * static_cast<double>(biased_elbows));
  ::testing::Test::RecordProperty("fused_r_elbow_rms_mm", std::to_string(1e3 * fused.rms_m));
  ::testing::Test::RecordProperty("honest_r_elbow_rms_mm", std::to_string(1e3 * honest.rms_m));
}

TEST(EstimatorMonitor, AJointHiddenFromCameraAAndSeenByCameraBStaysObserved) {
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 41, 0.0), test::plain_camera(1, 1.0, 42, 0.018)};
  std::vector<CameraDelivery> in = walk_seen_by(cams);
  for (CameraDelivery& d : in)
    if (d.frame.camera_id == 0) d.frame.clear(Joint::RWrist);
  const PoseError fused = present_pose_error(cams, in, [](const SkeletonFrame&) { return true; }, {Joint::RWrist});
  const PoseError a = present_pose_error(cams, in, [](const SkeletonFrame& f) { return f.camera_id == 0; }, {Joint::RWrist});
  EXPECT_GT(fused.events, 100U);
  EXPECT_EQ(fused.not_observed, 0U);  // every cycle, camera B's wrist
  EXPECT_LT(fused.rms_m, 0.04);
  EXPECT_EQ(a.not_observed, a.events);  // camera A alone never observes it: carried or repaired
}

// A scenario of the real CMU walk beside a UR5 holding still, seen by two cameras (issue 13's
// `human.cameras`), fused by the estimator.
Scenario two_camera_walk(const test::TempDir& dir) {
  test::write_file(dir / "two.yaml",
                   test::walk_beside_still_ur5("  cameras:\n"
                                               "    - {camera: [2.5, 0.0, 1.6], occlusion: false, dropout: 0, seed: 5}\n"
                                               "    - {camera: [-2.0, 1.0, 2.2], occlusion: false, dropout: 0, start_offset: 0.018, seed: 6}\n",
                                               "monitor:\n"
                                               "  prediction: estimator\n"));
  return load_scenario(dir / "two.yaml");
}

struct ReplayCounts {
  std::size_t accepted_by_camera[2] = {0, 0};
  std::size_t no_data_after_seeing = 0;
};

ReplayCounts replay_counts(const Scenario& s) {
  ReplayCounts c;
  bool seeing = false;
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
    if (e.frame_accepted && e.camera_id < 2) ++c.accepted_by_camera[e.camera_id];
    if (seeing && e.reason == VerdictReason::NoData) ++c.no_data_after_seeing;
    seeing = seeing || e.frame_accepted;
  };
  (void)replay(s, sweep_schedule(s), o);
  return c;
}

TEST(EstimatorMonitor, TheReplayFeedsEveryCameraAndASilentCameraDegradesWithoutNoData) {
  const test::TempDir dir;
  Scenario s = two_camera_walk(dir);
  ASSERT_EQ(s.monitor.estimator.cameras.size(), 2U);  // one noise entry per camera
  const ReplayCounts both = replay_counts(s);
  EXPECT_GT(both.accepted_by_camera[0], 20U);
  EXPECT_GT(both.accepted_by_camera[1], 20U);
  EXPECT_EQ(both.no_data_after_seeing, 0U);

  // Camera 0 falls silent half-way: camera 1 alone keeps the monitor seeing.
  const double half = 0.5 * (s.camera_deliveries.front().arrival_s + s.camera_deliveries.back().arrival_s);
  Scenario silent = s;
  std::erase_if(silent.camera_deliveries, [half](const CameraDelivery& d) { return d.frame.camera_id == 0 && d.arrival_s > half; });
  const ReplayCounts one = replay_counts(silent);
  EXPECT_EQ(one.no_data_after_seeing, 0U);
  EXPECT_GT(one.accepted_by_camera[1], both.accepted_by_camera[1] / 2);

  // Both silent for 0.3 s (longer than the stale timeout): the fail-safe still says `no data`.
  Scenario blind = s;
  std::erase_if(blind.camera_deliveries, [half](const CameraDelivery& d) { return d.arrival_s > half && d.arrival_s < half + 0.3; });
  EXPECT_GT(replay_counts(blind).no_data_after_seeing, 0U);
}

TEST(EstimatorMonitor, SeveralCamerasWithoutTheEstimatorAreRefusedByTheReplay) {
  const test::TempDir dir;
  Scenario s = two_camera_walk(dir);
  s.monitor.prediction.mode = PredictionMode::ConstantVelocity;
  EXPECT_THROW((void)replay(s, sweep_schedule(s)), std::invalid_argument);
}

TEST(UncertaintyMargin, FollowsItsLawJointByJoint) {
  // By hand: k = 2, m_max = 0.05 m, v·s = 1.6 · 0.5 = 0.8 m.
  PredictionSettings p;
  p.shift_s = 0.5;
  p.uncertainty_sigmas = 2.0;
  p.max_uncertainty_margin_m = 0.05;
  SkeletonFrame present;
  PoseEstimate predicted;
  for (Joint j : kAllJoints) {
    present.observe(j, Eigen::Vector3d::Zero());
    predicted.pose.observe(j, Eigen::Vector3d::Zero());
    predicted.position_variance[index(j)] = 1e-4;  // σ 1 cm: 2σ = 2 cm, within both bounds
  }
  SkeletonFrame to = present;
  predicted.position_variance[index(Joint::LWrist)] = 0.01;  // σ 10 cm: the cap, 5 cm
  to[Joint::RAnkle].position = Eigen::Vector3d(0.79, 0.0, 0.0);  // 1 cm short of the ISO reach: 1 cm
  predicted.pose.clear(Joint::Nose);                              // not estimated: as unsure as the bounds allow
  const PartMargins m = uncertainty_margins(present, to, predicted, p);
  EXPECT_NEAR(m.r_arm, 0.02, 1e-12);
  EXPECT_NEAR(m.l_arm, 0.02, 1e-12);
  EXPECT_NEAR(m.r_hand, 0.02, 1e-12);  // the left wrist's doubt is not the right hand's
  EXPECT_NEAR(m.l_hand, 0.05, 1e-12);
  EXPECT_NEAR(m.r_leg, 0.02, 1e-12);
  EXPECT_NEAR(m.l_leg, 0.02, 1e-12);
  EXPECT_NEAR(m.r_foot, 0.01, 1e-12);  // the ISO reach bounds it
  EXPECT_NEAR(m.l_foot, 0.02, 1e-12);
  EXPECT_NEAR(m.torso, 0.02, 1e-12);
  EXPECT_NEAR(m.head, 0.05, 1e-12);
  to[Joint::LAnkle].position = Eigen::Vector3d(0.0, 0.795, 0.0);
  EXPECT_NEAR(uncertainty_margins(present, to, predicted, p).l_foot, 0.005, 1e-12);  // 0.8 − 0.795
  p.max_uncertainty_margin_m = 0.0;  // off
  const PartMargins off = uncertainty_margins(present, to, predicted, p);
  EXPECT_EQ(off.r_arm + off.l_arm + off.r_hand + off.l_hand + off.r_leg + off.l_leg + off.r_foot + off.l_foot + off.torso + off.head, 0.0);

  const BodyDimensions base;
  const BodyDimensions grown = grown_dimensions(base, m);
  EXPECT_DOUBLE_EQ(grown.arm_half_width_m, base.arm_half_width_m);  // limbs grow per side, below
  EXPECT_DOUBLE_EQ(grown.hand_half_width_m, base.hand_half_width_m);
  EXPECT_DOUBLE_EQ(grown.torso_half_depth_m, base.torso_half_depth_m + 0.02);
  EXPECT_DOUBLE_EQ(grown.head_left_head.x(), base.head_left_head.x() + 0.05);
  const JointWidening w = limb_widening(m);
  EXPECT_DOUBLE_EQ(w[index(Joint::RWrist)], 0.02);
  EXPECT_DOUBLE_EQ(w[index(Joint::LWrist)], 0.05);
  EXPECT_DOUBLE_EQ(w[index(Joint::RAnkle)], m.r_foot);
  EXPECT_DOUBLE_EQ(w[index(Joint::LKnee)], 0.02);
  EXPECT_DOUBLE_EQ(w[index(Joint::Neck)], 0.0);  // the trunk grows through the dimensions
}

}  // namespace
}  // namespace sweepwatch
