// The monitor in PredictionMode::Estimator (issue 13) against oracles: the present pose it sweeps
// from, measured against the true CMU walk seen by simulated cameras; the replay of a scenario with
// several cameras, with one falling silent; and the uncertainty margin's law by hand.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sweepwatch/human/boundary_curves.hpp"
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

// The CMU walk's first pose, still, every joint observed at confidence c and exact.
SkeletonFrame still_pose(double t, std::uint32_t camera, float c) {
  SkeletonFrame f = test::cmu_walk().frames.front();
  for (Joint j : kAllJoints) f.observe(j, f[j].position, c);
  f.timestamp = t;
  f.camera_id = camera;
  return f;
}

// Location 5, seed 5049 of the dither test (EVALUATION.md): a wrist only camera 1 sees, hidden past
// the coasting bound, restarts from two measurements 8 cm apart, whose difference is its velocity
// (−2.2 m/s); then only camera 0's frames, without the wrist and half a period later, arrive. By
// 6.9's Q worked by hand (σ² = r + 2τr/Δ + τ²(r₀ + r)/Δ² + qτ³/3, r₀ = 0.02²/0.9, r = 0.02²/0.5,
// Δ = 1/27 s, q = 8) the estimate is σ 4.4 cm unsure after τ = Δ/2, within what the margin covers
// (0.10 / 2), and 8.0 cm after 3Δ/2, beyond it: from then on the present wrist stays where camera 1
// last saw it, carried from the elbow (exact here) by the offset of that sighting — neither the
// estimate flown on by that velocity (16 cm off) nor the estimate of Δ/2 (8 cm off, not a sighting).
TEST(EstimatorMonitor, ARestartedWristStaysWhereItWasLastSeenInsteadOfFlyingOnItsTwoPointVelocity) {
  MonitorSettings s;
  s.prediction.mode = PredictionMode::Estimator;
  s.estimator.cameras.assign(2, CameraNoise{});
  const SweptVolume robot(kDefaultGridSpacing_m, 0.1);
  Monitor monitor(s, robot);
  const double dt = 1.0 / 27.0;
  const Eigen::Vector3d truth = still_pose(0.0, 0, 0.9F)[Joint::RWrist].position;
  const Eigen::Vector3d last_seen = truth - Eigen::Vector3d(0.04, 0.0, 0.0);
  for (int i = 0; i <= 42; ++i) {
    const double t = i * dt;
    if (i <= 40) {  // then camera 1's frames no longer arrive
      SkeletonFrame b = still_pose(t, 1, 0.9F);
      if (i >= 27 && i < 39) b.clear(Joint::RWrist);                                    // hidden 0.44 s
      if (i == 39) b[Joint::RWrist].position = truth + Eigen::Vector3d(0.04, 0.0, 0.0);  // the restart ...
      if (i == 40) b.observe(Joint::RWrist, last_seen, 0.5F);                           // ... 8 cm from it
      const MonitorEvent& eb = monitor.process(b);
      if (i == 40) {
        ASSERT_TRUE(eb.frame_accepted);
        EXPECT_TRUE(eb.repaired[Joint::RWrist].observed());  // started: at its measurement
        EXPECT_LT((eb.repaired[Joint::RWrist].position - last_seen).norm(), 1e-9);
      }
    }
    SkeletonFrame a = still_pose(t + 0.5 * dt, 0, 0.9F);
    a.clear(Joint::RWrist);  // camera 0 never sees it
    const MonitorEvent& ea = monitor.process(a);
    ASSERT_TRUE(ea.frame_accepted) << i;
    if (i == 40) {
      EXPECT_TRUE(ea.repaired[Joint::RWrist].observed());  // the estimate, still covered
    }
    if (i >= 41) {
      EXPECT_EQ(ea.repaired[Joint::RWrist].status, JointStatus::Repaired) << i;  // carried
      EXPECT_LT((ea.repaired[Joint::RWrist].position - last_seen).norm(), 1e-9)
          << i << ": " << (ea.repaired[Joint::RWrist].position - truth).transpose();
    }
  }
}

// The present pose is an estimate too: with the estimator it grows by k·σ of each joint's estimate
// (its part's largest), as the predicted pose by the prediction's. On a body's second frame every
// joint has just started from two exact measurements, so σ² is that frame's measurement variance,
// σ_class² / c (Q of 6.9: x = z₂, P₀₀ = r₂), far below the cap.
TEST(EstimatorMonitor, ThePresentPoseGrowsByTheEstimatesUncertainty) {
  MonitorSettings s;
  s.prediction.mode = PredictionMode::Estimator;
  const SweptVolume robot(kDefaultGridSpacing_m, 0.1);
  Monitor monitor(s, robot);
  constexpr float kC = 0.9F;
  EXPECT_FALSE(monitor.process(still_pose(0.0, 0, kC)).frame_accepted);  // tentative: two are needed
  const MonitorEvent& e = monitor.process(still_pose(1.0 / 27.0, 0, kC));
  ASSERT_TRUE(e.frame_accepted);
  for (Joint j : kAllJoints) ASSERT_TRUE(e.repaired[j].observed()) << joint_name(j);
  const CameraNoise noise;
  const auto two_sigma = [&](double sigma) { return 2.0 * sigma / std::sqrt(static_cast<double>(kC)); };
  PartMargins m;
  m.torso = two_sigma(noise.sigma_m.torso);
  m.r_arm = m.l_arm = m.r_leg = m.l_leg = two_sigma(noise.sigma_m.limb);  // shoulder, elbow; hip < knee
  m.r_hand = m.l_hand = m.r_foot = m.l_foot = m.head = two_sigma(noise.sigma_m.extremity);
  BodyProfile grown = s.profile;
  grown.dimensions = grown_dimensions(s.profile.dimensions, m);
  const JointWidening widening = limb_widening(m);
  CurveSet expected = make_human_curve_set();
  ASSERT_EQ(build_human_curves(e.repaired, grown, expected, nullptr, &widening), CurveStatus::Ok);
  const CurveSet& present = monitor.newest_curves();
  ASSERT_TRUE(present.same_layout(expected));
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.points.size(); ++i) worst = std::max(worst, (present.points[i] - expected.points[i]).norm());
  EXPECT_LT(worst, 1e-12);
  CurveSet bare = make_human_curve_set();
  ASSERT_EQ(build_human_curves(e.repaired, s.profile, bare), CurveStatus::Ok);
  double grew = 0.0;
  for (std::size_t i = 0; i < bare.points.size(); ++i) grew = std::max(grew, (present.points[i] - bare.points[i]).norm());
  EXPECT_GT(grew, 0.01);  // not the bare pose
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
