// The robot's clock and place in a live cell (issue 14): `watch` finds from the measured joints
// where the robot is on its schedule and at what scale it advances, and runs the closed loop's
// check on that. Oracles: the schedule time each played state was made at (known by
// construction), and the ground truth's capsules of the person against the arm where it
// actually is.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/live/cell_watch.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/robot/tolerance_reach.hpp"
#include "arm_beside_person.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

using test::kEpoch;
constexpr double kStatePeriod = 0.01;    // a 100 Hz controller
constexpr double kFramePeriod = 1.0 / 30.0;
constexpr double kWristRate = 0.2;       // rad/s of the last joint, throughout the plan

// The person beside the arm (arm_beside_person.hpp) as a cell. Planned: the arm inside them until
// schedule time 2.4, swung away by 2.6, there until 10 s; the last wrist joint turns at 0.2 rad/s
// throughout, so that no two schedule times have the same configuration (in a hold the place on
// the schedule is not to be seen, and the test wants to see it).
struct PersonBesideArm : test::ArmBesidePerson {
  test::TempDir dir;
  Cell cell;
  SweptVolume robot{0.01};

  explicit PersonBesideArm(const std::string& extra = "") {
    std::ostringstream csv;
    csv.precision(17);
    for (const auto& [t, q] : {std::pair{0.0, into}, {2.4, into}, {2.6, away}, {10.0, away}}) {
      csv << t;
      for (int j = 0; j < 6; ++j) csv << ", " << q[j] + (j == 5 ? kWristRate * t : 0.0);
      csv << "\n";
    }
    test::write_file(dir / "task.csv", csv.str());
    const Eigen::Vector3d base = ur.T_world_base.translation();
    std::ostringstream yaml;
    yaml.precision(17);
    yaml << "sweepwatch_cell: 1\nrobot:\n  model: ur5\n  base: {xyz: [" << base.x() << ", " << base.y() << ", " << base.z()
         << "]}\n  tasks:\n    - trajectory: task.csv\n"
         << "monitor: {grid: 0.01}\ncameras:\n  - id: 0\n    rate: 30\n"
         << "outputs: [udp://127.0.0.1:7401]\n"
         << extra;
    test::write_file(dir / "c.yaml", yaml.str());
    cell = load_cell(dir / "c.yaml");
    robot = sweep_cell_schedule(cell);
  }
};

struct Played {
  double wall_s;    // monitor time (stamp − epoch)
  double tau_s;     // where the played robot is on its schedule
  double scale;     // dτ/dt there
};

// A played robot whose schedule time over wall time is `tau_at` (with its rate `rate_at`): its
// joint states every 10 ms, the person's frames every 1/30 s, through the watch from wall 0 to
// `until`. `on_state` sees each state as played and the watch after it; `on_frame` each frame's
// verdict.
void play(CellWatch& w, const PersonBesideArm& c, double until, const std::function<double(double)>& tau_at,
          const std::function<double(double)>& rate_at, const std::function<JointVector(const JointVector&)>& offset,
          const std::function<void(const Played&, const CellWatch&)>& on_state,
          const std::function<void(double, const MonitorEvent&)>& on_frame) {
  std::uint64_t state_seq = 0, frame_seq = 0;
  double next_frame = 0.0;
  for (std::size_t i = 0; kStatePeriod * static_cast<double>(i) <= until; ++i) {
    const double t = kStatePeriod * static_cast<double>(i);
    const double tau = tau_at(t), k = rate_at(t);
    const RobotState s = following_robot_state(c.cell.schedule, t, tau, k);
    InboundMessage m;
    m.kind = InboundKind::JointState;
    m.joints = {kEpoch + t, offset(s.q), s.qdot};
    m.sequence = ++state_seq;
    EXPECT_EQ(w.on_message(m, kEpoch + t), nullptr);
    on_state({t, tau, k}, w);
    if (t + 1e-9 >= next_frame) {
      InboundMessage f;
      f.kind = InboundKind::Skeleton;
      f.frame = c.person;
      f.frame.camera_id = 0;
      f.frame.timestamp = kEpoch + t;
      f.sequence = ++frame_seq;
      const MonitorEvent* e = w.on_message(f, kEpoch + t);
      EXPECT_NE(e, nullptr) << t;
      if (e != nullptr) on_frame(t, *e);
      next_frame += kFramePeriod;
    }
  }
}

