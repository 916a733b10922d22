// The closed loop's reach for a robot that obeys its monitor (ScheduleReach with the governor's
// CommandCeiling, docs/DESIGN.md 6.6) against an independent oracle: a robot stepped in time by
// the governor's commands (its scale moved toward the command in force by at most the stopping
// deceleration or the ramp per 0.1 ms step, τ summed), the governor fed random verdicts at
// random frame times. The bound must hold every configuration such a robot reaches in the next
// 0.6 s (both ends), and both ends must be reached: the lower one by a stop now, the upper one by
// verdicts that ask for full scale at every millisecond.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sweepwatch/monitor/reaction.hpp"
#include "sweepwatch/monitor/speed_governor.hpp"
#include "sweepwatch/robot/schedule_clock.hpp"

namespace sweepwatch {
namespace {

constexpr long kStepsPerSecond = 10000;  // the oracle's step, 0.1 ms; every verdict falls on one
constexpr double kStep_s = 1.0 / kStepsPerSecond;

ReactionSettings settings() {
  ReactionSettings s;  // the UR5's stop (0.53 s), ramp 2 / s, resume after 0.3 s
  s.resume_after_s = 0.3;
  s.speed_ramp_up_per_s = 2.0;
  return s;
}

// The robot and the governor that commands it, stepped together.
struct ObeyingRobot {
  SpeedGovernor governor;
  ScheduleClockLimits limits;
  long step = 0;  // wall time = step · kStep_s
  double tau = 0.0;
  double k = 0.0;
  double commanded = 0.0;

