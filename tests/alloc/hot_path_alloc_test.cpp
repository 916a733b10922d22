// Proves that the per-frame path allocates nothing in steady state: filter + repair, boundary
// curves, sweep into a reused volume, and the collision check, over real frames, with every
// global operator new counted.

#include <gtest/gtest.h>

#include <cmath>

#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/live/cell_watch.hpp"
#include "sweepwatch/live/udp_transport.hpp"
#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/skeleton/frame_cleaning.hpp"
#include "sweepwatch/sweep/sweep.hpp"
#include "counting_new.hpp"
#include "played_messages.hpp"
#include "swept_fixtures.hpp"
#include "test_support.hpp"


namespace sweepwatch {
namespace {

// Cycle k of the walk played forth and back (every 4th frame), beside the arm of SweptMovement1.
SkeletonFrame walk_beside_the_arm(const Recording& walk, std::size_t k) {
  const std::size_t period = 2 * (walk.frames.size() / 4) - 2;
  const std::size_t i = k % period;
  SkeletonFrame f = walk.frames[4 * (i < period / 2 + 1 ? i : period - i)];
  f.transform(Eigen::Isometry3d(Eigen::Translation3d(0.3, -0.5, 0.0)));
  return f;
}

TEST(HotPath, NoAllocationPerFrameInSteadyState) {
  const double h = 0.01;
  const BodyProfile profile = default_adult_profile();
  std::vector<SkeletonFrame> frames;
  for (std::size_t i = 0; i < test::cmu_walk().frames.size(); i += 4) {
    SkeletonFrame f = test::cmu_walk().frames[i];
    f.transform(Eigen::Isometry3d(Eigen::Translation3d(0.3, -0.5, 0.0)));
    if (i % 8 == 0) f.clear(Joint::RWrist);  // repair has work to do
    frames.push_back(f);
  }
  RobotTask task;
  task.trajectory = read_joint_trajectory_csv(test::data_file("robot/ur5_recorded/Movement_No1/log_q_actual.csv"));
  SweptVolume robot(h);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur5()), task, {}, robot), SweepStatus::Ok);

  // Workspace, allocated once.
  SweptVolume human(h);
  human.reserve(1 << 16, 1 << 16);
  CurveSet previous = make_human_curve_set();
  CurveSet current = make_human_curve_set();
  const CollisionChecker checker(h, {0.02, 0.0});
  std::vector<VoxelKey> colliding;
  colliding.reserve(1 << 16);
  const SweepOptions options{};

  std::size_t collisions = 0;
  // Frames played forwards then backwards, so that consecutive frames are always neighbours.
  const auto ping_pong = [&](std::size_t k) {
    const std::size_t period = 2 * frames.size() - 2;
    const std::size_t i = k % period;
    return i < frames.size() ? i : period - i;
  };
  auto cycle = [&](std::size_t k) {
    SkeletonFrame f = frames[ping_pong(k)];
    const CleanResult c = clean_frame(f, profile);
    if (!c.accepted()) return;
    if (build_human_curves(f, profile, current) != CurveStatus::Ok) return;
    human.clear();
    const CurveSet* pair[2] = {&previous, &current};
    const double t = task.trajectory.start() + 0.033 * static_cast<double>(k);
    if (sweep_between(*pair[0], t, *pair[1], t + 0.033, options, human) != SweepStatus::Ok) return;
    colliding.clear();
    CollisionResult r;
    if (checker.check(human, robot, r, &colliding) != CheckStatus::Ok) return;
    collisions += r.collision ? 1 : 0;
    std::swap(previous.points, current.points);
  };
  const std::size_t period = 2 * frames.size() - 2;
  for (std::size_t k = 0; k < period; ++k) cycle(k);  // warm-up: buffers reach their size
  const std::size_t before = test::allocation_count();
  for (std::size_t k = period; k < 3 * period; ++k) cycle(k);
  EXPECT_EQ(test::allocation_count() - before, 0U);
  EXPECT_GT(frames.size(), 50U);
  EXPECT_GT(collisions, 0U);  // the path really ran: the walk passes through the robot's sweep
}