const auto kNoOffset = [](const JointVector& q) { return q; };

// The found schedule time and scale against the played ones, on every state.
void expect_found_where_played(const Played& p, const CellWatch& w) {
  ASSERT_NE(w.monitor().robot_state(), nullptr) << p.wall_s;
  const RobotState& s = *w.monitor().robot_state();
  EXPECT_NEAR(s.schedule_time_s, p.tau_s, 1e-9) << "wall " << p.wall_s;
  EXPECT_NEAR(w.robot_place().last_match().distance_rad, 0.0, 1e-9) << p.wall_s;
  EXPECT_TRUE(s.speed_scale_known) << p.wall_s;  // the plan moves throughout
  EXPECT_NEAR(s.speed_scale, p.scale, 1e-9) << "wall " << p.wall_s;
}

TEST(RobotPlace, ARobotPausedForOneSecondIsFoundWhereItStoodAndJudgedThere) {
  const PersonBesideArm c;
  CellWatch w(c.cell, c.robot);
  // On its plan until schedule time 2.0, at rest for 1 s, then on again, 1 s behind.
  const auto tau = [](double t) { return t < 2.0 ? t : t < 3.0 ? 2.0 : t - 1.0; };
  const auto rate = [](double t) { return t < 2.0 ? 1.0 : t < 3.0 ? 0.0 : 1.0; };
  std::size_t inside_while_plan_away = 0, away = 0;
  play(
      w, c, 4.2, tau, rate, kNoOffset,
      [](const Played& p, const CellWatch& cw) {
        expect_found_where_played(p, cw);
      },
      [&](double t, const MonitorEvent& e) {
        const double truth = c.distance(joints_at(c.cell.schedule, tau(t)));
        if (t >= 2.7 && t < 3.0) {  // the plan has the arm away since 2.6; the paused arm is inside
          ASSERT_LT(truth, 0.0);
          ASSERT_GT(c.distance(joints_at(c.cell.schedule, t)), 0.2);
          EXPECT_TRUE(e.collision.collision) << t;
          EXPECT_EQ(e.verdict, Verdict::Stop) << t;
          EXPECT_EQ(e.reason, VerdictReason::CollisionPredicted) << t;
          ++inside_while_plan_away;
        }
        if (t >= 3.75) {  // on again and swung away (schedule ≥ 2.75): nothing ahead either
          ASSERT_GT(truth, 0.2);
          EXPECT_FALSE(e.collision.collision) << t;
          ++away;
        }
      });
  EXPECT_GE(inside_while_plan_away, 8U);
  EXPECT_GE(away, 10U);
  EXPECT_EQ(w.counts().robot_states_off_schedule, 0U);
}

TEST(RobotPlace, ARobotAtHalfSpeedIsFoundAtHalfItsClockAndJudgedThere) {
  const PersonBesideArm c;
  CellWatch w(c.cell, c.robot);
  const auto tau = [](double t) { return 0.5 * t; };
  const auto rate = [](double) { return 0.5; };
  std::size_t inside_while_plan_away = 0;
  play(
      w, c, 4.6, tau, rate, kNoOffset, [](const Played& p, const CellWatch& cw) { expect_found_where_played(p, cw); },
      [&](double t, const MonitorEvent& e) {
        if (t >= 2.7 && t <= 4.6) {  // schedule 1.35–2.3: the arm inside, the plan's away
          ASSERT_LT(c.distance(joints_at(c.cell.schedule, tau(t))), 0.0);
          EXPECT_TRUE(e.collision.collision) << t;
          EXPECT_EQ(e.reason, VerdictReason::CollisionPredicted) << t;
          EXPECT_EQ(e.verdict, Verdict::Stop) << t;
          ++inside_while_plan_away;
        }
      });
  EXPECT_GE(inside_while_plan_away, 50U);
}

