#include "sweepwatch/live/cell_watch.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A cell whose still robot stands 5 m from the recorded walker (nothing can collide), one camera
// 1 m along x from the world's origin, a stale timeout of 0.1 s and a robot-state timeout of 0.1 s.
struct FarCell {
  test::TempDir dir;
  Cell cell;
  SweptVolume robot{0.01};
  FarCell() {
    test::write_file(dir / "c.yaml",
                     "sweepwatch_cell: 1\n"
                     "robot:\n  base: {xyz: [5, 5, 0]}\n  tasks:\n    - hold: [0, 0, 0, 0, 0, 0]\n      duration: 100\n"
                     "monitor: {stale_timeout: 0.1, reaction: {resume_after: 0, speed_ramp_up: 100}}\n"
                     "cameras:\n  - id: 4\n    rate: 30\n    T_world_camera: {xyz: [1, 0, 0]}\n"
                     "outputs: [udp://127.0.0.1:7401]\nrobot_state_timeout: 0.1\n");
    cell = load_cell(dir / "c.yaml");
    robot = sweep_cell_schedule(cell);
  }
};

using test::kEpoch;

InboundMessage frame_message(std::size_t walk_frame, double stamp, std::uint64_t seq, std::uint32_t camera = 4) {
  InboundMessage m;
  m.kind = InboundKind::Skeleton;
  m.frame = test::cmu_walk().frames[walk_frame];
  m.frame.camera_id = camera;
  m.frame.timestamp = stamp;
  m.frame.transform(Eigen::Isometry3d(Eigen::Translation3d(-1, 0, 0)));  // into the camera's frame
  m.sequence = seq;
  return m;
}

InboundMessage robot_message(double stamp, std::uint64_t seq) {
  InboundMessage m;
  m.kind = InboundKind::JointState;
  m.joints.stamp_s = stamp;
  m.sequence = seq;
  return m;
}

TEST(CellWatch, FramesWaitForTheScheduleClockThenRunOnIt) {
  FarCell f;
  CellWatch w(f.cell, f.robot);
  EXPECT_EQ(w.on_message(frame_message(0, kEpoch - 0.1, 1), kEpoch - 0.099), nullptr);
  EXPECT_EQ(w.counts().rejected[DatagramRejection::BeforeClock], 1U);
  const MonitorEvent& blind = w.heartbeat(kEpoch - 0.05);
  EXPECT_EQ(blind.verdict, Verdict::Stop);
  EXPECT_EQ(blind.reason, VerdictReason::NoRobotState);
  EXPECT_EQ(blind.sequence, 0U);

  EXPECT_EQ(w.on_message(robot_message(kEpoch, 1), kEpoch + 0.001), nullptr);
  EXPECT_EQ(w.epoch_s(), kEpoch);
  // Clock known, no frame yet: blind, said without ticking the monitor (its first event is the frame's).
  const MonitorEvent& no_frame = w.heartbeat(kEpoch + 0.2);
  EXPECT_EQ(no_frame.verdict, Verdict::Stop);
  EXPECT_EQ(no_frame.reason, VerdictReason::NoData);
  EXPECT_NEAR(no_frame.time, 0.2, 1e-6);
  const MonitorEvent* e = w.on_message(frame_message(0, kEpoch + 0.5, 2), kEpoch + 0.502);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->sequence, 0U);
  EXPECT_EQ(e->time, 0.5);  // stamp − epoch
  // Moved from the camera's frame to the world: the walk's own positions again.
  const SkeletonFrame& walk = test::cmu_walk().frames[0];
  EXPECT_TRUE(e->repaired[Joint::Neck].position.isApprox(walk[Joint::Neck].position, 1e-12));
  EXPECT_EQ(w.camera_offsets()[0].count(), 2U);
  EXPECT_NEAR(w.camera_offsets()[0].last(), 0.002, 1e-6);
  EXPECT_NEAR(w.camera_offsets()[0].max(), 0.002, 1e-6);
  EXPECT_NEAR(w.robot_offset().last(), 0.001, 1e-6);
}

