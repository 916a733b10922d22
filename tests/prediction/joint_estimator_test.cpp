#include "sweepwatch/prediction/joint_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "sweepwatch/sim/tracker_simulator.hpp"
#include "test_support.hpp"
#include "arrival_order.hpp"

// The joint estimator against oracles: a predict/update step worked out by hand, and fusion,
// gating and coasting measured against the true motion of the CMU walk seen by simulated cameras.
namespace sweepwatch {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

CameraNoise noise_of(const TrackerModel& m) { return CameraNoise{{m.noise_torso_m, m.noise_limb_m, m.noise_extremity_m}}; }

EstimatorSettings settings_for(const std::vector<TrackerModel>& cameras) {
  EstimatorSettings s;
  s.cameras.clear();
  for (const TrackerModel& m : cameras) s.cameras.push_back(noise_of(m));
  return s;
}

// Without a robot schedule nothing but the person could occlude (and these cameras test no lines of sight).
std::vector<CameraDelivery> deliveries(const std::vector<TrackerModel>& cameras) {
  return simulate_cameras(test::cmu_walk(), ur5(), {}, cameras);
}

// RMS position error (m) of the estimate against the true walk, over `joints` (all when empty), at
// every arrival of camera `cycle_camera` after `warm_up_s`, feeding the estimator every delivery
// that `keep` accepts, in order of arrival. Counts the joints reported missing in `missing`.
template <typename Keep>
double rms_error(JointEstimator& estimator, const std::vector<CameraDelivery>& in, Keep keep, std::uint32_t cycle_camera,
                 std::initializer_list<Joint> joints = {}, std::size_t* missing = nullptr, double warm_up_s = 0.4) {
  const double t0 = test::cmu_walk().frames.front().timestamp;
  std::array<Eigen::Vector3d, kJointCount> truth;
  PoseEstimate e;
  double sum = 0.0;
  std::size_t n = 0;
  for (const CameraDelivery& d : in) {
    SkeletonFrame f = d.frame;
    if (keep(f)) {
      const FrameUpdate u = estimator.update(f);
      EXPECT_EQ(u.status, EstimatorStatus::Ok);
    }
    if (d.frame.camera_id != cycle_camera || d.arrival_s < t0 + warm_up_s) continue;
    estimator.estimate(d.arrival_s, e);
    joint_positions_at(test::cmu_walk(), d.arrival_s, truth);
    const auto add = [&](Joint j) {
      if (e.pose[j].missing()) {
        if (missing != nullptr) ++*missing;
        return;
      }
      sum += (e.pose[j].position - truth[index(j)]).squaredNorm();
      ++n;
    };
    if (joints.size() == 0) {
      for (Joint j : kAllJoints) add(j);
    } else {
      for (Joint j : joints) add(j);
    }
  }
  EXPECT_GT(n, 0U);
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(n, 1)));
}

constexpr auto kAll = [](SkeletonFrame&) { return true; };

// ---------------------------------------------------------------------------------------------
// Closed form.

SkeletonFrame single_joint(double t, std::uint32_t camera, const Eigen::Vector3d& p, float confidence = 1.0F) {
  SkeletonFrame f;
  f.timestamp = t;
  f.camera_id = camera;
  f.observe(Joint::Neck, p, confidence);
  return f;
}

