#include "sweepwatch/monitor/monitor.hpp"

#include <algorithm>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "sweepwatch/collision/segment_distance.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"
#include "sweepwatch/skeleton/torso_frame.hpp"
#include "test_support.hpp"
#include "sequenced_draws.hpp"

namespace sweepwatch {
namespace {

std::filesystem::path scenario_file(const std::string& name) {
  return std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / (name + ".yaml");
}

// Every bundled scenario, checked against its own ground truth (the one `eval` uses: every bone of
// the BVH): a true contact must be met by a stop before it; a run without contact must raise no
// stop.
class BundledScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledScenario, VerdictsAgreeWithTheGroundTruth) {
  const Scenario s = load_scenario(scenario_file(GetParam()));
  const GroundTruth gt = scenario_ground_truth(s);
  const SweptVolume robot = sweep_schedule(s);
  std::size_t not_one_body = 0;
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
    not_one_body += e.reason == VerdictReason::NotOneBody ? 1 : 0;
  };
  const ReplaySummary r = replay(s, robot, o);
  EXPECT_EQ(r.frames, s.camera.frames.size());
  EXPECT_FALSE(r.first_no_data_stop_s.has_value()) << "a clean recording never goes stale";
  EXPECT_EQ(not_one_body, 0U) << "one person's recording is one body";
  if (gt.collides()) {
    ASSERT_TRUE(r.first_stop_s.has_value()) << "missed: true contact at " << gt.first_contact();
    EXPECT_LT(*r.first_stop_s, gt.first_contact());
  } else {
    EXPECT_FALSE(r.first_stop_s.has_value()) << "false stop at " << *r.first_stop_s << " s, closest " << gt.min_distance_m << " m";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, BundledScenario,
                         ::testing::Values("fig7-still-robot-touched", "task1-mixing-across-clear", "task1-mixing-across-collision",
                                           "task2-hammering-in-front-clear", "task2-hammering-in-front-collision",
                                           "task3-walks-out-of-the-way-clear", "task3-stays-in-the-way-collision"));

TEST(BundledScenarios, EachPairHasOneContactAndOneClearRun) {
  // The outcome follows from the motion: the ground truth, not a label, says which run collides.
  for (const auto& [clear, collision] : {std::pair{"task1-mixing-across-clear", "task1-mixing-across-collision"},
                                         std::pair{"task2-hammering-in-front-clear", "task2-hammering-in-front-collision"},
                                         std::pair{"task3-walks-out-of-the-way-clear", "task3-stays-in-the-way-collision"}}) {
    const Scenario a = load_scenario(scenario_file(clear));
    const Scenario b = load_scenario(scenario_file(collision));
    EXPECT_FALSE(scenario_ground_truth(a).collides()) << clear;
    EXPECT_TRUE(scenario_ground_truth(b).collides()) << collision;
  }
}

// The events of one replay, as the JSON Lines `run --events` writes.
std::string replay_events(const Scenario& s, const SweptVolume& robot) {
  std::ostringstream out;
  ReplayOptions o;
  o.events = &out;
  replay(s, robot, o);
  return out.str();
}

TEST(Replay, SameInputTwiceGivesByteIdenticalEvents) {
  const Scenario s = load_scenario(scenario_file("task2-hammering-in-front-collision"));
  const SweptVolume robot = sweep_schedule(s);
  const std::string a = replay_events(s, robot);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, replay_events(s, robot));
}

TEST(Replay, ScheduleSweepCacheIsWrittenLoadedAndRefused) {
  test::TempDir dir;
  const Scenario a = load_scenario(scenario_file("task1-mixing-across-clear"));
  const Scenario b = load_scenario(scenario_file("task2-hammering-in-front-clear"));
  const SweptVolume made = cached_schedule_sweep(a, dir / "a.sweep");
  ASSERT_TRUE(std::filesystem::exists(dir / "a.sweep"));
  const SweptVolume loaded = cached_schedule_sweep(a, dir / "a.sweep");
  EXPECT_EQ(loaded.voxel_count(), made.voxel_count());
  EXPECT_EQ(loaded.interval_count(), made.interval_count());
  // Replaying with the loaded sweep gives the same events as with the computed one.
  EXPECT_EQ(replay_events(a, made), replay_events(a, loaded));
  EXPECT_THROW(cached_schedule_sweep(b, dir / "a.sweep"), InputError);
  Scenario wider = a;
  wider.robot_margin_m += 0.01;
  EXPECT_THROW(cached_schedule_sweep(wider, dir / "a.sweep"), InputError);
}

TEST(Replay, StaleInputStopsWithNoData) {
  Scenario s = load_scenario(scenario_file("task1-mixing-across-clear"));
  // The camera loses the person for 0.5 s (18 periods at 27 Hz) in the middle of the run.
  const double gap_begin = 2.0, gap_end = 2.5;
  std::erase_if(s.camera.frames, [&](const SkeletonFrame& f) { return f.timestamp > gap_begin && f.timestamp < gap_end; });
  const SweptVolume robot = sweep_schedule(s);
  std::vector<MonitorEvent> events;
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) { events.push_back(e); };
  const ReplaySummary r = replay(s, robot, o);
  ASSERT_TRUE(r.first_no_data_stop_s.has_value());
  EXPECT_GT(*r.first_no_data_stop_s, gap_begin);
  EXPECT_LE(*r.first_no_data_stop_s, gap_begin + s.monitor.stale_timeout_s + 1.0 / s.camera_rate_hz + 1e-9);
  for (const MonitorEvent& e : events) {
    if (e.has_frame || e.time < gap_begin + s.monitor.stale_timeout_s + 1e-9) continue;
    EXPECT_EQ(e.verdict, Verdict::Stop) << e.time;
    EXPECT_EQ(e.reason, VerdictReason::NoData) << e.time;
  }
}