TEST(CellWatch, DropsWhatMustNotReachTheMonitorAndCountsEachByReason) {
  FarCell f;
  CellWatch w(f.cell, f.robot);
  (void)w.on_message(robot_message(kEpoch, 1), kEpoch);
  ASSERT_NE(w.on_message(frame_message(0, kEpoch + 0.01, 10), kEpoch + 0.011), nullptr);
  EXPECT_EQ(w.on_message(frame_message(4, kEpoch + 0.04, 10), kEpoch + 0.041), nullptr);
  EXPECT_EQ(w.on_message(frame_message(4, kEpoch + 0.04, 9), kEpoch + 0.041), nullptr);
  EXPECT_EQ(w.on_message(frame_message(4, kEpoch + 0.04, 11, 7), kEpoch + 0.041), nullptr);
  // Stamped 0.15 s before it arrived, the stale timeout being 0.1 s: late, never a verdict.
  EXPECT_EQ(w.on_message(frame_message(4, kEpoch + 0.04, 12), kEpoch + 0.19), nullptr);
  EXPECT_EQ(w.on_message(robot_message(kEpoch, 1), kEpoch + 0.05), nullptr);
  const RejectionCounts& r = w.counts().rejected;
  EXPECT_EQ(r[DatagramRejection::RepeatedSequence], 2U);  // the frame's and the robot state's
  EXPECT_EQ(r[DatagramRejection::ReorderedSequence], 1U);
  EXPECT_EQ(r[DatagramRejection::UnknownCamera], 1U);
  EXPECT_EQ(r[DatagramRejection::Late], 1U);
  EXPECT_EQ(r.total(), 5U);
  EXPECT_EQ(w.counts().frames, 1U);
  EXPECT_EQ(w.counts().robot_states, 1U);
}

TEST(CellWatch, ASilentControllerStopsWithNoRobotStateAndSilentCamerasWithNoData) {
  FarCell f;
  CellWatch w(f.cell, f.robot);
  std::uint64_t seq = 1;
  double t = 0.0;
  std::size_t k = 0;
  for (; k < 20; ++k, t += 1.0 / 30.0) {  // 20 frames with a state before each: clear
    (void)w.on_message(robot_message(kEpoch + t, seq), kEpoch + t);
    ASSERT_NE(w.on_message(frame_message(4 * k, kEpoch + t, seq), kEpoch + t), nullptr);
    ++seq;
  }
  ASSERT_EQ(w.monitor().last_event().verdict, Verdict::Clear);
  const double last_state = t - 1.0 / 30.0;
  bool stopped = false;
  for (; k < 30; ++k, t += 1.0 / 30.0) {  // the frames go on, the states do not
    const MonitorEvent* e = w.on_message(frame_message(4 * k, kEpoch + t, seq++), kEpoch + t);
    ASSERT_NE(e, nullptr);
    if (t - last_state > f.cell.robot_state_timeout_s) {
      EXPECT_EQ(e->verdict, Verdict::Stop) << t - last_state;
      EXPECT_EQ(e->reason, VerdictReason::NoRobotState);
      stopped = true;
    } else {
      EXPECT_EQ(e->verdict, Verdict::Clear) << t - last_state;
    }
  }
  EXPECT_TRUE(stopped);
  // Now the frames stop too: a heartbeat within the stale timeout holds the stop; after it, no data.
  const double last_frame = t - 1.0 / 30.0;
  EXPECT_EQ(w.heartbeat(kEpoch + last_frame + 0.05).reason, VerdictReason::NoRobotState);
  EXPECT_EQ(w.heartbeat(kEpoch + last_frame + 0.15).reason, VerdictReason::NoData);
  EXPECT_NEAR(w.next_heartbeat_s(), kEpoch + last_frame + 0.15 + 1.0 / 30.0, 1e-6);
  EXPECT_EQ(w.counts().heartbeats, 2U);
}

// FarCell's robot and walker seen by two cameras (ids 2 and 5, both at the world's origin), fused
// by the joint estimator; 30 Hz each, camera 5 half a period after camera 2.
struct TwoCameraCell {
  test::TempDir dir;
  Cell cell;
  SweptVolume robot{0.01};
  TwoCameraCell() {
    test::write_file(dir / "c.yaml",
                     "sweepwatch_cell: 1\n"
                     "robot:\n  base: {xyz: [5, 5, 0]}\n  tasks:\n    - hold: [0, 0, 0, 0, 0, 0]\n      duration: 100\n"
                     "monitor: {prediction: estimator, stale_timeout: 0.1, reaction: {resume_after: 0, speed_ramp_up: 100}}\n"
                     "cameras:\n  - id: 2\n    rate: 30\n  - id: 5\n    rate: 30\n"
                     "outputs: [udp://127.0.0.1:7401]\n");
    cell = load_cell(dir / "c.yaml");
    robot = sweep_cell_schedule(cell);
  }
};