TEST(JointEstimator, OnePredictUpdateStepMatchesTheHandComputedNumbers) {
  // Constant velocity, torso σ = 0.01 m at confidence 1 (r = 1e-4 m²), q = 2 m²/s³. Two-point start
  // from z₁ (t = 0) and z₂ (t = 0.1): x = [z₂, (z₂ − z₁)/0.1], P = [1e-4, 1e-3; 1e-3, 2e-2]. Then z₃
  // at t = 0.15 (τ = 0.05):
  //   P⁻ = F P Fᵀ + Q:  P00 = 1e-4 + 2·0.05·1e-3 + 0.05²·2e-2 + 2·0.05³/3 = 3.3333…e-4
  //                     P01 = 1e-3 + 0.05·2e-2 + 2·0.05²/2 = 4.5e-3,  P11 = 2e-2 + 2·0.05 = 0.12
  //   S = P00 + r = 4.3333…e-4,  K = [P00, P01] / S = [0.769231, 10.384615]
  //   P00⁺ = P00·r/S = 7.6923e-5
  EstimatorSettings s;
  s.cameras = {CameraNoise{{0.01, 0.01, 0.01}}};
  s.process_noise = {2.0, 2.0, 2.0};
  s.min_confidence = 1.0;
  JointEstimator est(s);
  const Eigen::Vector3d z1(1.00, 2.00, 0.50), z2(1.01, 1.98, 0.50), z3(1.02, 1.97, 0.51);
  EXPECT_EQ(est.update(single_joint(0.0, 0, z1)).started, 1);
  EXPECT_EQ(est.update(single_joint(0.1, 0, z2)).started, 1);
  const FrameUpdate u = est.update(single_joint(0.15, 0, z3));
  EXPECT_EQ(u.accepted, 1);
  const double P00 = 1e-4 + 2 * 0.05 * 1e-3 + 0.05 * 0.05 * 2e-2 + 2 * 0.05 * 0.05 * 0.05 / 3;
  const double P01 = 1e-3 + 0.05 * 2e-2 + 2 * 0.05 * 0.05 / 2;
  const double S = P00 + 1e-4;
  const double k0 = P00 / S, k1 = P01 / S;
  EXPECT_NEAR(k0, 0.769231, 1e-6);
  EXPECT_NEAR(k1, 10.384615, 1e-6);
  PoseEstimate e;
  est.estimate(0.15, e);
  for (int a = 0; a < 3; ++a) {
    const double v = (z2[a] - z1[a]) / 0.1;
    const double predicted = z2[a] + 0.05 * v;
    const double nu = z3[a] - predicted;
    EXPECT_NEAR(e.pose[Joint::Neck].position[a], predicted + k0 * nu, 1e-12) << a;
    EXPECT_NEAR(e.velocity[index(Joint::Neck)][a], v + k1 * nu, 1e-9) << a;
  }
  EXPECT_NEAR(e.position_variance[index(Joint::Neck)], 7.6923077e-5, 1e-11);
  // A confidence of 0.5 doubles r: the same third step with r = 2e-4 gives K₀ = P00 / (P00 + 2e-4).
  s.min_confidence = 0.1;
  JointEstimator low(s);
  ASSERT_EQ(low.update(single_joint(0.0, 0, z1)).started, 1);
  ASSERT_EQ(low.update(single_joint(0.1, 0, z2)).started, 1);
  ASSERT_EQ(low.update(single_joint(0.15, 0, z3, 0.5F)).accepted, 1);
  low.estimate(0.15, e);
  const double k0_half = P00 / (P00 + 2e-4);
  EXPECT_NEAR(e.pose[Joint::Neck].position[0], z2[0] + 0.005 + k0_half * (z3[0] - z2[0] - 0.005), 1e-12);
}