// The arm far from the person (held away), its joints offset from the plan: beyond the tolerance
// every verdict is `robot off schedule`, never clear; within it the frames clear.
struct FarArm {
  test::TempDir dir;
  Cell cell;
  SweptVolume robot{0.01};
  FarArm() {
    test::write_file(dir / "c.yaml",
                     "sweepwatch_cell: 1\n"
                     "robot:\n  base: {xyz: [5, 5, 0]}\n  tasks:\n    - hold: [0, 0, 0, 0, 0, 0]\n      duration: 100\n"
                     "monitor: {stale_timeout: 0.1, reaction: {resume_after: 0, speed_ramp_up: 100}}\n"
                     "cameras:\n  - id: 0\n    rate: 30\n"
                     "outputs: [udp://127.0.0.1:7401]\nrobot_place: {tolerance: 0.03}\n");
    cell = load_cell(dir / "c.yaml");
    robot = sweep_cell_schedule(cell);
  }
};

// At monitor time t: a joint state (joints all 0 but the elbow at `elbow_rad`, sequence
// `state_seq`), then the walk's frame 2k (sequence k + 1); the frame's verdict.
const MonitorEvent* state_then_frame(CellWatch& w, double t, double elbow_rad, std::uint64_t state_seq, std::uint64_t k) {
  InboundMessage s;
  s.kind = InboundKind::JointState;
  s.joints.stamp_s = kEpoch + t;
  s.joints.q[2] = elbow_rad;
  s.sequence = state_seq;
  (void)w.on_message(s, kEpoch + t);
  InboundMessage m;
  m.kind = InboundKind::Skeleton;
  m.frame = test::cmu_walk().frames[2 * k];
  m.frame.timestamp = kEpoch + t;
  m.sequence = k + 1;
  return w.on_message(m, kEpoch + t);
}

std::vector<MonitorEvent> offset_run(const FarArm& f, double offset_rad) {
  CellWatch w(f.cell, f.robot);
  std::vector<MonitorEvent> events;
  for (std::uint64_t k = 0; k < 40; ++k) {
    const double t = kFramePeriod * static_cast<double>(k);
    if (const MonitorEvent* e = state_then_frame(w, t, offset_rad, k + 1, k)) events.push_back(*e);
    events.push_back(w.heartbeat(kEpoch + t + 0.5 * kFramePeriod));
  }
  EXPECT_EQ(w.counts().robot_states_off_schedule, offset_rad > 0.03 ? 40U : 0U);
  EXPECT_EQ(events.size(), 80U);
  return events;
}

TEST(RobotPlace, JointsBeyondTheToleranceStopWithRobotOffScheduleAndNeverClear) {
  const FarArm f;
  ASSERT_EQ(f.cell.robot_place.tolerance_rad, 0.03);
  for (const MonitorEvent& e : offset_run(f, 0.031)) {
    EXPECT_EQ(e.verdict, Verdict::Stop) << e.time;
    EXPECT_EQ(e.reason, e.since_accepted_s > f.cell.monitor.stale_timeout_s ? VerdictReason::NoData : VerdictReason::RobotOffSchedule)
        << e.time;
  }
}

TEST(RobotPlace, JointsWithinTheToleranceAreOnTheScheduleAndClear) {
  const FarArm f;
  const std::vector<MonitorEvent> events = offset_run(f, 0.029);
  std::size_t clear = 0;
  for (const MonitorEvent& e : events) {
    EXPECT_NE(e.reason, VerdictReason::RobotOffSchedule) << e.time;
    clear += e.verdict == Verdict::Clear ? 1 : 0;
  }
  EXPECT_EQ(events.back().verdict, Verdict::Clear);
  EXPECT_GT(clear, 60U);
}