// A monitor over a still UR5 and frames from the real walk, for the fail-safe rules.
struct StillRobot {
  SweptVolume robot{0.01};
  StillRobot() {
    RobotTask still;
    still.trajectory.t = {0.0, 100.0};
    still.trajectory.q = {JointVector::Zero(), JointVector::Zero()};
    RobotModel ur = ur5();
    ur.T_world_base = Eigen::Translation3d(5.0, 5.0, 0.0) * Eigen::Isometry3d::Identity();  // far from the person
    EXPECT_EQ(sweep_robot_task(RobotCapsules(ur), still, {}, robot), SweepStatus::Ok);
  }
};

// Settings whose reaction has no hysteresis (no hold, the scale back to 1 within one frame): for
// the tests of the fail-safe logic, which speak of one frame's verdict. The robot still starts
// stopped: the first frame's verdict is `stop`, reason `resuming`.
MonitorSettings without_hysteresis(MonitorSettings s = {}) {
  s.reaction.resume_after_s = 0.0;
  s.reaction.speed_ramp_up_per_s = 100.0;
  return s;
}

SkeletonFrame walk_frame(std::size_t i, double t) {
  SkeletonFrame f = test::cmu_walk().frames[i];
  f.timestamp = t;
  return f;
}

TEST(Monitor, NoFrameYetMeansStop) {
  StillRobot r;
  Monitor m(MonitorSettings{}, r.robot);
  const MonitorEvent& e = m.tick(1.0);
  EXPECT_EQ(e.verdict, Verdict::Stop);
  EXPECT_EQ(e.reason, VerdictReason::NoData);
}

TEST(Monitor, TheCheckDrivenSweepSamplesNothingFarFromTheRobotAndEverythingWithout) {
  // The person 5 m from the robot: the check-driven monitor samples no voxel of the window, the
  // full one every voxel of it; the whole sweep is there on demand either way.
  StillRobot r;
  for (const bool driven : {true, false}) {
    MonitorSettings s;
    s.check_driven_sweep = driven;
    Monitor m(s, r.robot);
    (void)m.process(walk_frame(0, 1.0));
    ASSERT_TRUE(m.process(walk_frame(4, 1.033)).frame_accepted);
    SweptVolume full(s.grid_spacing_m);
    ASSERT_EQ(m.full_human_sweep(full), SweepStatus::Ok);
    EXPECT_GT(full.voxel_count(), 1000U);
    EXPECT_EQ(m.near_sweep().voxel_count(), driven ? 0U : full.voxel_count()) << (driven ? "check-driven" : "full");
  }
}

TEST(Monitor, RejectedFramesHoldTheVerdictThenStop) {
  StillRobot r;
  MonitorSettings settings = without_hysteresis();
  settings.stale_timeout_s = 0.1;
  settings.carry.hidden_s = 0.0;  // the paper's per-frame rules only
  Monitor m(settings, r.robot);
  const MonitorEvent& start = m.process(walk_frame(0, 1.0));
  EXPECT_EQ(start.verdict, Verdict::Stop);  // the robot starts stopped
  EXPECT_EQ(start.reason, VerdictReason::Resuming);
  EXPECT_EQ(m.process(walk_frame(4, 1.033)).verdict, Verdict::Clear);
  SkeletonFrame wild = walk_frame(8, 1.066);
  wild.observe(Joint::LWrist, wild[Joint::LWrist].position + Eigen::Vector3d(0, 0, 1.5));
  const MonitorEvent& held = m.process(wild);
  EXPECT_FALSE(held.frame_accepted);
  EXPECT_EQ(held.reason, VerdictReason::HeldAfterRejection);
  EXPECT_EQ(held.verdict, Verdict::Clear);
  wild.timestamp = 1.2;  // 167 ms after the last accepted frame: the monitor cannot see
  const MonitorEvent& blind = m.process(wild);
  EXPECT_EQ(blind.verdict, Verdict::Stop);
  EXPECT_EQ(blind.reason, VerdictReason::NoData);
  // A frame that cannot be repaired (no neck) is never "no human": it is not accepted either.
  SkeletonFrame headless = walk_frame(12, 1.25);
  headless.clear(Joint::Neck);
  EXPECT_EQ(m.process(headless).verdict, Verdict::Stop);
  // Seeing again: the first accepted frame after the blind stretch cannot clear on its own (its
  // sweep starts from a stale pose); the next one can.
  const MonitorEvent& first = m.process(walk_frame(16, 1.3));
  EXPECT_TRUE(first.frame_accepted);
  EXPECT_EQ(first.verdict, Verdict::Stop);
  EXPECT_EQ(first.reason, VerdictReason::NoData);
  EXPECT_EQ(m.process(walk_frame(20, 1.333)).verdict, Verdict::Clear);
}