TEST(JointEstimator, PredictionExtrapolatesTheVelocityAndPropagatesTheVariance) {
  // The state after the two-point start: x = z₂ = 1.01, v = 0.1 m/s, P = [1e-4, 1e-3; 1e-3, 2e-2].
  // The prediction filter starts as the tracking filter. Over s = 0.25 s: position z₂ + v·s;
  // variance P00 + 2 s P01 + s² P11 + q s³/3 with the prediction filter's q.
  EstimatorSettings s;
  s.cameras = {CameraNoise{{0.01, 0.01, 0.01}}};
  s.process_noise = {2.0, 2.0, 2.0};
  s.prediction_process_noise = {0.5, 0.5, 0.5};
  s.min_confidence = 1.0;
  s.missing_sigma_m = 1.0;
  JointEstimator est(s);
  ASSERT_EQ(est.update(single_joint(0.0, 0, {1.00, 0, 0})).started, 1);
  ASSERT_EQ(est.update(single_joint(0.1, 0, {1.01, 0, 0})).started, 1);
  PredictionSettings p;
  p.shift_s = 0.25;
  PoseEstimate e;
  est.predict(0.1, p, e);
  EXPECT_DOUBLE_EQ(e.time, 0.35);
  EXPECT_NEAR(e.pose[Joint::Neck].position.x(), 1.01 + 0.1 * 0.25, 1e-12);
  EXPECT_NEAR(e.position_variance[index(Joint::Neck)], 1e-4 + 2 * 0.25 * 1e-3 + 0.0625 * 2e-2 + 0.5 * 0.25 * 0.25 * 0.25 / 3, 1e-12);
  // The ISO 13855 cap: 0.1 m/s is far below it; at a cap of 0.02 m/s the shift moves 0.02·0.25 m.
  p.max_speed_mps = 0.02;
  est.predict(0.1, p, e);
  EXPECT_NEAR(e.pose[Joint::Neck].position.x(), 1.01 + 0.02 * 0.25, 1e-12);
}

TEST(JointEstimator, AStopIsDetectedAsAManoeuvreAndThePredictionStopsToo) {
  // The neck moves at 1 m/s along x for 2 s, then stands still; exact measurements at 27 Hz. Half a
  // second after the stop the pose predicted 0.25 s ahead must be where the neck stands; the
  // prediction filter without manoeuvre detection still carries most of the old velocity.
  const auto run = [](double manoeuvre_nis) {
    EstimatorSettings s;
    s.manoeuvre_nis = manoeuvre_nis;
    JointEstimator est(s);
    PoseEstimate e;
    PredictionSettings p;
    p.shift_s = 0.25;
    p.max_speed_mps = 10.0;
    double t = 0.0;
    for (int k = 0; t < 2.5; ++k) {
      t = k / 27.0;
      const FrameUpdate u = est.update(single_joint(t, 0, Eigen::Vector3d(std::min(t, 2.0), 0.0, 1.0)));
      EXPECT_EQ(u.gated, 0) << t;
    }
    est.predict(t, p, e);
    return e.pose[Joint::Neck].position.x() - 2.0;  // the neck stands at x = 2
  };
  const double with_detection = run(EstimatorSettings{}.manoeuvre_nis);
  const double without = run(1e12);
  EXPECT_LT(std::abs(with_detection), 0.02);
  EXPECT_GT(without, 0.1);  // the oracle can fail: 0.25 s at the old 1 m/s would be 0.25 m
}

// ---------------------------------------------------------------------------------------------
// Fusion, gating, coasting on the walk.

TEST(JointEstimator, TwoCamerasWithDifferentNoiseFusedBeatEachAlone) {
  // Over five seeds: camera A with the default noise, camera B with 1.8× it, at other phases.
  double fused_sum = 0.0, a_sum = 0.0, b_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, seed), test::plain_camera(1, 1.8, seed + 100, 0.013)};
    const std::vector<CameraDelivery> in = deliveries(cams);
    JointEstimator fused(settings_for(cams));
    JointEstimator a_alone(settings_for(cams));
    JointEstimator b_alone(settings_for(cams));
    const double fused_error = rms_error(fused, in, kAll, 0);
    const double a_error = rms_error(a_alone, in, [](SkeletonFrame& f) { return f.camera_id == 0; }, 0);
    const double b_error = rms_error(b_alone, in, [](SkeletonFrame& f) { return f.camera_id == 1; }, 0);
    EXPECT_LT(fused_error, a_error) << "seed " << seed;
    EXPECT_LT(a_error, b_error) << "seed " << seed;
    fused_sum += fused_error;
    a_sum += a_error;
    b_sum += b_error;
  }
  RecordProperty("rms_fused_mm", std::to_string(fused_sum / 5 * 1000));
  RecordProperty("rms_a_mm", std::to_string(a_sum / 5 * 1000));
  RecordProperty("rms_b_mm", std::to_string(b_sum / 5 * 1000));
  EXPECT_LT(fused_sum, 0.95 * a_sum);
}