// Why the default tolerance is 0.015 rad: an arm that far from its planned configuration on every
// joint stays within each bundled cell's margin, by the proven bound `watch` checks at its start
// (tolerance_reach.hpp; the bound itself is tested against forward kinematics in test_robot).
TEST(RobotPlace, TheDefaultToleranceIsCoveredByEveryBundledCellsMargin) {
  const double tolerance = ScheduleTrackerSettings{}.tolerance_rad;
  int cells = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios/cells")) {
    if (!entry.path().string().ends_with(".cell.yaml")) continue;
    const Cell cell = load_cell(entry.path());
    ASSERT_EQ(cell.robot_place.tolerance_rad, tolerance) << entry.path() << " sets its own tolerance";
    const double bound = tolerance_displacement_bound_m(cell.robot, cell.schedule, tolerance);
    RecordProperty(entry.path().filename().string(), std::to_string(bound));
    EXPECT_LT(bound, cell.robot_margin_m) << entry.path() << ": bound " << bound << " m";
    EXPECT_GT(bound, 0.5 * cell.robot_margin_m) << "the tolerance is not needlessly tight: " << bound << " m";
    ++cells;
  }
  EXPECT_GE(cells, 3);
}

// Does the check's margin cover the tracker's tolerance? The live robot sweep is the plan's, not
// grown by the tolerance: a robot accepted on its schedule may stand up to the tolerance's
// displacement (3.8 cm at 0.02 rad, above) from its planned place. Oracle: the ground truth's
// capsules of the still person against the arm where it really is. The plan holds the arm (base
// joint only) just far enough from the person that the measured arm, off the plan by a 0.05 rad
// tolerance in the worst direction (the cube's corner nearest the person), is 5 mm inside them:
// with the bundled 5 cm margin, larger than the displacement, the watch stops for a predicted
// collision; with a 5 mm margin, smaller than it, the same touching arm is judged clear. So the
// margin is what covers the tolerance, exactly while the tolerance's displacement stays below it.
struct HeldNearThePerson : test::ArmBesidePerson {
  JointVector plan = JointVector::Zero();
  JointVector measured = JointVector::Zero();
  double measured_distance = 0.0;  // ground truth, m (negative inside)
  double planned_distance = 0.0;

  static constexpr double kTolerance = 0.05;

  HeldNearThePerson() {
    const double tolerance = kTolerance;
    const auto at = [&](double a) {
      JointVector q = JointVector::Zero();
      q[0] = a;
      return q;
    };
    // The tolerance's corner that brings the arm at base angle a nearest the person.
    const auto nearest_corner = [&](double a, JointVector& q_off) {
      double best = 1e9;
      for (int corner = 0; corner < 64; ++corner) {
        JointVector d;
        for (int j = 0; j < 6; ++j) d[j] = (corner >> j & 1) ? tolerance : -tolerance;
        const double dist = distance(at(a) + d);
        if (dist < best) best = dist, q_off = at(a) + d;
      }
      return best;
    };
    // Bisect the base angle between `into` and `away` for the measured arm 5 mm inside.
    double lo = into[0], hi = away[0];
    JointVector q_off;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (nearest_corner(mid, q_off) < -0.005 ? lo : hi) = mid;
    }
    measured_distance = nearest_corner(lo, measured);
    plan = at(lo);
    planned_distance = distance(plan);
  }

  // The cell: the UR5 held at the plan, `margin` m; its verdicts over 1 s of the still person,
  // the joint states at the measured arm.
  [[nodiscard]] std::vector<MonitorEvent> watch(double margin) const {
    test::TempDir dir;
    const Eigen::Vector3d base = ur.T_world_base.translation();
    std::ostringstream yaml;
    yaml.precision(17);
    yaml << "sweepwatch_cell: 1\nrobot:\n  model: ur5\n  margin: " << margin << "\n  base: {xyz: [" << base.x() << ", " << base.y() << ", "
         << base.z() << "]}\n  tasks:\n    - hold: [" << plan[0] << ", 0, 0, 0, 0, 0]\n      duration: 100\n"
         << "monitor: {grid: 0.01}\ncameras:\n  - id: 0\n    rate: 30\noutputs: [udp://127.0.0.1:7401]\n"
         << "robot_place: {velocity_noise: 0, tolerance: " << kTolerance << "}\n";
    test::write_file(dir / "c.yaml", yaml.str());
    const Cell cell = load_cell(dir / "c.yaml");
    const SweptVolume robot = sweep_cell_schedule(cell);
    CellWatch w(cell, robot);
    std::vector<MonitorEvent> events;
    for (std::uint64_t k = 0; k < 30; ++k) {
      const double t = kFramePeriod * static_cast<double>(k);
      InboundMessage s;
      s.kind = InboundKind::JointState;
      s.joints = {kEpoch + t, measured, JointVector::Zero()};
      s.sequence = k + 1;
      EXPECT_EQ(w.on_message(s, kEpoch + t), nullptr);
      InboundMessage f;
      f.kind = InboundKind::Skeleton;
      f.frame = at(t);
      f.frame.timestamp = kEpoch + t;
      f.sequence = k + 1;
      if (const MonitorEvent* e = w.on_message(f, kEpoch + t)) events.push_back(*e);
    }
    EXPECT_EQ(w.counts().robot_states_off_schedule, 0U) << "the measured arm is within the tolerance";
    return events;
  }
};