TEST(Monitor, HiddenJointKeepsItsOffsetForTheCarryTimeThenFallsBackToItsParent) {
  StillRobot r;
  MonitorSettings settings;
  settings.carry.hidden_s = 0.1;
  settings.carry.hands_while_hidden = false;  // the hand as any other joint
  Monitor m(settings, r.robot);
  const SkeletonFrame seen = walk_frame(0, 1.0);
  m.process(seen);
  const Eigen::Vector3d offset = seen[Joint::RWrist].position - seen[Joint::RElbow].position;
  SkeletonFrame hidden = walk_frame(4, 1.037);
  hidden.clear(Joint::RWrist);
  const MonitorEvent& carried = m.process(hidden);
  ASSERT_TRUE(carried.frame_accepted);
  EXPECT_TRUE(carried.repaired[Joint::RWrist].repaired());
  EXPECT_EQ(carried.repaired[Joint::RWrist].mapped_to, Joint::RWrist);
  EXPECT_TRUE(carried.repaired[Joint::RWrist].position.isApprox(hidden[Joint::RElbow].position + offset, 1e-12));
  hidden = walk_frame(8, 1.15);  // 150 ms after it was last seen: §3.4's mapping again
  hidden.clear(Joint::RWrist);
  const MonitorEvent& mapped = m.process(hidden);
  EXPECT_EQ(mapped.repaired[Joint::RWrist].mapped_to, Joint::RElbow);
  EXPECT_EQ(mapped.repaired[Joint::RWrist].position, hidden[Joint::RElbow].position);
  // By default a hand stays a hand for as long as it is hidden.
  settings.carry.hands_while_hidden = true;
  Monitor kept(settings, r.robot);
  kept.process(seen);
  const MonitorEvent& late = kept.process(hidden);  // 150 ms later, still hidden
  EXPECT_EQ(late.repaired[Joint::RWrist].mapped_to, Joint::RWrist);
  EXPECT_TRUE(late.repaired[Joint::RWrist].position.isApprox(hidden[Joint::RElbow].position + offset, 1e-12));
}

// Verdicts and reasons of the scenario's camera frames, one per frame (ticks left out).
std::vector<std::pair<Verdict, VerdictReason>> frame_verdicts(const Scenario& s, const SweptVolume& robot) {
  std::vector<std::pair<Verdict, VerdictReason>> out;
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
    if (e.has_frame) out.emplace_back(e.verdict, e.reason);
  };
  replay(s, robot, o);
  return out;
}

TEST(Monitor, OneWildEyeCannotTurnStopsIntoClears) {
  // A single eye at 1e308 m was accepted (the paper's segments leave the face unjudged) and read
  // `clear` on 16 frames where the clean run stops. Now the wild eye is dropped (the other eye
  // still makes the head frame) and every frame's verdict is the clean run's.
  Scenario s = load_scenario(scenario_file("fig7-still-robot-touched"));
  const SweptVolume robot = sweep_schedule(s);
  const auto clean = frame_verdicts(s, robot);
  const auto first_stop = static_cast<std::size_t>(
      std::find(clean.begin(), clean.end(), std::pair{Verdict::Stop, VerdictReason::CollisionPredicted}) - clean.begin());
  ASSERT_LT(first_stop, clean.size());
  ASSERT_GT(first_stop, 3U);
  const std::size_t k = first_stop - 3;
  SkeletonFrame& f = s.camera.frames[k];
  f.observe(Joint::REye, Eigen::Vector3d(1e308, f[Joint::REye].position.y(), f[Joint::REye].position.z()));
  const auto wild = frame_verdicts(s, robot);
  ASSERT_EQ(wild.size(), clean.size());
  for (std::size_t i = 0; i < clean.size(); ++i) EXPECT_EQ(wild[i], clean[i]) << "frame " << i;
}

// Per frame of a replay: what the per-joint plausibility test below reads.
struct FrameOutcome {
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  bool accepted = false;
  JointStatus wrist = JointStatus::Missing;
  Joint wrist_from = Joint::Neck;
};

std::vector<FrameOutcome> frame_outcomes(const Scenario& s, const SweptVolume& robot, Joint wrist) {
  std::vector<FrameOutcome> out;
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
    if (e.has_frame) out.push_back({e.verdict, e.reason, e.frame_accepted, e.repaired[wrist].status, e.repaired[wrist].mapped_to});
  };
  replay(s, robot, o);
  return out;
}