TEST(JointEstimator, ACameraWithAConstantBiasOnOneJointIsOutvoted) {
  // Three cameras; camera 2 reports the right elbow 10 cm off along x, always. Without the gate the
  // fused elbow is pulled by about a third of that; with it, camera 2's elbow is gated.
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 11), test::plain_camera(1, 1.0, 12, 0.011), test::plain_camera(2, 1.0, 13, 0.022)};
  std::vector<CameraDelivery> in = deliveries(cams);
  std::size_t biased_elbows = 0;
  for (CameraDelivery& d : in)
    if (d.frame.camera_id == 2 && d.frame[Joint::RElbow].observed()) {
      d.frame[Joint::RElbow].position.x() += 0.10;
      ++biased_elbows;
    }
  JointEstimator gated(settings_for(cams));
  EstimatorSettings open_settings = settings_for(cams);
  open_settings.gate_chi2 = 1e12;
  JointEstimator open(open_settings);
  const double with_gate = rms_error(gated, in, kAll, 0, {Joint::RElbow});
  const double without_gate = rms_error(open, in, kAll, 0, {Joint::RElbow});
  const double others = rms_error(gated, in, kAll, 0, {Joint::LElbow});  // (continues the same run)
  EXPECT_GT(without_gate, 0.025);
  EXPECT_LT(with_gate, 0.5 * without_gate);
  EXPECT_LT(with_gate, 2.0 * others + 0.002);
  EXPECT_GT(gated.counts(2).gated_by_joint[index(Joint::RElbow)], 0.9 * static_cast<double>(biased_elbows));
  EXPECT_LT(gated.counts(0).gated_by_joint[index(Joint::RElbow)], 0.15 * static_cast<double>(biased_elbows));
  EXPECT_LT(gated.counts(1).gated_by_joint[index(Joint::RElbow)], 0.15 * static_cast<double>(biased_elbows));
}

TEST(JointEstimator, AWildPointIsGatedAndCountedForItsCamera) {
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 3), test::plain_camera(1, 1.0, 4, 0.017)};
  std::vector<CameraDelivery> in = deliveries(cams);
  JointEstimator est(settings_for(cams));
  std::array<Eigen::Vector3d, kJointCount> truth;
  PoseEstimate e;
  bool planted = false;
  for (CameraDelivery& d : in) {
    const bool plant = !planted && d.frame.camera_id == 1 && d.frame.timestamp > test::cmu_walk().frames.front().timestamp + 1.0;
    if (plant) d.frame[Joint::LWrist].position += Eigen::Vector3d(0.0, 0.0, 0.5);  // 0.5 m off: a wild point
    const std::uint64_t before = est.counts(1).gated;
    const FrameUpdate u = est.update(d.frame);
    if (plant) {
      planted = true;
      EXPECT_EQ(u.gated, 1);
      EXPECT_EQ(est.counts(1).gated, before + 1);
      EXPECT_EQ(est.counts(1).gated_by_joint[index(Joint::LWrist)], 1U);
      est.estimate(d.frame.timestamp, e);
      joint_positions_at(test::cmu_walk(), d.frame.timestamp, truth);
      EXPECT_LT((e.pose[Joint::LWrist].position - truth[index(Joint::LWrist)]).norm(), 0.05);
    }
  }
  ASSERT_TRUE(planted);
}