  [[nodiscard]] double time() const { return static_cast<double>(step) * kStep_s; }
  // One verdict now: the governor's command is the one the robot follows from now on.
  void verdict(double demand, bool hazard) { commanded = governor.update(time(), demand, hazard); }
  void run(long steps) {
    for (long i = 0; i < steps; ++i, ++step) {
      const double k0 = k;
      k = commanded < k ? std::max(commanded, k - limits.deceleration_per_s * kStep_s)
                        : std::min(commanded, k + limits.ramp_up_per_s * kStep_s);
      tau += 0.5 * (k0 + k) * kStep_s;
    }
  }
};

// A random verdict: a stop, a slow or full scale, with or without a predicted contact.
void random_verdict(ObeyingRobot& robot, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pick = unit(rng);
  const double demand = pick < 0.2 ? 0.0 : pick < 0.5 ? 1.0 : unit(rng);
  robot.verdict(demand, demand < 1.0 && unit(rng) < 0.7);
}

// Frame gaps of 1/30 to 1/24 s, now and then a longer one (a blind spell within the timeout).
long random_gap(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double gap = unit(rng) < 0.1 ? 0.05 + 0.06 * unit(rng) : 1.0 / 30.0 + (1.0 / 24.0 - 1.0 / 30.0) * unit(rng);
  return std::max(1L, std::lround(gap * kStepsPerSecond));
}

TEST(ObeyingRobotReach, HoldsEveryConfigurationTheGovernorsCommandsCanReach) {
  const ReactionSettings s = settings();
  const ScheduleClockLimits limits = robot_clock_limits(s);
  std::mt19937 rng(2026);
  int tighter = 0;  // states where the ceiling keeps the upper end ≥ 10 ms of schedule below any-command's
  constexpr int kTrials = 300;
  for (int trial = 0; trial < kTrials; ++trial) {
    ObeyingRobot robot{SpeedGovernor(s), limits};
    robot.step = 20000;  // 2 s
    robot.tau = 1.0;
    // A random history up to a frame: the present state (k, the command in force, a held stop).
    const int history = std::uniform_int_distribution<int>(1, 60)(rng);
    for (int i = 0; i < history; ++i) {
      random_verdict(robot, rng);
      robot.run(random_gap(rng));
    }
    const double t0 = robot.time();
    const ScheduleReach reach(limits, t0, robot.tau, robot.k, robot.k, robot.governor.ceiling(t0));
    const ScheduleReach any_command(limits, t0, robot.tau, robot.k, robot.k);
    if (reach.latest(t0 + 0.5) < any_command.latest(t0 + 0.5) - 0.01) ++tighter;
    // Random futures: every one inside the bound at every step.
    for (int future = 0; future < 6; ++future) {
      ObeyingRobot f = robot;
      long next = 0;
      for (long i = 0; i < 6000; ++i) {
        if (i == next) {
          random_verdict(f, rng);
          next += random_gap(rng);
        }
        f.run(1);
        ASSERT_GE(f.tau, reach.earliest(f.time()) - 1e-6) << trial << " " << future << " " << f.time() - t0;
        ASSERT_LE(f.tau, reach.latest(f.time()) + 1e-6) << trial << " " << future << " " << f.time() - t0;
      }
    }
    // Both ends are reached: a stop now and held meets the lower end; the upper one is met within
    // the ramp over 1 ms by verdicts without a contact asking for full scale, one now, none while
    // a held stop cannot end (the governor's ramp then counts from now), then one every millisecond.
    const double held_until = robot.governor.ceiling(t0).held_until_s;
    ObeyingRobot slowest = robot, fastest = robot;
    bool released = false;  // the first verdict after the hold (strictly after: a verdict at its end still holds)
    for (int ms = 0; ms < 600; ++ms) {
      slowest.verdict(0.0, true);
      slowest.run(10);
      for (int tenth = 0; tenth < 10; ++tenth) {
        const bool release = !released && fastest.time() > held_until + 1e-9;
        if ((ms == 0 && tenth == 0) || release || (released && tenth == 0)) fastest.verdict(1.0, false);
        released = released || release;
        fastest.run(1);
      }
      ASSERT_NEAR(slowest.tau, reach.earliest(slowest.time()), 1e-6) << trial << " " << ms;
      ASSERT_NEAR(fastest.tau, reach.latest(fastest.time()), 2e-3) << trial << " " << ms;
    }
  }
  // The histories hold braking and held robots, where the ceiling matters (not a vacuous test).
  EXPECT_GT(tighter, kTrials / 10);
}

// What the robot can do between two verdicts it obeys: each verdict may raise its command by the
// ramp × the time since the one before, at once, so a robot held at a slow scale by steady
// verdicts speeds up from the next one on, a period later, not a reaction time T_r later: the
// reach cannot wait T_r before it lets the scale rise.
TEST(ObeyingRobotReach, ASteadySlowRobotSpeedsUpFromTheNextVerdictNotAReactionTimeLater) {
  const ReactionSettings s = settings();
  const ScheduleClockLimits limits = robot_clock_limits(s);
  ObeyingRobot robot{SpeedGovernor(s), limits};
  const long period = kStepsPerSecond / 30;
  for (int i = 0; i < 40; ++i) {  // 1.3 s of verdicts asking for 0.4 (a contact predicted from the
    robot.verdict(0.4, i >= 10);  // 10th on, once it runs): the robot runs at 0.4
    robot.run(period);
  }
  ASSERT_NEAR(robot.k, 0.4, 1e-12);
  const double t0 = robot.time(), tau0 = robot.tau;
  const ScheduleReach reach(limits, t0, tau0, robot.k, robot.k, robot.governor.ceiling(t0));
  ObeyingRobot fastest = robot;
  const long reaction = std::lround(s.reaction_time_s() * kStepsPerSecond);
  for (long i = 0; i < reaction; i += period) {
    fastest.verdict(1.0, false);
    fastest.run(std::min(period, reaction - i));
  }
  EXPECT_GT(fastest.tau, tau0 + 0.4 * s.reaction_time_s() + 1e-3);  // beyond "no rise before T_r"
  EXPECT_LE(fastest.tau, reach.latest(fastest.time()) + 1e-6);
  EXPECT_NEAR(reach.latest(t0 + 0.3), ScheduleReach(limits, t0, tau0, 0.4, 0.4).latest(t0 + 0.3), 1e-12);
}

// A stop held by the governor: a robot braking toward rest keeps braking and stays at rest until
// the hold may end (resume_after_s after the stop), then ramps up.
TEST(ObeyingRobotReach, AHeldStopKeepsTheRobotAtRestUntilTheHoldMayEnd) {
  const ReactionSettings s = settings();
  const ScheduleClockLimits limits = robot_clock_limits(s);
  ObeyingRobot robot{SpeedGovernor(s), limits};
  robot.k = 0.5;
  robot.verdict(0.0, true);  // a stop at t = 0 from scale 0.5
  robot.run(1000);           // 0.1 s: still braking
  const double t0 = robot.time();
  const ScheduleReach reach(limits, t0, robot.tau, robot.k, robot.k, robot.governor.ceiling(t0));
  const double d = limits.deceleration_per_s;
  const double rest_tau = 0.5 * 0.5 * 0.5 / d;  // it rests 0.5 / d = 0.265 s after the stop
  EXPECT_NEAR(reach.latest(0.5 / d), rest_tau, 1e-9);
  EXPECT_NEAR(reach.latest(s.resume_after_s), rest_tau, 1e-9);
  EXPECT_NEAR(reach.latest(s.resume_after_s + 0.2), rest_tau + 0.5 * 2.0 * 0.2 * 0.2, 1e-9);
  EXPECT_NEAR(reach.first_time_reaching(rest_tau + 1e-3), s.resume_after_s + std::sqrt(2.0 * 1e-3 / 2.0), 1e-9);
  // Told anything, it could have sped up at once.
  EXPECT_GT(ScheduleReach(limits, t0, robot.tau, robot.k, robot.k).latest(s.resume_after_s), rest_tau + 0.05);
}

}  // namespace
}  // namespace sweepwatch