TEST(Monitor, AHandDroppedAsWildNearTheRobotDoesNotTurnAStopIntoAClear) {
  // fig7: a hand reaches for the still robot. From three frames before the clean run's first
  // stop predicted for a hand to the end, that hand's wrist is reported 1 m off (wild). The paper's rule
  // rejects every such frame: held, then `no data` stops. The per-joint rule drops the wrist and
  // keeps the frame only because the carry holds the hand at its last plausible offset from the
  // elbow (HiddenJointCarry: hands while hidden, and near the robot): no frame the clean run stops
  // on may read clear. Without the carry the dropped wrist would be repaired onto the elbow, so the
  // monitor rejects those frames as the paper does.
  Scenario s = load_scenario(scenario_file("fig7-still-robot-touched"));
  const SweptVolume robot = sweep_schedule(s);
  std::optional<std::size_t> first_stop;
  BodyPart part = BodyPart::Torso;
  std::size_t frame = 0;
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
    if (!e.has_frame) return;
    const BodyPart p = label_body_part(e.collision.human_label);
    if (!first_stop && e.verdict == Verdict::Stop && e.reason == VerdictReason::CollisionPredicted && (p == BodyPart::RHand || p == BodyPart::LHand)) {
      first_stop = frame;
      part = p;
    }
    ++frame;
  };
  replay(s, robot, o);
  ASSERT_TRUE(first_stop.has_value());
  ASSERT_TRUE(part == BodyPart::RHand || part == BodyPart::LHand) << body_part_name(part);
  const Joint wrist = part == BodyPart::RHand ? Joint::RWrist : Joint::LWrist;
  const std::vector<FrameOutcome> clean = frame_outcomes(s, robot, wrist);
  ASSERT_GT(*first_stop, 3U);
  const std::size_t from = *first_stop - 3;
  for (std::size_t i = from; i < s.camera.frames.size(); ++i) {
    SkeletonFrame& f = s.camera.frames[i];
    f.observe(wrist, f[wrist].position + Eigen::Vector3d(0.0, 0.0, 1.0));
  }
  const std::vector<FrameOutcome> whole = frame_outcomes(s, robot, wrist);
  s.monitor.plausibility = PlausibilityRule::PerJoint;
  const std::vector<FrameOutcome> per_joint = frame_outcomes(s, robot, wrist);
  s.monitor.carry.hidden_s = 0.0;
  const std::vector<FrameOutcome> uncarried = frame_outcomes(s, robot, wrist);
  ASSERT_EQ(whole.size(), clean.size());
  ASSERT_EQ(per_joint.size(), clean.size());
  ASSERT_EQ(uncarried.size(), clean.size());
  std::size_t clean_stops = 0, per_joint_stops = 0, per_joint_accepted = 0;
  for (std::size_t i = from; i < clean.size(); ++i) {
    EXPECT_FALSE(whole[i].accepted) << "frame " << i;
    EXPECT_FALSE(uncarried[i].accepted) << "frame " << i;
    if (clean[i].verdict != Verdict::Stop) continue;
    ++clean_stops;
    EXPECT_NE(per_joint[i].verdict, Verdict::Clear) << "frame " << i;
    EXPECT_NE(whole[i].verdict, Verdict::Clear) << "frame " << i;
    EXPECT_NE(uncarried[i].verdict, Verdict::Clear) << "frame " << i;
  }
  for (std::size_t i = from; i < clean.size(); ++i) {
    if (!per_joint[i].accepted) continue;
    ++per_joint_accepted;
    EXPECT_EQ(per_joint[i].wrist, JointStatus::Repaired) << "frame " << i;
    EXPECT_EQ(per_joint[i].wrist_from, wrist) << "frame " << i;  // carried, not mapped onto the elbow
    per_joint_stops += per_joint[i].verdict == Verdict::Stop && per_joint[i].reason == VerdictReason::CollisionPredicted ? 1 : 0;
  }
  EXPECT_GT(clean_stops, 0U);
  EXPECT_EQ(per_joint_accepted, clean.size() - from);  // the rule's point: the frames are kept
  EXPECT_GT(per_joint_stops, 0U);                      // and the carried hand is still predicted to touch
}

TEST(Monitor, TwoPeopleAlternatingInOneStreamNeverClear) {
  // Issue 16: one camera's frames alternating between two people read `clear` on 58 of 116
  // frames of a true contact. Person A is the fig7 run (touches the still robot); person B the
  // same motion moved 1.5 m away from the robot's base, which alone reads clear throughout. Interleaved,
  // half a camera period apart, under one id and under ids 0/1: no frame may read clear.
  const Scenario s = load_scenario(scenario_file("fig7-still-robot-touched"));
  const SweptVolume robot = sweep_schedule(s);
  // Away from the robot's base, horizontally.
  Eigen::Vector3d from_base = s.camera.frames.front()[Joint::Neck].position - s.robot.T_world_base.translation();
  from_base.z() = 0.0;
  const Eigen::Isometry3d away(Eigen::Translation3d(1.5 * from_base.normalized()));
  Scenario b_alone = s;
  for (SkeletonFrame& f : b_alone.camera.frames) f.transform(away);
  const auto b_verdicts = frame_verdicts(b_alone, robot);
  ASSERT_EQ(std::count_if(b_verdicts.begin(), b_verdicts.end(), [](const auto& v) { return v.second == VerdictReason::CollisionPredicted; }), 0)
      << "person B alone: no contact predicted";
  ASSERT_EQ(b_verdicts.back().first, Verdict::Clear) << "person B alone ends clear";
  const double half_period = 0.5 / s.camera_rate_hz;
  for (const std::uint32_t b_id : {0U, 1U}) {
    Scenario mixed = s;
    mixed.camera.frames.clear();
    for (std::size_t i = 0; i < s.camera.frames.size(); ++i) {
      mixed.camera.frames.push_back(s.camera.frames[i]);
      SkeletonFrame b = b_alone.camera.frames[i];
      b.timestamp += half_period;
      b.person_id = b_id;
      mixed.camera.frames.push_back(b);
    }
    mixed.camera_rate_hz = 2.0 * s.camera_rate_hz;
    std::size_t clear = 0, not_one_body = 0, frames = 0;
    ReplayOptions o;
    o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
      if (!e.has_frame || e.sequence == 0) return;  // the very first frame has nothing to be compared with
      ++frames;
      clear += e.verdict == Verdict::Clear ? 1 : 0;
      not_one_body += e.reason == VerdictReason::NotOneBody ? 1 : 0;
    };
    (void)replay(mixed, robot, o);
    EXPECT_EQ(clear, 0U) << "person B's id " << b_id;
    EXPECT_GT(not_one_body, frames / 2) << "person B's id " << b_id;
  }
}

