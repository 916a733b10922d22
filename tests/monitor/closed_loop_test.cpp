// The closed loop (docs/DESIGN.md 6.6): a robot held back by a slow verdict is where its schedule
// time says, not where its plan would be by now. Oracles: the ground truth's capsules at the pose
// the robot can actually be at, over a wall-clock scan of the fastest the robot can catch up.
#include <gtest/gtest.h>

#include <cmath>

#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/robot/schedule_clock.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"
#include "arm_beside_person.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

using Cell = test::ArmBesidePerson;

TaskSchedule task(const std::vector<double>& t, const std::vector<JointVector>& q) {
  RobotTask k;
  k.trajectory.t = t;
  k.trajectory.q = q;
  return {k};
}

SweptVolume sweep_of(const RobotModel& ur, const TaskSchedule& schedule) {
  SweptVolume v(0.01, 0.1);
  EXPECT_EQ(sweep_robot_task(RobotCapsules(ur), schedule.front(), {}, v), SweepStatus::Ok);
  return v;
}

// The last of two frames of the standing person at wall times t and t + 0.1, the robot given as
// `state_at(t)`.
template <class StateAt>
MonitorEvent second_frame(const MonitorSettings& settings, const SweptVolume& robot, const RobotModel& ur, double t, StateAt&& state_at) {
  Monitor m(settings, robot, &ur);
  m.observe_robot(state_at(t));
  (void)m.process(Cell().at(t));
  m.observe_robot(state_at(t + 0.1));
  return m.process(Cell().at(t + 0.1));
}

TEST(ClosedLoop, ARobotHeldBackBySlowingIsFoundWhereItsPlanHadAlreadyLeft) {
  // By plan the arm is in the person until schedule time 2.4 and gone from 2.6 on. At wall time
  // 3.0 the robot, slowed to k = 0.3, is at schedule time 2.0: still inside the person.
  const Cell cell;
  const TaskSchedule schedule = task({0.0, 2.4, 2.6, 100.0}, {cell.into, cell.into, cell.away, cell.away});
  const SweptVolume robot = sweep_of(cell.ur, schedule);
  const double k = 0.3, wall = 3.0, tau = 2.0;
  const auto actual = [&](double t) { return following_robot_state(schedule, t, tau + k * (t - wall), k); };
  const double now = wall + 0.1;
  ASSERT_LT(cell.distance(actual(now).q), 0.0) << "the oracle: they touch now";
  ASSERT_GT(cell.distance(planned_robot_state(schedule, now).q), 0.2) << "by plan the arm is far away";

  MonitorSettings closed;
  closed.closed_loop = true;
  const MonitorEvent e = second_frame(closed, robot, cell.ur, wall, actual);
  ASSERT_TRUE(e.collision.collision) << "the held-back robot must be found";
  EXPECT_EQ(e.reason, VerdictReason::CollisionPredicted);
  EXPECT_EQ(e.verdict, Verdict::Stop);
  EXPECT_NEAR(e.collision.time, now, 1e-9) << "on the wall clock: now, when both are there";

  // The same frames with the monitor believing the plan (open loop): nothing found. This is what
  // the test guards against.
  const MonitorEvent open =
      second_frame(MonitorSettings{}, robot, cell.ur, wall, [&](double t) { return planned_robot_state(schedule, t); });
  EXPECT_FALSE(open.collision.collision);
}

TEST(ClosedLoop, AContactAheadOnTheScheduleIsReportedWhenTheRobotCanFirstGetThere) {
  // The arm is away until schedule time 2.4 and swings into the person by 2.45. At wall 3.0 the
  // robot is at schedule time 2.2 with k = 0.3: by plan it would be inside already (open loop:
  // contact now), but it cannot be there before it has sped up at the ramp limit. Oracle: the
  // first wall time at which the ground truth's capsules touch at the schedule time the fastest
  // robot has reached (stepwise: k += r·1 ms up to 1).
  const Cell cell;
  const TaskSchedule schedule = task({0.0, 2.4, 2.45, 100.0}, {cell.away, cell.away, cell.into, cell.into});
  const SweptVolume robot = sweep_of(cell.ur, schedule);
  const double k0 = 0.3, wall = 3.0;
  const double now = wall + 0.1;
  const double tau_now = 2.2;
  const auto actual = [&](double t) { return following_robot_state(schedule, t, tau_now + k0 * (t - now), k0); };
  MonitorSettings closed;
  closed.closed_loop = true;
  closed.prediction.shift_s = 0.6;
  double oracle = std::numeric_limits<double>::infinity();
  {
    double tau = tau_now, k = k0;
    for (double t = now; t < now + closed.prediction.shift_s; t += 1e-3) {
      if (cell.distance(joints_at(schedule, tau)) <= 0.0) {
        oracle = t;
        break;
      }
      const double k1 = std::min(1.0, k + closed.reaction.speed_ramp_up_per_s * 1e-3);
      tau += 0.5 * (k + k1) * 1e-3;
      k = k1;
    }
  }
  ASSERT_TRUE(std::isfinite(oracle)) << "the fastest robot reaches the person within the window";
  ASSERT_GT(oracle, now + 0.2);

  const MonitorEvent e = second_frame(closed, robot, cell.ur, wall, actual);
  ASSERT_TRUE(e.collision.collision);
  // Conservative (never later than the oracle: the sweep's voxels and half-step intervals make it
  // earlier) and not "now": the robot has to catch up first.
  EXPECT_LE(e.collision.time, oracle + 1e-3);
  EXPECT_GT(e.collision.time, oracle - 0.05);
  EXPECT_NEAR(e.time_to_contact_s, e.collision.time - now, 1e-12);

  const MonitorEvent open =
      second_frame(MonitorSettings{}, robot, cell.ur, wall, [&](double t) { return planned_robot_state(schedule, t); });
  ASSERT_TRUE(open.collision.collision);
  EXPECT_NEAR(open.collision.time, now, 1e-9) << "open loop the plan is inside the person already";
}

