// The graded reaction: the law of monitor/reaction.hpp against hand-worked figures, the speed
// governor's hysteresis, and the separation against dense sampling of the capsules.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sweepwatch/monitor/reaction.hpp"
#include "sweepwatch/monitor/separation.hpp"
#include "sweepwatch/monitor/speed_governor.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// T_r = 0.05 + 0.05 = 0.1 s; a robot that stops in 0.5 s over 0.5 m from 1 m/s; C = 0.05 m.
ReactionSettings worked_settings() {
  ReactionSettings s;
  s.stopping = {0.5, 0.5, 1.0, "test"};
  s.camera_period_s = 0.05;
  s.cycle_s = 0.05;
  s.intrusion_m = 0.05;
  return s;
}

ReactionInput input(double ttc, double separation) {
  ReactionInput in;
  in.time_to_contact_s = ttc;
  in.window_s = 0.5;
  in.human_speed_mps = 1.0;
  in.robot_speed_mps = 1.0;
  in.separation_m = separation;
  return in;
}

TEST(Reaction, StopsWhenTheContactComesBeforeTheRobotCouldStop) {
  // T_r + T_s(1 m/s) = 0.1 + 0.5 = 0.6 s; the window is 0.5 s, so at 1 m/s every contact stops.
  const ReactionSettings s = worked_settings();
  const ReactionDemand d = protective_speed_scale(input(0.45, 10.0), s);
  EXPECT_DOUBLE_EQ(d.stopping_time_s, 0.6);
  EXPECT_EQ(d.speed_scale, 0.0);
}

TEST(Reaction, ScaleByTimeIsTheWindowShareLeftAfterTheStoppingTime) {
  // At 0.2 m/s: T_s = 0.5 · 0.2 = 0.1 s, T_r + T_s = 0.2 s; with S far away only time counts.
  const ReactionSettings s = worked_settings();
  ReactionInput in = input(0.45, 10.0);
  in.robot_speed_mps = 0.2;
  ReactionDemand d = protective_speed_scale(in, s);
  EXPECT_NEAR(d.stopping_time_s, 0.2, 1e-12);
  EXPECT_NEAR(d.scale_by_time, (0.45 - 0.2) / 0.5, 1e-12);
  EXPECT_NEAR(d.speed_scale, 0.5, 1e-12);
  // Sooner, more: at 0.3 s the scale is (0.3 − 0.2) / 0.5; at the stopping time, a stop.
  in.time_to_contact_s = 0.3;
  EXPECT_NEAR(protective_speed_scale(in, s).speed_scale, 0.2, 1e-12);
  in.time_to_contact_s = 0.2;
  EXPECT_EQ(protective_speed_scale(in, s).speed_scale, 0.0);
}

TEST(Reaction, ScaleBySeparationKeepsTheProtectiveSeparationDistance) {
  // S_p(k) = v_h (T_r + T_s(k)) + k v_r T_r + S_s(k) + C = 1·(0.1 + 0.5k) + 0.1k + 0.5k² + 0.05
  //        = 0.15 + 0.6k + 0.5k²;  S_p(0.5) = 0.575 m, so S = 0.575 m allows exactly k = 0.5.
  const ReactionSettings s = worked_settings();
  EXPECT_NEAR(protective_speed_scale(input(0.45, 0.575), s).scale_by_separation, 0.5, 1e-12);
  // S_p(1) = 1.25 m: farther, full speed as far as the separation goes.
  EXPECT_EQ(protective_speed_scale(input(0.45, 1.25), s).scale_by_separation, 1.0);
  // Closer than S_p(0) = 0.15 m: no speed keeps it, a stop whatever the time.
  ReactionInput close = input(0.45, 0.149);
  close.robot_speed_mps = 0.01;
  EXPECT_EQ(protective_speed_scale(close, s).scale_by_separation, 0.0);
  EXPECT_EQ(protective_speed_scale(close, s).speed_scale, 0.0);
}