// Five clear frames of the walk past the far robot, then frame `i` of the walk at time t as
// another person would be: the same motion 2 m away.
// (The first is `stop`: the robot starts stopped; settings without_hysteresis.)
void walk_clear_five_frames(Monitor& m) {
  ASSERT_EQ(m.process(walk_frame(0, 0.967)).verdict, Verdict::Stop);
  for (std::size_t i = 0; i < 5; ++i) ASSERT_EQ(m.process(walk_frame(4 * i + 4, 1.0 + 0.033 * static_cast<double>(i))).verdict, Verdict::Clear);
}
SkeletonFrame walk_frame_elsewhere(std::size_t i, double t) {
  SkeletonFrame f = walk_frame(i, t);
  f.transform(Eigen::Isometry3d(Eigen::Translation3d(2.0, 0.0, 0.0)));
  return f;
}

TEST(Monitor, ANewBodyCannotClearUntilItsSecondFrame) {
  // One identity swap in a clear walk: the swapped frame and the one after it stop (its velocity
  // is unknown), the next clears again.
  StillRobot r;
  Monitor m(without_hysteresis(), r.robot);
  walk_clear_five_frames(m);
  const MonitorEvent& jumped = m.process(walk_frame_elsewhere(20, 1.165));
  EXPECT_EQ(jumped.verdict, Verdict::Stop);
  EXPECT_EQ(jumped.reason, VerdictReason::NotOneBody);
  EXPECT_FALSE(jumped.continuity.same_body);
  EXPECT_NEAR(jumped.continuity.jump_m, 2.0, 0.2);  // the walk moves a few cm in a frame; the swap 2 m
  EXPECT_EQ(m.process(walk_frame_elsewhere(24, 1.198)).reason, VerdictReason::NotOneBody);
  EXPECT_EQ(m.process(walk_frame_elsewhere(28, 1.231)).verdict, Verdict::Clear);
}

TEST(Monitor, ASwapWhoseFrameIsThenRejectedStillCannotClear) {
  // The swapped frame loses both hips (the carry that covered them is the last body's, and is
  // forgotten): whatever repair makes of it, neither it nor the next frame of the new body reads
  // clear, and the held verdict is never the last body's `clear`.
  StillRobot r;
  Monitor m(without_hysteresis(), r.robot);
  walk_clear_five_frames(m);
  SkeletonFrame swapped = walk_frame_elsewhere(20, 1.165);
  swapped.clear(Joint::RHip);
  swapped.clear(Joint::LHip);
  EXPECT_EQ(m.process(swapped).verdict, Verdict::Stop);
  EXPECT_EQ(m.process(walk_frame_elsewhere(24, 1.198)).verdict, Verdict::Stop);
}

TEST(Monitor, AFrameAfterASilentGapCannotClearAlone) {
  // No tick came between (a library caller that only calls process()): the first frame after 5 s
  // of nothing is judged as after a `no data` stop.
  StillRobot r;
  Monitor m(without_hysteresis(), r.robot);
  ASSERT_EQ(m.process(walk_frame(0, 0.967)).verdict, Verdict::Stop);  // the robot starts stopped
  ASSERT_EQ(m.process(walk_frame(0, 1.0)).verdict, Verdict::Clear);
  ASSERT_EQ(m.process(walk_frame(4, 1.033)).verdict, Verdict::Clear);
  const MonitorEvent& after = m.process(walk_frame(8, 6.0));
  EXPECT_EQ(after.verdict, Verdict::Stop);
  EXPECT_EQ(after.reason, VerdictReason::NoData);
  EXPECT_EQ(m.process(walk_frame(12, 6.033)).verdict, Verdict::Clear);
}

TEST(Monitor, AStopIsHeldForResumeAfterThenTheSpeedRampsUp) {
  // Default hysteresis (resume_after 0.3 s, ramp 2 per second). A blind stretch stops the robot;
  // once frames are accepted again, the robot stays stopped until 0.3 s have passed since the last
  // frame that asked for a stop, then its speed rises by 2 × the time between frames, frame by frame.
  StillRobot r;
  const MonitorSettings settings;
  Monitor m(settings, r.robot);
  double t = 1.0;
  std::size_t k = 0;  // the walk's frames in order, every 4th (30 Hz)
  for (; k < 30; ++k, t += 0.033) (void)m.process(walk_frame(4 * k, t));
  ASSERT_EQ(m.last_event().verdict, Verdict::Clear);  // 1 s of frames: ramped up to full speed
  ASSERT_EQ(m.tick(t + 0.2).reason, VerdictReason::NoData);
  t += 0.5;
  const MonitorEvent& first = m.process(walk_frame(4 * k++, t));  // cannot clear alone: a stop demand
  ASSERT_EQ(first.reason, VerdictReason::NoData);
  const double last_stop = t;
  double previous_scale = 0.0;
  double previous_t = t;
  bool ramped = false;
  for (std::size_t i = 1; i < 40; ++i, ++k) {
    t += 0.033;
    const MonitorEvent& e = m.process(walk_frame(4 * k, t));
    if (t - last_stop < settings.reaction.resume_after_s) {
      EXPECT_EQ(e.verdict, Verdict::Stop) << t - last_stop;
      EXPECT_EQ(e.reason, VerdictReason::Resuming);
    } else {
      const double expected = std::min(1.0, previous_scale + settings.reaction.speed_ramp_up_per_s * (t - previous_t));
      EXPECT_NEAR(e.speed_scale, expected, 1e-9) << t - last_stop;
      EXPECT_EQ(e.verdict, expected < 1.0 ? Verdict::Slow : Verdict::Clear);
      ramped = ramped || e.verdict == Verdict::Slow;
    }
    previous_scale = e.speed_scale;
    previous_t = t;
  }
  EXPECT_TRUE(ramped);
  EXPECT_EQ(m.last_event().verdict, Verdict::Clear);
}