// FrameUpdate::measured names the joints a frame's measurements went into (accepted, or started
// or restarted a joint), never a gated one or one the frame did not have: by the rules of 6.9.
TEST(JointEstimator, AFrameNamesTheJointsItsMeasurementsUpdatedOrStarted) {
  JointEstimator est{EstimatorSettings{}};
  const auto frame = [](double t, std::initializer_list<std::pair<Joint, Eigen::Vector3d>> joints) {
    SkeletonFrame f;
    f.timestamp = t;
    for (const auto& [j, p] : joints) f.observe(j, p, 0.9F);
    return f;
  };
  const auto bit = [](Joint j) { return std::uint32_t{1} << index(j); };
  const Eigen::Vector3d neck(0.0, 0.0, 1.5), wrist(0.5, 0.0, 1.2);
  FrameUpdate u = est.update(frame(0.0, {{Joint::Neck, neck}, {Joint::RWrist, wrist}}));
  EXPECT_EQ(u.measured, bit(Joint::Neck) | bit(Joint::RWrist));  // both tentative: started
  u = est.update(frame(0.04, {{Joint::Neck, neck}, {Joint::RWrist, wrist}}));
  EXPECT_EQ(u.started, 2);
  EXPECT_EQ(u.measured, bit(Joint::Neck) | bit(Joint::RWrist));
  EXPECT_TRUE(u.measured_joint(Joint::RWrist));
  EXPECT_FALSE(u.measured_joint(Joint::LWrist));
  u = est.update(frame(0.08, {{Joint::Neck, neck}, {Joint::RWrist, wrist + Eigen::Vector3d(0.0, 0.0, 1.0)}}));  // a wild wrist
  EXPECT_EQ(u.accepted, 1);
  EXPECT_EQ(u.gated, 1);
  EXPECT_EQ(u.measured, bit(Joint::Neck));
  u = est.update(frame(0.12, {{Joint::RWrist, wrist}}));
  EXPECT_EQ(u.accepted, 1);
  EXPECT_EQ(u.measured, bit(Joint::RWrist));
}

TEST(JointEstimator, AJointHiddenFromOneCameraAndSeenByTheOtherStaysObserved) {
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 5), test::plain_camera(1, 1.0, 6, 0.018)};
  const std::vector<CameraDelivery> in = deliveries(cams);
  const auto hide_from_a = [](SkeletonFrame& f) {
    if (f.camera_id == 0) f.clear(Joint::RWrist);
    return true;
  };
  std::size_t missing = 0;
  JointEstimator both(settings_for(cams));
  const double error = rms_error(both, in, hide_from_a, 0, {Joint::RWrist}, &missing);
  EXPECT_EQ(missing, 0U);
  EXPECT_LT(error, 0.04);
  // The oracle can fail: camera A alone loses that wrist.
  JointEstimator a_alone(settings_for(cams));
  rms_error(a_alone, in, [&](SkeletonFrame& f) { return f.camera_id == 0 && hide_from_a(f); }, 0, {Joint::Neck}, nullptr);
  PoseEstimate e;
  a_alone.estimate(in.back().arrival_s, e);
  EXPECT_TRUE(e.pose[Joint::RWrist].missing());
  EXPECT_FALSE(e.pose[Joint::Neck].missing());
}

TEST(JointEstimator, ASilentCameraDegradesTheEstimateWithoutLosingAJoint) {
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 7), test::plain_camera(1, 1.0, 8, 0.018)};
  const std::vector<CameraDelivery> in = deliveries(cams);
  const double silent_from = test::cmu_walk().frames.front().timestamp + 1.2;
  const auto b_falls_silent = [&](SkeletonFrame& f) { return f.camera_id == 0 || f.timestamp < silent_from; };
  std::size_t missing = 0;
  JointEstimator est(settings_for(cams));
  // Measured over camera 1's silence only, against both cameras throughout.
  JointEstimator with_both(settings_for(cams));
  const double degraded = rms_error(est, in, b_falls_silent, 0, {}, &missing, silent_from - test::cmu_walk().frames.front().timestamp);
  const double full = rms_error(with_both, in, kAll, 0, {}, nullptr, silent_from - test::cmu_walk().frames.front().timestamp);
  EXPECT_EQ(missing, 0U);
  EXPECT_GT(degraded, full);         // one camera fewer: worse ...
  EXPECT_LT(degraded, 1.6 * full);   // ... but still an estimate of every joint
  EXPECT_GT(est.counts(0).accepted, est.counts(1).accepted);
}