InboundMessage world_frame(std::size_t walk_frame, double stamp, std::uint64_t seq, std::uint32_t camera) {
  InboundMessage m = frame_message(walk_frame, stamp, seq, camera);
  m.frame.transform(Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)));  // these cameras sit at the origin
  return m;
}

TEST(CellWatch, TwoCamerasFeedTheEstimatorAndOneFallingSilentDegradesToTheOther) {
  TwoCameraCell f;
  CellWatch w(f.cell, f.robot);
  const double period = 1.0 / 30.0;
  (void)w.on_message(robot_message(kEpoch, 1), kEpoch);
  std::uint64_t seq = 1;
  std::size_t k = 0;
  double t = 0.0;
  for (; k < 20; ++k, t += period, ++seq) {  // both cameras: 20 frames each
    (void)w.on_message(robot_message(kEpoch + t, seq + 1), kEpoch + t);
    const MonitorEvent* a = w.on_message(world_frame(4 * k, kEpoch + t, seq, 2), kEpoch + t);
    const MonitorEvent* b = w.on_message(world_frame(4 * k + 2, kEpoch + t + period / 2, seq, 5), kEpoch + t + period / 2);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->camera_id, 5U);
  }
  EXPECT_EQ(w.monitor().last_event().verdict, Verdict::Clear);
  // Camera 5 falls silent; camera 2 goes on for a second: the verdicts go on (no `no data`), and
  // a heartbeat between two of its frames holds them.
  for (; k < 50; ++k, t += period, ++seq) {
    (void)w.on_message(robot_message(kEpoch + t, seq + 1), kEpoch + t);
    const MonitorEvent* a = w.on_message(world_frame(4 * k, kEpoch + t, seq, 2), kEpoch + t);
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->verdict, Verdict::Clear) << t;
    EXPECT_EQ(w.heartbeat(kEpoch + t + period / 2).reason, VerdictReason::NoCollision) << t;
  }
  // A frame of camera 5 stamped far before it arrived: late, counted against camera 5 alone.
  EXPECT_EQ(w.on_message(world_frame(0, kEpoch + t - 0.5, seq, 5), kEpoch + t), nullptr);
  // Both silent: held within the stale timeout, `no data` past it, and never clear.
  const double last = t - period;
  EXPECT_NE(w.heartbeat(kEpoch + last + 0.05).reason, VerdictReason::NoData);
  const MonitorEvent& blind = w.heartbeat(kEpoch + last + 0.15);
  EXPECT_EQ(blind.verdict, Verdict::Stop);
  EXPECT_EQ(blind.reason, VerdictReason::NoData);

  ASSERT_EQ(w.camera_counts().size(), 2U);
  const CellCameraCounts& two = w.camera_counts()[0];
  const CellCameraCounts& five = w.camera_counts()[1];
  EXPECT_EQ(two.frames, 50U);
  // A clean walk: the filter refuses none; but the very first frame only starts the estimator's
  // tracks (a joint's first measurement is tentative, JointEstimator), so it has no pose to give.
  EXPECT_EQ(two.accepted, 49U);
  EXPECT_EQ(two.filtered, 1U);
  EXPECT_EQ(five.frames, 20U);
  EXPECT_EQ(five.accepted, 20U);
  EXPECT_EQ(two.rejected[DatagramRejection::Late], 0U);
  EXPECT_EQ(five.rejected[DatagramRejection::Late], 1U);
  EXPECT_EQ(w.counts().rejected[DatagramRejection::Late], 1U);
  // Each camera's frames reached the estimator under its own id.
  const JointEstimator* estimator = w.monitor().estimator();
  ASSERT_NE(estimator, nullptr);
  EXPECT_EQ(estimator->counts(2).frames, 50U);
  EXPECT_EQ(estimator->counts(5).frames, 20U);
  EXPECT_EQ(estimator->counts(0).frames + estimator->counts(1).frames + estimator->counts(3).frames + estimator->counts(4).frames, 0U);
}