TEST(Monitor, ALostRobotStateStopsUntilAStateArrivesAndNoDataTakesPrecedence) {
  // A clear stream; the live cell reports the robot's state lost: every verdict is stop with
  // `no robot state`, for frames and ticks, until observe_robot(); then the frames clear again
  // (no hysteresis here). Ticks past the stale timeout say `no data` even while the state is lost.
  StillRobot r;
  Monitor m(without_hysteresis(), r.robot);
  ASSERT_EQ(m.process(walk_frame(0, 0.967)).verdict, Verdict::Stop);  // the robot starts stopped
  ASSERT_EQ(m.process(walk_frame(0, 1.0)).verdict, Verdict::Clear);
  m.lose_robot_state();
  for (const MonitorEvent* e : {&m.process(walk_frame(4, 1.033)), &m.tick(1.05)}) {
    EXPECT_EQ(e->verdict, Verdict::Stop);
    EXPECT_EQ(e->reason, VerdictReason::NoRobotState);
    EXPECT_EQ(e->speed_scale, 0.0);
  }
  EXPECT_EQ(m.process(walk_frame(8, 1.066)).reason, VerdictReason::NoRobotState);
  EXPECT_EQ(m.tick(1.066 + 2.0 * m.settings().stale_timeout_s).reason, VerdictReason::NoData);
  m.observe_robot(RobotState{1.5, JointVector::Zero(), JointVector::Zero()});
  (void)m.process(walk_frame(12, 1.5));  // the first frame after `no data` cannot clear alone
  const MonitorEvent& back = m.process(walk_frame(16, 1.533));
  EXPECT_EQ(back.verdict, Verdict::Clear);
  EXPECT_EQ(back.reason, VerdictReason::NoCollision);
}

TEST(Monitor, TimeGoingBackwardsIsDropped) {
  StillRobot r;
  Monitor m(MonitorSettings{}, r.robot);
  m.process(walk_frame(0, 2.0));
  const MonitorEvent& e = m.process(walk_frame(4, 1.9));
  EXPECT_EQ(e.reason, VerdictReason::TimeNotIncreasing);
  EXPECT_FALSE(e.frame_accepted);
  SkeletonFrame nan = walk_frame(4, std::nan(""));
  EXPECT_EQ(m.process(nan).reason, VerdictReason::TimeNotIncreasing);
}

TEST(Monitor, PredictionModesCoverTheirWindows) {
  StillRobot r;
  for (PredictionMode mode : {PredictionMode::Paper, PredictionMode::None, PredictionMode::ConstantVelocity}) {
    MonitorSettings settings;
    settings.prediction.mode = mode;
    Monitor m(settings, r.robot);
    m.process(walk_frame(0, 1.0));
    const MonitorEvent& e = m.process(walk_frame(4, 1.033));
    ASSERT_TRUE(e.frame_accepted);
    if (mode == PredictionMode::None) {
      EXPECT_DOUBLE_EQ(e.window_begin_s, 1.0);
      EXPECT_DOUBLE_EQ(e.window_end_s, 1.033);
    } else {
      EXPECT_DOUBLE_EQ(e.window_begin_s, 1.033);
      EXPECT_DOUBLE_EQ(e.window_end_s, 1.533);
    }
    SweptVolume full(settings.grid_spacing_m);
    ASSERT_EQ(m.full_human_sweep(full), SweepStatus::Ok);
    EXPECT_NEAR(full.t_min(), e.window_begin_s, 1e-12);
    EXPECT_NEAR(full.t_max(), e.window_end_s, 1e-12);
  }
}

// A still UR5 2 m beside the walk's start (its neck's y − 2 m), the walker predicted 1 s ahead
// by constant velocity: the walk meets the robot.
struct RobotBesideTheWalk {
  RobotModel ur = ur5();
  SweptVolume robot{0.01};
  RobotBesideTheWalk() {
    const SkeletonFrame& f0 = test::cmu_walk().frames[0];
    ur.T_world_base =
        Eigen::Translation3d(f0[Joint::Neck].position.x(), f0[Joint::Neck].position.y() - 2.0, 0.4) * Eigen::Isometry3d::Identity();
    RobotTask still;
    still.trajectory.t = {0.0, 100.0};
    still.trajectory.q = {JointVector::Zero(), JointVector::Zero()};
    EXPECT_EQ(sweep_robot_task(RobotCapsules(ur), still, {}, robot), SweepStatus::Ok);
  }
  [[nodiscard]] static MonitorSettings settings() {
    MonitorSettings s;
    s.prediction.mode = PredictionMode::ConstantVelocity;
    s.prediction.shift_s = 1.0;
    return s;
  }
};