TEST(RobotPlace, TheMarginCoversAnArmAcceptedUpToTheToleranceOffItsPlan) {
  const HeldNearThePerson scene;
  ASSERT_LT(scene.measured_distance, -0.004);  // touching the person, 5 mm in
  ASSERT_GT(scene.planned_distance, 0.02);     // the plan alone farther than the small margin and a voxel
  RecordProperty("planned_distance_m", std::to_string(scene.planned_distance));
  RecordProperty("measured_distance_m", std::to_string(scene.measured_distance));
  const std::vector<MonitorEvent> bundled = scene.watch(0.05);
  ASSERT_EQ(bundled.size(), 30U);
  for (std::size_t k = 2; k < bundled.size(); ++k) {  // from the second accepted frame on
    EXPECT_EQ(bundled[k].verdict, Verdict::Stop) << k;
    EXPECT_EQ(bundled[k].reason, VerdictReason::CollisionPredicted) << k;
  }
  const std::vector<MonitorEvent> small = scene.watch(0.005);
  EXPECT_EQ(small.back().verdict, Verdict::Clear) << "a 5 mm margin covered the displacement: the test shows nothing";
}

TEST(RobotPlace, AScaleReadFromAVelocityWithinItsNoiseBoundIsWidenedToHoldTheTrueOne) {
  // The played robot at scale k_true; its reported velocity off by ±n on every joint (each corner
  // of the error box, the worst cases of a linear estimate): the scale the check takes, k ±
  // spread, holds k_true — in the swing (fast plan) and where only the wrist turns (slow plan).
  const PersonBesideArm c;
  ScheduleTrackerSettings settings = c.cell.robot_place;
  settings.velocity_noise_radps = 0.01;
  for (const double tau : {2.5, 5.0}) {
    const JointVector v = planned_robot_state(c.cell.schedule, tau).qdot;
    for (const double k_true : {0.0, 0.3, 0.7, 1.0}) {
      for (int corner = 0; corner < 64; ++corner) {
        ScheduleTracker tracker(c.cell.schedule, c.cell.schedule_end_s, settings);
        JointVector e;
        for (int j = 0; j < 6; ++j) e[j] = (corner >> j & 1) != 0 ? settings.velocity_noise_radps : -settings.velocity_noise_radps;
        RobotState s;
        ASSERT_EQ(tracker.locate(tau, joints_at(c.cell.schedule, tau), k_true * v + e, s), ScheduleFix::OnSchedule);
        ASSERT_TRUE(s.speed_scale_known);
        EXPECT_LE(std::abs(s.speed_scale - k_true), s.speed_scale_spread + 1e-12) << "tau " << tau << " k " << k_true << " corner " << corner;
      }
    }
  }
  // Without the bound the estimate alone misses it (the test can fail): the slow plan's worst corner.
  const JointVector v = planned_robot_state(c.cell.schedule, 5.0).qdot;
  ScheduleTrackerSettings exact = settings;
  exact.velocity_noise_radps = 0.0;
  ScheduleTracker tracker(c.cell.schedule, c.cell.schedule_end_s, exact);
  RobotState s;
  ASSERT_EQ(tracker.locate(5.0, joints_at(c.cell.schedule, 5.0), 0.5 * v - 0.01 * JointVector::Ones(), s), ScheduleFix::OnSchedule);
  EXPECT_GT(std::abs(s.speed_scale - 0.5), s.speed_scale_spread);
}