TEST(CellWatch, AFrameOlderThanTheEstimatorsLagIsCountedTooOld) {
  TwoCameraCell f;
  CellWatch w(f.cell, f.robot);
  (void)w.on_message(robot_message(kEpoch, 1), kEpoch);
  (void)w.on_message(robot_message(kEpoch + 0.25, 2), kEpoch + 0.25);
  (void)w.on_message(world_frame(0, kEpoch + 0.27, 1, 2), kEpoch + 0.27);  // starts the tracks
  ASSERT_TRUE(w.on_message(world_frame(4, kEpoch + 0.30, 2, 2), kEpoch + 0.30)->frame_accepted);
  // Camera 5's frame captured 0.25 s before camera 2's newest (max_lag 0.2 s), arriving within
  // the stale timeout of its own stamp: the monitor refuses it, and it is counted so.
  const MonitorEvent* old = w.on_message(world_frame(1, kEpoch + 0.05, 1, 5), kEpoch + 0.06);
  ASSERT_NE(old, nullptr);
  EXPECT_EQ(old->reason, VerdictReason::TimeNotIncreasing);
  EXPECT_EQ(w.camera_counts()[1].too_old, 1U);
  EXPECT_EQ(w.camera_counts()[1].accepted, 0U);
  // One within the lag updates the estimate out of sequence.
  ASSERT_NE(w.on_message(world_frame(2, kEpoch + 0.20, 2, 5), kEpoch + 0.21), nullptr);
  EXPECT_EQ(w.camera_counts()[1].accepted, 1U);
  EXPECT_EQ(w.camera_counts()[1].too_old, 1U);
  EXPECT_EQ(w.camera_counts()[1].frames, 2U);
  EXPECT_EQ(w.monitor().estimator()->counts(5).frames, 1U);
}

TEST(CellWatch, TheFinalStopComesAfterEveryVerdict) {
  FarCell f;
  CellWatch w(f.cell, f.robot);
  (void)w.on_message(robot_message(kEpoch, 1), kEpoch);
  std::uint64_t last_sequence = 0;
  for (std::uint64_t k = 0; k < 10; ++k) {
    const double t = 0.033 * static_cast<double>(k);
    (void)w.on_message(robot_message(kEpoch + t, k + 2), kEpoch + t);
    const MonitorEvent* e = w.on_message(frame_message(4 * k, kEpoch + t, k + 1), kEpoch + t);
    ASSERT_NE(e, nullptr);
    last_sequence = e->sequence;
  }
  ASSERT_EQ(w.monitor().last_event().verdict, Verdict::Clear);
  last_sequence = std::max(last_sequence, w.heartbeat(kEpoch + 0.35).sequence);
  const MonitorEvent& last = w.final_stop(kEpoch + 0.36);
  EXPECT_EQ(last.verdict, Verdict::Stop);
  EXPECT_EQ(last.speed_scale, 0.0);
  EXPECT_EQ(last.reason, VerdictReason::NoData);
  EXPECT_FALSE(last.has_frame);
  EXPECT_GT(last.sequence, last_sequence);
  EXPECT_NEAR(last.time, 0.36, 1e-6);
}

// FarCell watching two people (monitor.max_people 2): each skeleton of a camera frame comes in
// its own message, under the tracker's track id.
struct TwoPeopleCell {
  test::TempDir dir;
  Cell cell;
  SweptVolume robot{0.01};
  TwoPeopleCell() {
    test::write_file(dir / "c.yaml",
                     "sweepwatch_cell: 1\n"
                     "robot:\n  base: {xyz: [5, 5, 0]}\n  tasks:\n    - hold: [0, 0, 0, 0, 0, 0]\n      duration: 100\n"
                     "monitor: {max_people: 2, stale_timeout: 0.1, reaction: {resume_after: 0, speed_ramp_up: 100}}\n"
                     "cameras:\n  - id: 4\n    rate: 30\n    T_world_camera: {xyz: [1, 0, 0]}\n"
                     "outputs: [udp://127.0.0.1:7401]\nrobot_state_timeout: 0.1\n");
    cell = load_cell(dir / "c.yaml");
    robot = sweep_cell_schedule(cell);
  }
};