TEST(Reaction, TheSmallerOfTheTwoScalesIsCommanded) {
  const ReactionSettings s = worked_settings();
  ReactionInput in = input(0.45, 0.575);  // k_sep = 0.5 at v_r = 1 m/s; recompute for 0.2 m/s:
  in.robot_speed_mps = 0.2;
  // S_p(k) = 1·(0.1 + 0.5·0.2k) + 0.2k·0.1 + 0.5·0.04k² + 0.05 = 0.15 + 0.12k + 0.02k²; S_p(1) = 0.29 m.
  in.separation_m = 0.15 + 0.12 * 0.3 + 0.02 * 0.09;  // exactly k_sep = 0.3, below k_time = 0.5
  const ReactionDemand d = protective_speed_scale(in, s);
  EXPECT_NEAR(d.scale_by_separation, 0.3, 1e-12);
  EXPECT_NEAR(d.speed_scale, 0.3, 1e-12);
}

TEST(Reaction, UnknownSeparationFollowsTimeAloneAndGarbageStops) {
  const ReactionSettings s = worked_settings();
  ReactionInput in = input(0.45, std::numeric_limits<double>::quiet_NaN());
  in.robot_speed_mps = 0.2;
  EXPECT_EQ(protective_speed_scale(in, s).scale_by_separation, 1.0);
  EXPECT_NEAR(protective_speed_scale(in, s).speed_scale, 0.5, 1e-12);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    ReactionInput g = in;
    g.robot_speed_mps = bad;
    EXPECT_EQ(protective_speed_scale(g, s).speed_scale, 0.0) << bad;
    g = in;
    g.time_to_contact_s = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(protective_speed_scale(g, s).speed_scale, 0.0);
  }
}

TEST(Reaction, ARobotAtRestIsLimitedByTimeOnly) {
  const ReactionSettings s = worked_settings();
  ReactionInput in = input(0.45, 0.2);  // S > S_p(0) = 0.15 m
  in.robot_speed_mps = 0.0;
  const ReactionDemand d = protective_speed_scale(in, s);
  EXPECT_EQ(d.scale_by_separation, 1.0);
  EXPECT_NEAR(d.speed_scale, (0.45 - 0.1) / 0.5, 1e-12);
}

TEST(SpeedGovernor, StartsStoppedFallsAtOnceRisesAtTheRampAndHoldsAStop) {
  ReactionSettings s;
  s.resume_after_s = 0.3;
  s.speed_ramp_up_per_s = 2.0;
  SpeedGovernor g(s);
  EXPECT_EQ(g.commanded(), 0.0);
  EXPECT_EQ(g.update(0.0, 1.0, false), 0.0);  // no time has passed: nothing to ramp over
  EXPECT_NEAR(g.update(0.1, 1.0, false), 0.2, 1e-12);
  EXPECT_TRUE(g.ramping());
  EXPECT_NEAR(g.update(0.2, 1.0, false), 0.4, 1e-12);
  EXPECT_NEAR(g.update(0.3, 0.25, true), 0.25, 1e-12);  // falls at once
  EXPECT_NEAR(g.update(0.4, 1.0, false), 0.45, 1e-12);
  EXPECT_EQ(g.update(0.5, 0.0, true), 0.0);  // a stop
  // A slow demand with a predicted contact keeps it stopped: no 0.3 s without one yet.
  EXPECT_EQ(g.update(0.6, 0.8, true), 0.0);
  EXPECT_TRUE(g.holding_stop());
  EXPECT_EQ(g.update(0.8, 1.0, false), 0.0);  // 0.2 s since the last contact
  EXPECT_EQ(g.update(0.85, 1.0, false), 0.0);
  EXPECT_NEAR(g.update(0.95, 1.0, false), 0.2, 1e-12);  // 0.35 s: leaves the stop, ramps from 0
  for (double t = 1.0; t < 2.0; t += 0.1) (void)g.update(t, 1.0, false);
  EXPECT_EQ(g.commanded(), 1.0);
  EXPECT_NEAR(g.update(2.0, std::numeric_limits<double>::quiet_NaN(), false), 0.0, 0.0);  // NaN is a stop
}