TEST(HotPath, MonitorProcessAllocatesNothingInSteadyState) {
  const test::SweptMovement1 swept(0.01);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const RobotTask& task = swept.task;
  const SweptVolume& robot = swept.robot;
  const Recording& walk = test::cmu_walk();
  // The per-joint plausibility rule drops the wild wrist below (and carries it) instead of
  // rejecting the frame.
  std::size_t per_joint_closed_loop_collisions = 0;
  for (const PlausibilityRule rule : {PlausibilityRule::WholeFrame, PlausibilityRule::PerJoint})
  for (const bool closed_loop : {false, true}) {
    for (PredictionMode mode : {PredictionMode::Paper, PredictionMode::ConstantVelocity, PredictionMode::None, PredictionMode::Estimator}) {
      MonitorSettings settings;
      settings.plausibility = rule;
      settings.prediction.mode = mode;
      const bool fusing = mode == PredictionMode::Estimator;
      settings.estimator.cameras.assign(2, CameraNoise{});  // the estimator: two cameras, the second late at times
      settings.closed_loop = closed_loop;  // the robot follows the verdict: its schedule clock lags
      settings.robot_obeys_verdicts = closed_loop;  // and it takes each command at once (the clock below)
      const RobotModel model = ur5();
      const TaskSchedule schedule{task};
      Monitor monitor(settings, robot, &model);  // with the robot's state: the reaction measures speed and separation
      std::size_t collisions = 0;
      std::size_t dropped = 0;  // joints dropped as wild from accepted frames
      double t = task.trajectory.start();
      ScheduleClock clock(robot_clock_limits(settings.reaction), t, t, 0.0);
      std::size_t k = 0;  // one continuous motion across both runs
      auto run = [&](std::size_t cycles) {
        for (const std::size_t end = k + cycles; k < end; ++k) {
          SkeletonFrame f = walk_beside_the_arm(walk, k);
          if (k % 7 == 0) f.clear(Joint::LElbow);
          if (k % 11 == 0) f.observe(Joint::RWrist, f[Joint::RWrist].position + Eigen::Vector3d(0, 0, 2.0));  // rejected, or dropped
          t += 0.1;  // 10 Hz: the run covers 32 s of the robot's task
          f.timestamp = t;
          clock.advance_to(t, monitor.last_event().speed_scale);
          monitor.observe_robot(closed_loop ? following_robot_state(schedule, t, clock.schedule_time(), clock.speed_scale())
                                            : planned_robot_state(schedule, t));
          if (fusing) f.camera_id = static_cast<std::uint32_t>(k % 2);
          const MonitorEvent& e = monitor.process(f);
          collisions += e.reason == VerdictReason::CollisionPredicted && std::isfinite(e.separation_m) ? 1 : 0;
          dropped += e.frame_accepted ? e.clean.wild_joints_dropped : 0;
          if (fusing && k % 5 == 0) {  // a frame of the other camera, captured 30 ms before the newest
            f.camera_id = 1 - f.camera_id;
            f.timestamp = t - 0.03;
            (void)monitor.process(f);
          }
          if (k % 13 == 0) monitor.tick(t + 0.01);
        }
      };
      run(160);  // warm-up: one period of the ping-pong and more
      const std::size_t before = test::allocation_count();
      run(160);
      EXPECT_EQ(test::allocation_count() - before, 0U) << to_string(mode) << (closed_loop ? " closed loop " : " ") << to_string(rule);
      if (rule == PlausibilityRule::PerJoint) {
        EXPECT_GT(dropped, 0U) << to_string(mode);
      } else {
        EXPECT_EQ(dropped, 0U) << to_string(mode);
      }
      // Closed loop the robot lags its plan, and `none`'s past windows then meet it nowhere here;
      // with the per-joint rule (no `no data` stop every 11th frame) the constant-velocity run's
      // robot is elsewhere too, so closed loop that rule's collisions are counted over its modes.
      if (closed_loop && rule == PlausibilityRule::PerJoint) {
        per_joint_closed_loop_collisions += collisions;
      } else if (!(closed_loop && mode == PredictionMode::None)) {
        EXPECT_GT(collisions, 0U) << to_string(mode) << (closed_loop ? " closed loop" : "");
      }
    }
  }
  EXPECT_GT(per_joint_closed_loop_collisions, 0U);
}