// The walk's frame k seen `dy` metres farther along y, under track id `track`.
InboundMessage person_frame(std::size_t k, double stamp, std::uint32_t track, double dy, std::uint64_t seq) {
  InboundMessage m = frame_message(4 * k, stamp, seq);
  m.frame.person_id = track;
  m.frame.transform(Eigen::Isometry3d(Eigen::Translation3d(0, dy, 0)));
  return m;
}

// The skeletons of one camera frame are judged together, once every person expected has one (or
// when the gathering's time is up); the people are told apart by place, not by the track ids,
// which the sender swaps; one hidden past the stale timeout stops the cell (no data) though the
// other is seen; a third body with both monitors taken stops it (too many people).
TEST(CellWatch, SeveralPeopleAreGatheredPerCameraFrameAndToldApartByPlace) {
  TwoPeopleCell f;
  CellWatch w(f.cell, f.robot);
  constexpr double kPeriod = 1.0 / 30.0;
  constexpr double kApart = 2.0;  // m along y between the two
  std::map<std::uint32_t, std::uint64_t> seq;  // per track id
  const auto send = [&](std::size_t k, std::uint32_t track, double dy, double arrival) {
    return w.on_message(person_frame(k, kEpoch + static_cast<double>(k) * kPeriod, track, dy, ++seq[track]), arrival);
  };
  std::uint64_t state_seq = 0;
  const auto robot_at = [&](std::size_t k) {
    const double t = kEpoch + static_cast<double>(k) * kPeriod;
    (void)w.on_message(robot_message(t, ++state_seq), t);
  };
  // Frame 0: nobody expected yet, so both wait for the gathering's time (watch has published
  // since it started: the gathering ends at the next heartbeat at the latest).
  robot_at(0);
  (void)w.heartbeat(kEpoch);
  EXPECT_EQ(send(0, 7, 0.0, kEpoch + 0.0001), nullptr);
  EXPECT_DOUBLE_EQ(w.gathered_due_s(), kEpoch + 0.0001 + f.cell.frame_gather_s);
  EXPECT_EQ(send(0, 3, kApart, kEpoch + 0.0002), nullptr);
  const MonitorEvent* first = w.judge_gathered(kEpoch + 0.0001 + f.cell.frame_gather_s);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(w.people().last_event().people, 2U);
  ASSERT_EQ(w.people().associations().size(), 2U);
  const std::int32_t near_person = w.people().associations()[0].person;
  const std::int32_t far_person = w.people().associations()[1].person;
  EXPECT_NE(near_person, far_person);
  EXPECT_EQ(w.gathered_due_s(), std::numeric_limits<double>::infinity());
  // Frames 1..9: the second skeleton completes each; the track ids swap every frame.
  std::uint64_t last_sequence = first->sequence;
  for (std::size_t k = 1; k < 10; ++k) {
    robot_at(k);
    const double arrival = kEpoch + static_cast<double>(k) * kPeriod + 0.0001;
    const bool swapped = k % 2 == 1;
    EXPECT_EQ(send(k, swapped ? 3 : 7, 0.0, arrival), nullptr) << k;
    const MonitorEvent* e = send(k, swapped ? 7 : 3, kApart, arrival);
    ASSERT_NE(e, nullptr) << k;
    EXPECT_GT(e->sequence, last_sequence);
    last_sequence = e->sequence;
    ASSERT_EQ(w.people().associations().size(), 2U);
    EXPECT_EQ(w.people().associations()[0].person, near_person) << k;
    EXPECT_EQ(w.people().associations()[1].person, far_person) << k;
    EXPECT_EQ(e->verdict, Verdict::Clear) << k;  // the robot is far from both
    EXPECT_EQ(e->verdict, w.people().last_event().verdict);
    EXPECT_EQ(e->time, w.people().last_event().time);
  }
  EXPECT_EQ(w.counts().frames, 20U);
  EXPECT_EQ(w.camera_counts()[0].accepted, 20U);
  EXPECT_EQ(w.counts().rejected.total(), 0U);  // each track id numbers its own frames
  // The far one hidden: the near one's frames wait for the gathering's time, then are judged; past
  // the stale timeout since the far one was last seen the cell is blind.
  const double hidden_from = 9.0 * kPeriod;
  bool blind = false;
  for (std::size_t k = 10; k < 16; ++k) {
    robot_at(k);
    const double arrival = kEpoch + static_cast<double>(k) * kPeriod + 0.0001;
    EXPECT_EQ(send(k, 7, 0.0, arrival), nullptr) << k;
    const MonitorEvent* e = w.judge_gathered(w.gathered_due_s());
    ASSERT_NE(e, nullptr) << k;
    EXPECT_TRUE(e->has_frame);
    if (static_cast<double>(k) * kPeriod - hidden_from > f.cell.monitor.stale_timeout_s) {
      EXPECT_EQ(e->verdict, Verdict::Stop) << k;
      EXPECT_EQ(e->reason, VerdictReason::NoData) << k;
      blind = true;
    } else {
      EXPECT_EQ(e->verdict, Verdict::Clear) << k;
    }
  }
  EXPECT_TRUE(blind);
  // A third body 4 m away while both monitors are taken (the hidden one is still expected).
  robot_at(16);
  const double arrival = kEpoch + 16.0 * kPeriod + 0.0001;
  EXPECT_EQ(send(16, 7, 0.0, arrival), nullptr);
  const MonitorEvent* e = send(16, 11, 2.0 * kApart, arrival);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->verdict, Verdict::Stop);
  EXPECT_EQ(e->reason, VerdictReason::TooManyPeople);
  EXPECT_EQ(w.camera_counts()[0].unassociated, 1U);
  EXPECT_EQ(w.people().last_event().overflow, 1U);
}