TEST(Monitor, GradedVerdictByTimeToContact) {
  // A still robot 2 m beside the walk's start, the walker predicted 1 s ahead. Given the robot's
  // state (at rest: T_s = 0), the robot must stop only when the contact is within T_r = camera
  // period + cycle; a contact predicted later slows it by min((ttc − T_r) / window, k_sep). Without
  // a state, v_r is the stopping profile's reference speed and T_r + 0.53 s decides.
  const RobotBesideTheWalk cell;
  const RobotModel& ur = cell.ur;
  const SweptVolume& robot = cell.robot;
  MonitorSettings settings = cell.settings();
  settings.reaction.resume_after_s = 0.0;  // the law alone: no hold, no ramp
  settings.reaction.speed_ramp_up_per_s = 100.0;
  const double reaction_time = settings.reaction.camera_period_s + settings.reaction.cycle_s;
  for (const bool with_state : {true, false}) {
    const double must_stop_within = reaction_time + (with_state ? 0.0 : 0.53);
    Monitor m(settings, robot, with_state ? &ur : nullptr);
    bool slowed = false, stopped = false;
    for (std::size_t i = 0; i + 4 < test::cmu_walk().frames.size() && !stopped; i += 4) {
      const SkeletonFrame& f = test::cmu_walk().frames[i];
      if (with_state) m.observe_robot(RobotState{f.timestamp, JointVector::Zero(), JointVector::Zero()});
      const MonitorEvent& e = m.process(f);
      if (e.reason != VerdictReason::CollisionPredicted) continue;
      EXPECT_EQ(std::isfinite(e.separation_m), with_state);
      const double by_time = (e.time_to_contact_s - must_stop_within) / settings.prediction.shift_s;
      if (e.verdict == Verdict::Slow) {
        slowed = true;
        EXPECT_GT(e.time_to_contact_s, must_stop_within) << with_state;
        EXPECT_NEAR(e.speed_scale, std::min(by_time, e.demand.scale_by_separation), 1e-9) << with_state;
      }
      if (e.verdict == Verdict::Stop) {
        stopped = true;
        EXPECT_TRUE(by_time <= 0.0 || e.demand.scale_by_separation == 0.0) << with_state;
        EXPECT_EQ(e.speed_scale, 0.0);
      }
    }
    EXPECT_TRUE(stopped) << with_state;
    if (with_state) {
      EXPECT_TRUE(slowed) << "a person walking into a still robot slows it before the stop";
    }
  }
}

TEST(Monitor, AStopHeldFromNoDataIsANoDataStopUntilOnlyPredictedContactsHoldIt) {
  // The walk toward a still robot (as above, the default hysteresis), blind for 0.2 s while its
  // predicted contacts ask for slows: the `no data` stop is held for resume_after_s, and the contacts
  // predicted meanwhile that ask only for a slow keep it held. The event says why the robot is
  // stopped: `no data` while the last stop demand's own hold lasts, `collision predicted` once only
  // the contacts hold it or when a contact asks for the stop itself. Oracle: the times and demands
  // of the events, the rule applied by hand.
  const std::vector<SkeletonFrame>& walk = test::cmu_walk().frames;
  const RobotBesideTheWalk cell;
  const RobotModel& ur = cell.ur;
  const SweptVolume& robot = cell.robot;
  const MonitorSettings settings = cell.settings();
  const auto observe = [&](Monitor& m, double t) { m.observe_robot(RobotState{t, JointVector::Zero(), JointVector::Zero()}); };
  Monitor m(settings, robot, &ur);
  double last_stop_t = -1e9;
  VerdictReason last_stop_reason = VerdictReason::NoData;
  std::size_t held_no_data = 0, held_by_contacts = 0, asked = 0;
  const auto judge = [&](const MonitorEvent& e) {
    const bool contact = e.reason == VerdictReason::CollisionPredicted || (e.frame_accepted && e.collision.collision);
    const bool stop_demand = contact ? !(e.demand.speed_scale > 0.0) : e.verdict == Verdict::Stop && e.reason != VerdictReason::Resuming;
    if (stop_demand) {
      last_stop_t = e.time;
      last_stop_reason = contact ? VerdictReason::CollisionPredicted : e.reason;
    }
    if (!contact || e.verdict != Verdict::Stop) return;
    if (stop_demand) {
      EXPECT_EQ(e.reason, VerdictReason::CollisionPredicted) << e.time;
      ++asked;
    } else if (e.time - last_stop_t < settings.reaction.resume_after_s) {
      EXPECT_EQ(e.reason, last_stop_reason) << e.time;
      held_no_data += last_stop_reason == VerdictReason::NoData ? 1 : 0;
    } else {
      EXPECT_EQ(e.reason, VerdictReason::CollisionPredicted) << e.time;
      ++held_by_contacts;
    }
  };
  // The walker is predicted to meet the robot from its second frame on, asking for slows until
  // 1.1 s; the frames of 0.5-0.7 s are not delivered.
  const std::size_t blind_from = 60, blind_to = 84;
  for (std::size_t i = 0; i < walk.size(); i += 4) {
    if (i >= blind_from && i < blind_to) {
      if (i + 4 >= blind_to) judge(m.tick(walk[i].timestamp));  // past the stale timeout: no data
      continue;
    }
    observe(m, walk[i].timestamp);
    judge(m.process(walk[i]));
  }
  EXPECT_GT(held_no_data, 0U) << "a predicted contact asking for a slow while the no data stop is held";
  EXPECT_GT(held_by_contacts, 0U) << "contacts asking for slows hold the stop past the no data stop's own hold";
  EXPECT_GT(asked, 0U) << "the walker reaches the robot: a contact asks for the stop";
}