TEST(SpeedGovernor, AHoldIsTheLastStopsOwnUntilResumeAfterHasPassedSinceThatStop) {
  ReactionSettings s;
  s.resume_after_s = 0.3;
  s.speed_ramp_up_per_s = 2.0;
  SpeedGovernor g(s);
  for (double t = 0.0; t < 0.9; t += 0.1) (void)g.update(t, 1.0, false);
  ASSERT_EQ(g.commanded(), 1.0);
  EXPECT_EQ(g.update(1.0, 0.0, true), 0.0);  // a stop demanded: not held, asked for
  EXPECT_FALSE(g.holding_stop());
  EXPECT_FALSE(g.holding_last_stop());
  // Slow demands with a predicted contact: held; within 0.3 s of the stop the stop's own hold.
  EXPECT_EQ(g.update(1.1, 0.5, true), 0.0);
  EXPECT_TRUE(g.holding_last_stop());
  EXPECT_EQ(g.update(1.25, 0.5, true), 0.0);
  EXPECT_TRUE(g.holding_last_stop());
  // 0.35 s after the stop, 0.1 s after the last contact: only the contacts (no stop) hold it.
  EXPECT_EQ(g.update(1.35, 0.5, true), 0.0);
  EXPECT_TRUE(g.holding_stop());
  EXPECT_FALSE(g.holding_last_stop());
  EXPECT_EQ(g.update(1.5, 0.5, true), 0.0);
  EXPECT_FALSE(g.holding_last_stop());
  // 0.35 s without a contact: leaves the stop, ramps from 0 over the 0.35 s since the last update.
  EXPECT_NEAR(g.update(1.85, 1.0, false), 0.7, 1e-12);
  EXPECT_FALSE(g.holding_stop());
  EXPECT_FALSE(g.holding_last_stop());
  // NaN is a stop demand too: the hold after it is its own.
  EXPECT_EQ(g.update(2.0, std::numeric_limits<double>::quiet_NaN(), false), 0.0);
  EXPECT_EQ(g.update(2.1, 0.5, true), 0.0);
  EXPECT_TRUE(g.holding_last_stop());
}

// The robot at a pose and a person reduced to one bone: the separation against the capsules
// sampled densely (points along each axis), an oracle that does not use segment_distance.
TEST(Separation, AgreesWithDenseSamplingOfTheCapsules) {
  const RobotModel robot = ur5();
  const BodyDimensions body;
  SeparationMeter meter(robot, body);
  const RobotCapsules capsules(robot);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q;
    for (Eigen::Index k = 0; k < 6; ++k) q[k] = u(rng) * 2.5;
    RobotPose pose;
    forward_kinematics(robot, q, pose);
    SkeletonFrame f;  // only a forearm: elbow → wrist (radius arm_half_width) and the hand beyond it
    const double elbow_x = u(rng), elbow_y = u(rng), elbow_z = 0.5 + 0.5 * u(rng);
    const Eigen::Vector3d elbow(elbow_x, elbow_y, elbow_z);
    const Eigen::Vector3d wrist = elbow + Eigen::Vector3d(0.25, 0.0, 0.0);
    f.observe(Joint::RElbow, elbow, 1.0F);
    f.observe(Joint::RWrist, wrist, 1.0F);
    const Eigen::Vector3d tip = wrist + Eigen::Vector3d(body.hand_length_m, 0.0, 0.0);
    double best = std::numeric_limits<double>::infinity();
    constexpr int kSamples = 400;
    for (const LinkCapsule& l : capsules.capsules())
      for (int i = 0; i <= kSamples; ++i)
        for (int j = 0; j <= kSamples / 4; ++j) {
          const Eigen::Vector3d a = pose.body[l.body] * l.a;
          const Eigen::Vector3d b = pose.body[l.body] * l.b;
          const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / kSamples);
          const double s = static_cast<double>(j) / (kSamples / 4);
          const Eigen::Vector3d forearm = elbow + (wrist - elbow) * s;
          const Eigen::Vector3d hand = wrist + (tip - wrist) * s;
          best = std::min({best, (p - forearm).norm() - l.radius_m - body.arm_half_width_m,
                           (p - hand).norm() - l.radius_m - body.hand_half_width_m});
        }
    const double got = meter.measure(f, q);
    // Sampling overestimates the true minimum by at most half a sample step on each axis.
    EXPECT_LE(got, std::max(0.0, best) + 1e-12) << trial;
    EXPECT_GE(got, std::max(0.0, best - 0.01)) << trial;
  }
}

TEST(Separation, AFrameWithoutBonesIsInfinitelyFar) {
  SeparationMeter meter(ur5(), BodyDimensions{});
  EXPECT_TRUE(std::isinf(meter.measure(SkeletonFrame{}, JointVector::Zero())));
}

}  // namespace
}  // namespace sweepwatch