TEST(RobotPlace, ARobotFasterThanItsPlanOrGoingBackIsOffItsSchedule) {
  // On the path, but at k = 1.3 or −0.5: no scale in [0, 1] says where it goes next.
  const PersonBesideArm c;
  for (const double k : {1.3, -0.5, 1.0, 0.0}) {
    ScheduleTracker tracker(c.cell.schedule, c.cell.schedule_end_s, c.cell.robot_place);
    const JointVector v = planned_robot_state(c.cell.schedule, 2.5).qdot;
    RobotState s;
    const ScheduleFix fix = tracker.locate(2.5, joints_at(c.cell.schedule, 2.5), k * v, s);
    EXPECT_EQ(fix, k > 1.0 || k < 0.0 ? ScheduleFix::OffSchedule : ScheduleFix::OnSchedule) << k;
  }
  // Through the watch: a robot played at 1.3 times its plan never gets a clear.
  CellWatch w(c.cell, c.robot);
  play(
      w, c, 1.5, [](double t) { return 1.3 * t; }, [](double) { return 1.3; }, kNoOffset, [](const Played&, const CellWatch&) {},
      [&](double t, const MonitorEvent& e) {
        EXPECT_EQ(e.verdict, Verdict::Stop) << t;
        EXPECT_TRUE(e.reason == VerdictReason::RobotOffSchedule || e.reason == VerdictReason::NoRobotState) << t << " " << to_string(e.reason);
      });
  EXPECT_GT(w.counts().robot_states_off_schedule, 100U);
}

TEST(RobotPlace, ARobotAtItsSchedulesEndStopsAndNeverClears) {
  // The far arm's plan ends at its schedule's end; a controller that goes on reporting the last pose.
  const FarArm f;
  CellWatch w(f.cell, f.robot);
  InboundMessage first;  // starts the cell's clock (schedule time 0)
  first.kind = InboundKind::JointState;
  first.joints.stamp_s = kEpoch;
  first.sequence = 1;
  (void)w.on_message(first, kEpoch);
  std::size_t frames = 0;
  for (std::uint64_t k = 0; k < 30; ++k) {
    const double t = f.cell.schedule_end_s - 0.5 + kFramePeriod * static_cast<double>(k);
    const MonitorEvent* e = state_then_frame(w, t, 0.0, k + 2, k);
    if (e == nullptr || t < f.cell.schedule_end_s) continue;
    ++frames;
    EXPECT_EQ(e->verdict, Verdict::Stop) << t;
    EXPECT_EQ(e->reason, VerdictReason::RobotOffSchedule) << t << " " << to_string(e->reason);
  }
  EXPECT_GT(frames, 10U);
}

TEST(RobotPlace, TheCellFileSetsTheWindowAndTheToleranceWithinTheirRanges) {
  const PersonBesideArm defaults;
  EXPECT_EQ(defaults.cell.robot_place.window_s, 0.5);
  EXPECT_EQ(defaults.cell.robot_place.tolerance_rad, 0.015);
  EXPECT_EQ(defaults.cell.robot_place.velocity_noise_radps, 0.01);
  const PersonBesideArm set("robot_place: {window: 1.5, tolerance: 0.1, velocity_noise: 0.002}\n");
  EXPECT_EQ(set.cell.robot_place.window_s, 1.5);
  EXPECT_EQ(set.cell.robot_place.tolerance_rad, 0.1);
  EXPECT_EQ(set.cell.robot_place.velocity_noise_radps, 0.002);
  EXPECT_THROW({ const PersonBesideArm bad("robot_place: {velocity_noise: -0.1}\n"); }, InputError);
  EXPECT_THROW({ const PersonBesideArm bad("robot_place: {tolerance: 0}\n"); }, InputError);
  EXPECT_THROW({ const PersonBesideArm bad("robot_place: {window: 11}\n"); }, InputError);
}

}  // namespace
}  // namespace sweepwatch