TEST(JointEstimator, ACoastingJointGrowsItsVarianceAndEndsMissing) {
  const std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 9)};
  const std::vector<CameraDelivery> in = deliveries(cams);
  EstimatorSettings s = settings_for(cams);
  JointEstimator est(s);
  const double t0 = test::cmu_walk().frames.front().timestamp;
  double last = 0.0;
  for (const CameraDelivery& d : in) {
    if (d.frame.timestamp > t0 + 1.0) break;
    ASSERT_EQ(est.update(d.frame).status, EstimatorStatus::Ok);
    last = d.frame.timestamp;
  }
  PoseEstimate e;
  est.estimate(last, e);
  ASSERT_FALSE(e.pose[Joint::Neck].missing());
  double previous = e.position_variance[index(Joint::Neck)];
  double missing_after = kNaN;
  for (double tau = 0.01; tau < 5.0; tau += 0.01) {
    est.estimate(last + tau, e);
    if (e.pose[Joint::Neck].missing()) {
      missing_after = tau;
      break;
    }
    EXPECT_GT(e.position_variance[index(Joint::Neck)], previous) << tau;
    EXPECT_LE(e.position_variance[index(Joint::Neck)], s.missing_sigma_m * s.missing_sigma_m);
    previous = e.position_variance[index(Joint::Neck)];
  }
  ASSERT_FALSE(std::isnan(missing_after));
  // Past the bound the variance is over it: with q = 1 m²/s³ alone, q τ³/3 > 0.01 m² from τ = 0.31 s.
  EXPECT_LT(missing_after, 0.32);
  // A measurement after the bound starts the joint afresh.
  EXPECT_EQ(est.update(single_joint(last + missing_after + 0.01, 0, Eigen::Vector3d(0, 0, 1))).started, 1);
}

TEST(JointEstimator, BadInputIsACountedRejectionNeverAnUpdate) {
  EstimatorSettings s;
  s.cameras = {CameraNoise{}, CameraNoise{}};
  JointEstimator est(s);
  ASSERT_EQ(est.update(single_joint(1.0, 0, {1, 0, 1})).started, 1);
  ASSERT_EQ(est.update(single_joint(1.04, 0, {1, 0, 1})).started, 1);
  PoseEstimate before;
  est.estimate(1.05, before);

  EXPECT_EQ(est.update(single_joint(kNaN, 1, {1, 0, 1})).status, EstimatorStatus::BadTimestamp);
  EXPECT_EQ(est.update(single_joint(std::numeric_limits<double>::infinity(), 1, {1, 0, 1})).status, EstimatorStatus::BadTimestamp);
  EXPECT_EQ(est.counts(1).bad_timestamps, 2U);
  EXPECT_EQ(est.update(single_joint(1.05, 7, {1, 0, 1})).status, EstimatorStatus::UnknownCamera);
  EXPECT_EQ(est.unknown_camera_frames(), 1U);
  SkeletonFrame nan_joint = single_joint(1.05, 1, {1, 0, 1});
  nan_joint[Joint::Neck].position.y() = kNaN;
  const FrameUpdate n = est.update(nan_joint);
  EXPECT_EQ(n.status, EstimatorStatus::Ok);
  EXPECT_EQ(n.rejected, 1);
  EXPECT_EQ(est.counts(1).non_finite, 1U);
  // Time going backwards past the lag bound: rejected, counted.
  const FrameUpdate old = est.update(single_joint(1.04 - s.max_lag_s - 0.01, 1, {1, 0, 1}));
  EXPECT_EQ(old.rejected, 1);
  EXPECT_EQ(est.counts(1).too_old, 1U);
  // None of it moved the estimate.
  PoseEstimate after;
  est.estimate(1.05, after);
  EXPECT_EQ(after.pose[Joint::Neck].position, before.pose[Joint::Neck].position);
  EXPECT_EQ(after.position_variance[index(Joint::Neck)], before.position_variance[index(Joint::Neck)]);

  EstimatorSettings bad = s;
  bad.cameras.clear();
  EXPECT_THROW(JointEstimator{bad}, std::invalid_argument);
  bad = s;
  bad.cameras[1].sigma_m.limb = 0.0;
  EXPECT_THROW(JointEstimator{bad}, std::invalid_argument);
  bad = s;
  bad.gate_chi2 = kNaN;
  EXPECT_THROW(JointEstimator{bad}, std::invalid_argument);
}