TEST(SegmentDistance, AgreesWithDenseSampling) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d p0 = test::draw3(u, rng), p1 = test::draw3(u, rng), q0 = test::draw3(u, rng);
    const Eigen::Vector3d q1 = n % 10 == 0 ? q0 : test::draw3(u, rng);  // some points
    double brute = 1e9;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        brute = std::min(brute, ((p0 + (p1 - p0) * (i / 200.0)) - (q0 + (q1 - q0) * (j / 200.0))).norm());
    const double d = segment_distance(p0, p1, q0, q1);
    EXPECT_LE(d, brute + 1e-12);
    EXPECT_GT(d, brute - 0.02);
  }
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 2, 0}), 1.0, 1e-12);  // T
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {0, 0.5, 0}, {1, 0.5, 0}), 0.5, 1e-12);  // parallel
}

TEST(GroundTruth, ContactOfAStillRobotAndAWalkerStartsWhenTheCapsulesMeet) {
  // The walk passes a still UR5 that stands upright in the path: contact must begin before the
  // walker reaches the robot's base, with the surfaces interpenetrating.
  Recording walk = test::cmu_walk();
  RobotModel ur = ur5();
  const SkeletonFrame& mid = walk.frames[150];
  ur.T_world_base = Eigen::Translation3d(mid[Joint::Neck].position.x(), mid[Joint::Neck].position.y(), 0.0) * Eigen::Isometry3d::Identity();
  const JointVector up = (JointVector() << 0.0, -M_PI / 2, 0.0, -M_PI / 2, 0.0, 0.0).finished();
  RobotTask still;
  still.trajectory.t = {0.0, 10.0};
  still.trajectory.q = {up, up};
  const GroundTruth gt = ground_truth(walk, ur, {still}, walk.frames.front().timestamp, walk.frames.back().timestamp);
  ASSERT_TRUE(gt.collides());
  EXPECT_LT(gt.first_contact(), mid.timestamp);
  EXPECT_LT(gt.min_distance_m, 0.0);
  EXPECT_THROW(ground_truth(walk, ur, {still}, 0, 1, 0.005), std::invalid_argument);
}

}  // namespace
}  // namespace sweepwatch

namespace sweepwatch {
namespace {

// A still person whose right wrist no camera shows, beside a small still obstacle (a 2-voxel cube
// standing for a link) straight ahead of the elbow out of the chest: 0.30 m away (within forearm +
// hand, 0.38 m, of the elbow) it is a contact of the right hand the arm's curves alone cannot
// meet; 0.45 m away (beyond the reach, its lattice's voxel diagonal and the voxel) it is none.
TEST(Monitor, AHiddenHandIsWhereverItsReachAroundTheElbowTakesIt) {
  SkeletonFrame f = walk_frame(0, 1.0);
  f.clear(Joint::RWrist);
  const Eigen::Vector3d elbow = f[Joint::RElbow].position;
  const Eigen::Vector3d forward = torso_frame(f[Joint::Neck].position, f[Joint::RHip].position, f[Joint::LHip].position).u_z();
  for (const double away : {0.30, 0.45}) {
    SweptVolume robot(0.01);
    VoxelKey key = 0;
    ASSERT_TRUE(voxel_of(elbow + away * forward, 0.01, key));
    const Eigen::Vector3i v = unpack_voxel(key);
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy) robot.add_row(v + Eigen::Vector3i(0, dy, dz), 2, OccupancyInterval{0.0, 100.0, 0});
    for (const ReachRule rule : {ReachRule::Off, ReachRule::Arms}) {
      MonitorSettings s = without_hysteresis();
      s.unplaced_reach = rule;
      Monitor m(s, robot);
      (void)m.process(f);
      SkeletonFrame again = f;
      again.timestamp = 1.033;
      const MonitorEvent& e = m.process(again);
      ASSERT_TRUE(e.frame_accepted);
      const bool reached = rule == ReachRule::Arms && away < 0.38;
      EXPECT_EQ(e.collision.collision, reached) << away << " m, " << to_string(rule);
      EXPECT_EQ(e.reach.joints, rule == ReachRule::Arms ? 1U << index(Joint::RWrist) : 0U);
      if (reached) {
        EXPECT_EQ(label_body_part(e.collision.human_label), BodyPart::RHand);
        EXPECT_NEAR(e.collision.time, 1.033, 1e-9);  // the hand may be there now
        EXPECT_EQ(e.verdict, Verdict::Stop);
        // The check-driven sweep's answer is the full sweep's: the ball is in the whole sweep too.
        SweptVolume full(0.01);
        ASSERT_EQ(m.full_human_sweep(full), SweepStatus::Ok);
        EXPECT_NE(full.first(key), SweptVolume::kNone);
      }
    }
  }
}

}  // namespace
}  // namespace sweepwatch