// A UR5 held at a configuration whose six angles all differ, far from the walker: a joint state
// whose names give its positions in another order is the same state; unknown or left-out names
// are dropped and counted, never given to the monitor.
TEST(CellWatch, NamedJointsArePutInTheRobotsOrderAndUnknownOrMissingNamesAreCounted) {
  test::TempDir dir;
  test::write_file(dir / "c.yaml",
                   "sweepwatch_cell: 1\n"
                   "robot:\n  base: {xyz: [5, 5, 0]}\n  tasks:\n    - hold: [0.1, -0.2, 0.3, -0.4, 0.5, -0.6]\n      duration: 100\n"
                   "cameras:\n  - id: 4\n    rate: 30\n"
                   "outputs: [udp://127.0.0.1:7401]\n");
  const Cell cell = load_cell(dir / "c.yaml");
  const SweptVolume robot = sweep_cell_schedule(cell);
  CellWatch w(cell, robot);
  const JointVector hold = (JointVector() << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6).finished();
  // The robot's joints listed backwards, positions with them.
  const char* robot_order[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
  InboundMessage m = robot_message(kEpoch, 1);
  m.joints.named = true;
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    ASSERT_TRUE(m.joints.names[i].assign(robot_order[kRobotDof - 1 - i]));
    m.joints.q[static_cast<Eigen::Index>(i)] = hold[static_cast<Eigen::Index>(kRobotDof - 1 - i)];
  }
  EXPECT_EQ(w.on_message(m, kEpoch), nullptr);
  ASSERT_NE(w.monitor().robot_state(), nullptr);
  EXPECT_EQ(w.monitor().robot_state()->q, hold);
  EXPECT_EQ(w.counts().robot_states, 1U);
  EXPECT_EQ(w.counts().robot_states_off_schedule, 0U);
  // The same positions read in the robot's order (names ignored) would be off the schedule.
  InboundMessage unnamed = m;
  unnamed.joints.named = false;
  unnamed.sequence = 2;
  (void)w.on_message(unnamed, kEpoch + 0.01);
  EXPECT_EQ(w.counts().robot_states_off_schedule, 1U);
  // A gripper's joint in place of the elbow: unknown; the elbow named twice: the wrist left out.
  InboundMessage unknown = m;
  unknown.sequence = 3;
  ASSERT_TRUE(unknown.joints.names[3].assign("gripper_joint"));
  (void)w.on_message(unknown, kEpoch + 0.02);
  InboundMessage twice = m;
  twice.sequence = 4;
  ASSERT_TRUE(twice.joints.names[0].assign("elbow_joint"));
  (void)w.on_message(twice, kEpoch + 0.03);
  EXPECT_EQ(w.counts().rejected[DatagramRejection::UnknownJointName], 1U);
  EXPECT_EQ(w.counts().rejected[DatagramRejection::MissingJointName], 1U);
  EXPECT_EQ(w.counts().robot_states, 2U);  // the two with known names only
}

}  // namespace
}  // namespace sweepwatch