TEST(ClosedLoop, ARobotHeldAtRestStopsInNoTimeWhenItObeysAndAtTheProfilesSpeedWhenMeasured) {
  // The arm away until schedule time 2.4, then into the person; the robot at rest at schedule 2.2
  // (k = 0), commanded to stand still (it starts stopped). A contact is predicted for when it could
  // have sped up. The robot that obeys stays at rest until the next verdict whatever this one says
  // (the contact holds the stop), so the law takes v_r = 0: T_s = 0, the demand the time to
  // contact less T_r over the window (the separation is wide: k_sep = 1). A measured robot (it may
  // start at any moment) keeps the profile's reference speed: T_s = the profile's stopping time.
  // Either way the verdict is a stop (held). Oracle: the law's closed form from the event's inputs.
  const Cell cell;
  const TaskSchedule schedule = task({0.0, 2.4, 2.45, 100.0}, {cell.away, cell.away, cell.into, cell.into});
  const SweptVolume robot = sweep_of(cell.ur, schedule);
  const auto at_rest = [&](double t) { return following_robot_state(schedule, t, 2.2, 0.0); };
  for (const bool obeys : {true, false}) {
    MonitorSettings closed;
    closed.closed_loop = true;
    closed.robot_obeys_verdicts = obeys;
    closed.prediction.shift_s = 0.8;
    const MonitorEvent e = second_frame(closed, robot, cell.ur, 3.0, at_rest);
    ASSERT_TRUE(e.collision.collision) << obeys;
    ASSERT_EQ(e.reason, VerdictReason::CollisionPredicted) << obeys;
    EXPECT_EQ(e.verdict, Verdict::Stop) << obeys;
    const double tr = closed.reaction.camera_period_s + closed.reaction.cycle_s;
    const double window = e.window_end_s - e.window_begin_s;
    if (obeys) {
      EXPECT_EQ(e.robot_speed_mps, 0.0);
      EXPECT_NEAR(e.demand.stopping_time_s, tr, 1e-12);
      EXPECT_EQ(e.demand.scale_by_separation, 1.0);
      EXPECT_GT(e.time_to_contact_s, tr) << "the test needs a contact the resting robot need not stop for";
      EXPECT_NEAR(e.demand.speed_scale, std::min(1.0, (e.time_to_contact_s - tr) / window), 1e-9);
    } else {
      EXPECT_EQ(e.robot_speed_mps, closed.reaction.stopping.reference_speed_mps);
      EXPECT_NEAR(e.demand.stopping_time_s, tr + closed.reaction.stopping.stopping_time_s, 1e-12);
    }
  }
}

TEST(ClosedLoop, TheReplayedRobotAdvancesAtTheCommandedScaleWithinItsLimits) {
  // A bundled contact run, closed loop. Oracle: the robot's schedule time integrated stepwise
  // (10 µs) from the events' commanded scales, each held until the next event, its scale moving
  // toward the command at −1/T and +ramp; the state the monitor was told must be that robot's.
  const Scenario s = load_scenario(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / "task3-stays-in-the-way-collision.yaml");
  const SweptVolume robot = sweep_schedule(s);
  struct Seen {
    double t, commanded, tau, k;
  };
  std::vector<Seen> seen;
  ReplayOptions o;
  o.closed_loop = true;
  o.on_event = [&](const MonitorEvent& e, const Monitor& m, const SkeletonFrame*) {
    ASSERT_NE(m.robot_state(), nullptr);
    seen.push_back({e.time, e.speed_scale, m.robot_state()->schedule_time_s, m.robot_state()->speed_scale});
  };
  const ReplaySummary r = replay(s, robot, o);
  ASSERT_EQ(r.robot_clock.samples().size(), seen.size());
  const double d = 1.0 / s.monitor.reaction.stopping.stopping_time_s, up = s.monitor.reaction.speed_ramp_up_per_s;
  double tau = seen.front().t, k = 0.0, t = seen.front().t, c = 0.0;  // at rest at the first frame's schedule time
  bool slowed = false;
  for (const Seen& e : seen) {
    for (; t + 5e-6 < e.t; t += 1e-5) {
      const double k1 = c < k ? std::max(c, k - d * 1e-5) : std::min(c, k + up * 1e-5);
      tau += 0.5 * (k + k1) * 1e-5;
      k = k1;
    }
    if (e.t > t - 5e-6) t = std::max(t, e.t);
    ASSERT_NEAR(e.tau, tau, 1e-4) << e.t;
    ASSERT_NEAR(e.k, k, 1e-3) << e.t;
    ASSERT_LE(e.tau, e.t + 1e-9) << "never ahead of its plan";
    slowed = slowed || e.k < 1.0;
    c = e.commanded;
  }
  EXPECT_TRUE(slowed);
  EXPECT_LT(r.robot_clock.productivity(seen.back().t), 1.0);
}

}  // namespace
}  // namespace sweepwatch