TEST(JointEstimator, ALateCameraUpdatesOutOfSequenceAndStillHelps) {
  // Camera 1 delivers late, so its frames arrive after newer frames of camera 0: each is put in its
  // place in time. 30 ms late the two together beat camera 0 alone (24.4 against 25.9 mm RMS); the
  // later its frames come, the less they add to the estimate at camera 0's arrivals, but they never
  // make it worse by more than 2 % (60 / 100 / 150 ms: 26.2 / 25.9 / 25.9 mm). The approximate
  // out-of-sequence update used before was 10, 22 and 48 % worse than camera 0 alone there (28.4,
  // 31.5, 38.2 mm).
  for (const double latency : {0.030, 0.060, 0.100, 0.150}) {
    std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 21), test::plain_camera(1, 1.0, 22, 0.018)};
    cams[1].latency_s = latency;
    const std::vector<CameraDelivery> in = deliveries(cams);
    JointEstimator fused(settings_for(cams));
    JointEstimator alone(settings_for(cams));
    const double fused_error = rms_error(fused, in, kAll, 0);
    const double alone_error = rms_error(alone, in, [](SkeletonFrame& f) { return f.camera_id == 0; }, 0);
    if (latency < 0.05) {
      EXPECT_LT(fused_error, alone_error) << latency << " s late";
    } else {
      EXPECT_LT(fused_error, 1.02 * alone_error) << latency << " s late";
    }
    EXPECT_EQ(fused.counts(1).too_old, 0U) << latency << " s late";
    EXPECT_GT(fused.counts(1).accepted, 0.95 * static_cast<double>(fused.counts(1).frames * kJointCount)) << latency << " s late";
  }
}

// Every joint of `a` and `b` estimated and predicted at t: the same, bit for bit.
void expect_same_estimate(const JointEstimator& a, const JointEstimator& b, double t, const std::string& where) {
  PoseEstimate ea;
  PoseEstimate eb;
  a.estimate(t, ea);
  b.estimate(t, eb);
  PoseEstimate pa;
  PoseEstimate pb;
  PredictionSettings prediction;
  a.predict(t, prediction, pa);
  b.predict(t, prediction, pb);
  for (Joint j : kAllJoints) {
    const std::size_t i = index(j);
    ASSERT_EQ(ea.pose[j].missing(), eb.pose[j].missing()) << where << ", joint " << i;
    if (ea.pose[j].missing()) continue;
    EXPECT_EQ(ea.pose[j].position, eb.pose[j].position) << where << ", joint " << i;
    EXPECT_EQ(ea.velocity[i], eb.velocity[i]) << where << ", joint " << i;
    EXPECT_EQ(ea.position_variance[i], eb.position_variance[i]) << where << ", joint " << i;
    EXPECT_EQ(pa.pose[j].position, pb.pose[j].position) << where << ", joint " << i;
    EXPECT_EQ(pa.position_variance[i], pb.position_variance[i]) << where << ", joint " << i;
  }
}