// The reach of an unplaced limb (monitor.unplaced_reach): the right wrist never seen, the left
// elbow and wrist hidden every third frame, the walker beside the moving arm.
TEST(HotPath, MonitorProcessWithTheReachOfUnplacedLimbsAllocatesNothingInSteadyState) {
  const test::SweptMovement1 swept(0.01);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const Recording& walk = test::cmu_walk();
  for (const bool closed_loop : {false, true}) {
    MonitorSettings settings;
    settings.unplaced_reach = ReachRule::Limbs;
    settings.closed_loop = closed_loop;
    settings.robot_obeys_verdicts = closed_loop;
    const RobotModel model = ur5();
    const TaskSchedule schedule{swept.task};
    Monitor monitor(settings, swept.robot, &model);
    double t = swept.task.trajectory.start();
    ScheduleClock clock(robot_clock_limits(settings.reaction), t, t, 0.0);
    std::size_t k = 0, reached = 0, collisions = 0;
    auto run = [&](std::size_t cycles) {
      for (const std::size_t end = k + cycles; k < end; ++k) {
        SkeletonFrame f = walk_beside_the_arm(walk, k);
        f.clear(Joint::RWrist);
        if (k % 3 == 0) {
          f.clear(Joint::LWrist);
          f.clear(Joint::LElbow);
          f.clear(Joint::RAnkle);
        }
        t += 0.1;
        f.timestamp = t;
        clock.advance_to(t, monitor.last_event().speed_scale);
        monitor.observe_robot(closed_loop ? following_robot_state(schedule, t, clock.schedule_time(), clock.speed_scale())
                                          : planned_robot_state(schedule, t));
        const MonitorEvent& e = monitor.process(f);
        reached += e.reach.joints != 0 ? 1 : 0;
        collisions += e.reason == VerdictReason::CollisionPredicted ? 1 : 0;
      }
    };
    run(160);
    const std::size_t before = test::allocation_count();
    run(160);
    EXPECT_EQ(test::allocation_count() - before, 0U) << (closed_loop ? "closed loop" : "open loop");
    EXPECT_GT(reached, 100U);
    EXPECT_GT(collisions, 0U) << (closed_loop ? "closed loop" : "open loop");
  }
}

// The live monitor per message (issue 14): decoded frames and joint states of the bundled cell's
// scenario, with a late, a repeated and an unknown-camera frame and a heartbeat among them.
TEST(HotPath, CellWatchAllocatesNothingPerMessageInSteadyState) {
  const test::BundledCell bundled;
  CellWatch watch(bundled.cell, bundled.robot);
  const test::PlayedMessages played = test::played_messages(bundled.played, 1766570000.0);
  const std::vector<InboundMessage>& states = played.states;
  const std::vector<InboundMessage>& frames = played.frames;
  std::size_t stops = 0;
  auto run = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      const double arrival = frames[i].frame.timestamp + 0.001;
      InboundMessage state = states[i];  // found on the schedule (ScheduleTracker), or
      if (i % 7 == 3) state.joints.q[0] += 0.1;  // off it
      (void)watch.on_message(state, arrival);
      if (const MonitorEvent* e = watch.on_message(frames[i], arrival)) stops += e->verdict == Verdict::Stop ? 1 : 0;
      (void)watch.on_message(frames[i], arrival);  // repeated
      InboundMessage odd = frames[i];
      odd.frame.camera_id = 9;
      (void)watch.on_message(odd, arrival);  // unknown camera
      odd.frame.camera_id = 0;
      odd.frame.person_id = 1;
      (void)watch.on_message(odd, arrival + 1.0);  // late
      if (i % 5 == 0) (void)watch.heartbeat(arrival + 0.01);
    }
  };
  const std::size_t half = frames.size() / 2;
  run(0, half);  // warm-up
  const std::size_t before = test::allocation_count();
  run(half, frames.size());
  EXPECT_EQ(test::allocation_count() - before, 0U);
  EXPECT_GT(stops, 0U);  // the person is hit: the monitor ran its whole cycle
  EXPECT_GT(watch.counts().robot_states_off_schedule, 0U);
  EXPECT_EQ(watch.counts().rejected[DatagramRejection::RepeatedSequence], frames.size());
}

// The UDP verdict output on the monitor's thread (issue 14): every verdict of the bundled cell's
// frames and heartbeats written as the compact verdict datagram and sent, without an allocation
// once warmed up; each one heard on loopback as the event said it.
TEST(HotPath, UdpVerdictOutputPublishAllocatesNothingInSteadyState) {
  const test::BundledCell bundled;
  CellWatch watch(bundled.cell, bundled.robot);
  const test::PlayedMessages played = test::played_messages(bundled.played, 1766570000.0);
  UdpVerdictInput robot(UdpEndpoint{0x7F000001, 0});
  UdpVerdictOutput output({robot.local()});
  std::size_t allocations = 0, heard = 0, contacts = 0, published = 0;
  const std::size_t half = played.frames.size() / 2;
  const auto publish = [&](const MonitorEvent& e, bool counted) {
    const std::size_t before = test::allocation_count();
    const bool sent = output.publish(e);
    if (counted) allocations += test::allocation_count() - before;
    ++published;
    VerdictMessage v;
    DatagramRejection reason{};
    if (sent && robot.poll(1.0, v, reason) == InputPoll::Message && v.sequence == e.sequence && v.verdict == e.verdict &&
        v.reason == e.reason && v.speed_scale == e.speed_scale && v.time_s == e.time)
      ++heard;
    contacts += v.link > 0 ? 1 : 0;
  };
  for (std::size_t i = 0; i < played.frames.size(); ++i) {
    const bool counted = i >= half;  // the first half warms up
    const double arrival = played.frames[i].frame.timestamp + 0.001;
    (void)watch.on_message(played.states[i], arrival);
    if (const MonitorEvent* e = watch.on_message(played.frames[i], arrival)) publish(*e, counted);
    if (i % 5 == 0) publish(watch.heartbeat(arrival + 0.01), counted);
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(heard, published);
  EXPECT_GT(contacts, 0U);  // the person is hit: datagrams with a contact were written too
}

// The UDP sender's frames (issue 14; `play`, the latency benchmark's sender): every frame of the
// bundled cell's scenario, with one joint missing in turn, written and sent without an
// allocation once each pattern of missing joints has been sent once; each one heard on loopback
// as the frame it was.
TEST(HotPath, UdpLiveSenderSendsFramesWithoutAllocatingInSteadyState) {
  const test::BundledCell bundled;
  const test::PlayedMessages played = test::played_messages(bundled.played, 1766570000.0);
  UdpLiveInput monitor(UdpEndpoint{0x7F000001, 0});
  UdpLiveSender sender(monitor.local());
  std::size_t allocations = 0, heard = 0, sent = 0;
  const std::size_t half = played.frames.size() / 2;
  ASSERT_GT(half, kJointCount);  // the first half sends every pattern below once
  InboundMessage m;
  for (std::size_t i = 0; i < played.frames.size(); ++i) {
    SkeletonFrame f = played.frames[i].frame;
    f.clear(static_cast<Joint>(i % kJointCount));
    const std::size_t before = test::allocation_count();
    const bool ok = sender.send(f, i + 1);
    if (i >= half) allocations += test::allocation_count() - before;
    ASSERT_TRUE(ok);
    ++sent;
    double arrival = 0.0;
    DatagramRejection reason{};
    if (monitor.poll(1.0, m, arrival, reason) != InputPoll::Message || m.kind != InboundKind::Skeleton || m.sequence != i + 1 ||
        m.frame.timestamp != f.timestamp)
      continue;
    bool same = true;
    for (Joint j : kAllJoints) same = same && m.frame[j].missing() == f[j].missing() && (f[j].missing() || m.frame[j].position == f[j].position);
    heard += same ? 1 : 0;
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(heard, sent);
}

// The live monitor of several people per message (issue 13): the two walkers' skeletons, each in
// its own message, gathered per camera frame and judged together; with a third body far out in
// some frames (a person started, then hidden), an unassociable skeleton, heartbeats and the
// gathering's time running out among them.
TEST(HotPath, CellWatchOfSeveralPeopleAllocatesNothingPerMessageInSteadyState) {
  const std::filesystem::path repo = SWEEPWATCH_SOURCE_DIR;
  const Cell cell = load_cell(repo / "scenarios/cells/two-walkers-pass-ur5.cell.yaml");
  const Scenario s = load_scenario(repo / "scenarios/people/two-walkers-pass-ur5.yaml");
  ASSERT_GT(cell.people.max_people, 1U);
  const SweptVolume robot = sweep_cell_schedule(cell);
  CellWatch watch(cell, robot);
  constexpr double kEpoch = 1766570000.0;
  std::vector<InboundMessage> messages;
  std::vector<std::uint64_t> seq(16, 0);
  std::uint64_t state_seq = 0;
  for (std::size_t d = 0; d < s.camera_deliveries.size(); ++d) {
    const SkeletonFrame& f = s.camera_deliveries[d].frame;
    if (d == 0 || s.camera_deliveries[d - 1].frame.timestamp != f.timestamp) {
      const RobotState planned = planned_robot_state(s.schedule, f.timestamp);
      InboundMessage state;
      state.kind = InboundKind::JointState;
      state.sequence = ++state_seq;
      state.joints = {kEpoch + f.timestamp, planned.q, planned.qdot};
      messages.push_back(state);
    }
    InboundMessage frame;
    frame.kind = InboundKind::Skeleton;
    frame.frame = f;
    frame.frame.timestamp = kEpoch + f.timestamp;
    frame.sequence = ++seq[f.person_id % 16];
    messages.push_back(frame);
    const std::size_t k = messages.size();
    if (k % 23 == 0) {  // a third body 4 m out, under a track id of its own
      frame.frame.transform(Eigen::Isometry3d(Eigen::Translation3d(4.0, 0.0, 0.0)));
      frame.frame.person_id = 14;
      frame.sequence = ++seq[14];
      messages.push_back(frame);
    }
    if (k % 31 == 0) {  // a skeleton without a neck
      frame.frame.clear(Joint::Neck);
      frame.frame.person_id = 15;
      frame.sequence = ++seq[15];
      messages.push_back(frame);
    }
  }
  std::size_t verdicts = 0;
  auto run = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      const InboundMessage& m = messages[i];
      const double arrival = (m.kind == InboundKind::JointState ? m.joints.stamp_s : m.frame.timestamp) + 0.001;
      if (watch.on_message(m, arrival) != nullptr) ++verdicts;
      if (i % 5 == 0) verdicts += watch.judge_gathered(watch.gathered_due_s()) != nullptr ? 1 : 0;
      if (i % 11 == 0) (void)watch.heartbeat(arrival + 0.01);
    }
  };
  const std::size_t half = messages.size() / 2;
  run(0, half);  // warm-up
  const std::size_t before = test::allocation_count();
  run(half, messages.size());
  EXPECT_EQ(test::allocation_count() - before, 0U);
  EXPECT_GT(verdicts, s.camera_deliveries.size() / 4);
  EXPECT_GE(watch.people().last_event().people, 2U);
  EXPECT_GT(watch.people().last_event().unassociable, 0U);
}

}  // namespace
}  // namespace sweepwatch