TEST(JointEstimator, FramesInOrderOfArrivalGiveTheEstimateOfFramesInTimeOrder) {
  // The oracle: a second estimator fed every frame that has arrived so far, sorted by capture time
  // (equal times in order of arrival), from scratch. Three cameras, two of them late by 60 and
  // 150 ms, with the simulator's wild points (gated, restarting joints) and its noise.
  std::vector<TrackerModel> cams = {test::plain_camera(0, 1.0, 31), test::plain_camera(1, 1.5, 32, 0.011),
                                    test::plain_camera(2, 2.0, 33, 0.023)};
  cams[1].latency_s = 0.060;
  cams[2].latency_s = 0.150;
  const std::vector<CameraDelivery> in = deliveries(cams);
  ASSERT_GT(in.size(), 200U);
  JointEstimator arriving(settings_for(cams));
  std::size_t late = 0;
  double newest = -1e9;
  for (std::size_t n = 0; n < in.size(); ++n) {
    late += in[n].frame.timestamp < newest ? 1U : 0U;
    newest = std::max(newest, in[n].frame.timestamp);
    static_cast<void>(arriving.update(in[n].frame));
    if (n % 25 != 24 && n + 1 != in.size()) continue;
    JointEstimator in_time_order(settings_for(cams));
    test::feed_in_time_order(in, n + 1, in_time_order);
    expect_same_estimate(arriving, in_time_order, in[n].arrival_s, "after arrival " + std::to_string(n));
  }
  EXPECT_GT(late, in.size() / 3);  // the case is there: many frames came after newer ones
}

TEST(JointEstimator, ALateMeasurementBeyondTheKeptOnesIsPlacedOrRefusedNeverGuessed) {
  // Two measurements kept per joint. 1.00, 1.10, 1.20 arrive: 1.00 is forgotten (into the filter
  // before the kept ones). 1.05 then is older than every kept one but not than the forgotten one:
  // it is filtered into that filter and the kept ones again after it — the estimate equals the
  // four in time order. 0.99 is older than a forgotten one: too old, counted, nothing changes.
  // (restart_after_rejections is 3: one too-old measurement does not restart.)
  EstimatorSettings s;
  s.history_per_joint = 2;
  JointEstimator est(s);
  const auto at = [](double t) { return single_joint(t, 0, Eigen::Vector3d(0.3 * t, 0.1, 1.0 + 0.01 * t * t)); };
  for (double t : {1.00, 1.10, 1.20}) ASSERT_EQ(est.update(at(t)).rejected, 0);
  const FrameUpdate placed = est.update(at(1.05));
  EXPECT_EQ(placed.rejected, 0);
  EXPECT_EQ(placed.accepted + placed.started, 1);
  JointEstimator in_time_order(s);
  for (double t : {1.00, 1.05, 1.10, 1.20}) static_cast<void>(in_time_order.update(at(t)));
  expect_same_estimate(est, in_time_order, 1.25, "1.05 placed");

  const FrameUpdate refused = est.update(at(0.99));
  EXPECT_EQ(refused.rejected, 1);
  EXPECT_EQ(est.counts(0).too_old, 1U);
  expect_same_estimate(est, in_time_order, 1.25, "0.99 refused");

  // A timestamp far ahead (a sender's clock jumping) makes every true measurement too old: after
  // restart_after_rejections of them in a row the joint starts afresh from the last one, and the
  // next agreeing one runs it again.
  ASSERT_EQ(est.update(at(100.0)).rejected, 0);
  const std::uint64_t too_old = est.counts(0).too_old;
  for (double t : {1.30, 1.40, 1.50}) EXPECT_EQ(est.update(at(t)).rejected, 1) << t;
  EXPECT_EQ(est.counts(0).too_old, too_old + s.restart_after_rejections);
  EXPECT_EQ(est.update(at(1.60)).started, 1);
  PoseEstimate again;
  est.estimate(1.60, again);
  ASSERT_FALSE(again.pose[Joint::Neck].missing());
  EXPECT_LT((again.pose[Joint::Neck].position - at(1.60)[Joint::Neck].position).norm(), 1e-9);

  EstimatorSettings none = s;
  none.history_per_joint = 0;
  EXPECT_THROW(JointEstimator{none}, std::invalid_argument);
}

}  // namespace
}  // namespace sweepwatch
