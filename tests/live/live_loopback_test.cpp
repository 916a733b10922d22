// The live path end to end on loopback UDP: `sweepwatch play` → `sweepwatch watch` → `sweepwatch
// listen` as separate processes (tests/live/live_programs.hpp), judged against `sweepwatch run`
// on the same scenario (an independent path: no network, no clocks). Every process is bounded in
// time, every load loop in count and time.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <optional>

#include "live_programs.hpp"
#include "sanitized_scale.hpp"
#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/net/skeleton_datagram.hpp"
#include "sweepwatch/net/udp_socket.hpp"

namespace sweepwatch {
namespace {

using namespace live_test;

// Shut down by SIGTERM and by SIGINT alike: every verdict in the events, the last one listen
// heard watch's own stop, exit 0.
class LiveLoopbackShutdown : public ::testing::TestWithParam<int> {};

TEST_P(LiveLoopbackShutdown, PlayWatchListenGivesTheVerdictsOfRun) {
  LiveRun live(GetParam() == SIGTERM ? 17410 : 17412);
  expect_the_verdicts_of_run(live, {}, GetParam());
}

INSTANTIATE_TEST_SUITE_P(LiveLoopback, LiveLoopbackShutdown, ::testing::Values(SIGTERM, SIGINT),
                         [](const ::testing::TestParamInfo<int>& p) { return p.param == SIGTERM ? "Sigterm" : "Sigint"; });

// The handlers are installed before anything else: SIGTERM while watch is still starting (in its
// robot sweep, before it says "watching") is the same clean shutdown, not the default action:
// watch ends its start-up, publishes only its final stop (whole in the events), prints its
// summary and exits 0.
TEST(LiveLoopback, ASignalDuringStartUpShutsWatchDownCleanly) {
  test::TempDir dir;
  Program watch({"watch", kCell.string(), "--input", udp(17414), "--output", udp(17415), "--events", (dir / "watch.events").string()},
                dir / "watch.out", dir / "watch.err");
  ASSERT_TRUE(watch.started());
  ASSERT_TRUE(wait_until_it_catches(watch.pid(), SIGTERM));
  const bool was_starting = read_text(dir / "watch.err").find("watching") == std::string::npos;
  watch.signal(SIGTERM);
  EXPECT_EQ(watch.wait(), 0) << read_text(dir / "watch.err");
  ASSERT_TRUE(was_starting) << "watch had started before the signal: this run did not test the start-up";
  const std::vector<Json> events = read_events(dir / "watch.events");
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0]["verdict"], "stop");
  EXPECT_EQ(events[0]["reason"], "no data");
  EXPECT_NE(read_text(dir / "watch.out").find("0 frames, 0 robot states"), std::string::npos) << read_text(dir / "watch.out");
}

// The closed loop over the network: the played robot obeys the verdicts (speed scale, stop at
// the stopping profile's deceleration), watch finds it on its schedule from its joints.
TEST(LiveLoopback, ARobotThatFollowsTheVerdictsGivesTheVerdictsOfRunsClosedLoop) {
  LiveRun live(udp(17460), udp(17461), true, udp(17462));
  expect_the_verdicts_of_run(live);
  // It did follow: held back by the stop, it ended short of where its plan would have taken it.
  const std::string played = read_text(live.dir / "play.out");
  const std::string label = "ended at schedule time ";
  const std::size_t at = played.find(label);
  ASSERT_NE(at, std::string::npos) << played;
  const double last_frame = frames_of(live.events()).back()["t"].get<double>();
  EXPECT_LT(std::stod(played.substr(at + label.size())), last_frame - 1.0) << played;
}

// Two cameras fused by the joint estimator: the same verdicts as `run` of the two-camera scenario.
// The speed scale to 1e-3, not 1e-6 (the one-camera cell's): once, with camera 1 half a period
// after camera 0, the estimator's sweep differed from run's by a few voxels and the speed scale by
// 7.1e-4 (docs/DESIGN.md, "Several cameras"); 3.5e-7 with today's quarter period.
TEST(LiveLoopback, TwoCamerasGiveTheVerdictsOfRun) {
  LiveRun live(udp(17470), udp(17471), true, {}, kTwoCameraCell);
  expect_the_verdicts_of_run(live, {kTwoCameras, 299, 299, 1e-3});
  const std::string summary = read_text(live.dir / "watch.out");
  EXPECT_NE(summary.find("camera 0: 150 frames"), std::string::npos) << summary;
  EXPECT_NE(summary.find("camera 1: 149 frames"), std::string::npos) << summary;
}

// One camera's host dies part way: the other keeps the verdicts going and right; then the other
// stops too: `no data` within the stale timeout.
TEST(LiveLoopback, OneOfTwoCamerasFallingSilentDegradesToTheOtherAndBothGiveNoData) {
  LiveRun live(udp(17480), udp(17481), false, {}, kTwoCameraCell);
  const std::string start = start_in(1.0);
  Program first({"play", kTwoCameras.string(), "--to", live.input, "--camera", "0", "--start-at", start}, live.dir / "play0.out",
                live.dir / "play0.err");
  Program second({"play", kTwoCameras.string(), "--to", live.input, "--camera", "1", "--only", "cameras", "--start-at", start},
                 live.dir / "play1.out", live.dir / "play1.err");
  ASSERT_TRUE(second.wait_for("playing"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1800));  // 0.8 s into the scenario, before its first stop
  second.signal(SIGKILL);
  (void)second.wait();
  EXPECT_EQ(first.wait(), 0) << read_text(live.dir / "play0.err");
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  live.stop_watch();
  const Cell cell = load_cell(kTwoCameraCell);
  const std::vector<Json> watched = live.events();
  expect_the_other_camera_keeps_the_verdicts(watched, run_events(kTwoCameras, live.dir.path()), 1, cell, 1e-3);
  expect_no_data_within_the_stale_timeout(watched, cell);
  const std::string summary = read_text(live.dir / "watch.out");
  EXPECT_NE(summary.find("camera 0: 150 frames"), std::string::npos) << summary;
}

// Camera 1's link with 20 ms delay and 5 % loss (tests/live/lossy_relay.cpp: what netem would
// do, which this kernel lacks), camera 0's and the robot's direct. The oracle is `run` of the
// scenario with camera 1's frames arriving 20 ms late (late_camera_scenario), in the same order;
// the lost frames are in run's events and not in watch's. Across hosts over DDS, with every
// Ethernet frame of the link delayed and lost: netns_test.cpp.
TEST(LiveLoopback, ADelayedAndLossyCameraLinkKeepsTheVerdictsRight) {
  LiveRun live(udp(17500), udp(17501), false, {}, kTwoCameraCell);
  Program relay({"--listen", "127.0.0.1:17502", "--to", "127.0.0.1:17500", "--delay", "0.02", "--loss", "0.05", "--seed", "1", "--seconds",
                 "60"},
                live.dir / "relay.out", live.dir / "relay.err", {}, kLossyRelay);
  ASSERT_TRUE(relay.wait_for("relaying"));
  const std::string start = start_in(1.0);
  Program direct({"play", kTwoCameras.string(), "--to", live.input, "--camera", "0", "--start-at", start}, live.dir / "play0.out",
                 live.dir / "play0.err");
  Program lossy({"play", kTwoCameras.string(), "--to", udp(17502), "--camera", "1", "--only", "cameras", "--start-at", start},
                live.dir / "play1.out", live.dir / "play1.err");
  EXPECT_EQ(direct.wait(), 0) << read_text(live.dir / "play0.err");
  EXPECT_EQ(lossy.wait(), 0) << read_text(live.dir / "play1.err");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  relay.signal(SIGTERM);
  EXPECT_EQ(relay.wait(), 0);
  live.stop_watch();
  // Every datagram of camera 1 went through the relay; the ones it dropped never reached watch.
  const std::string relayed = read_text(live.dir / "relay.out");
  const std::string summary = read_text(live.dir / "watch.out");
  const std::uint64_t dropped = figure_after(relayed, "dropped ");
  const std::uint64_t forwarded = figure_after(relayed, "forwarded ");
  EXPECT_EQ(figure_after(relayed, "received "), 149U) << relayed;
  EXPECT_GT(dropped, 0U) << relayed;  // 5 % of 149, seeded: some were lost
  EXPECT_EQ(dropped + forwarded, 149U) << relayed;
  EXPECT_EQ(figure_after(summary, "camera 1: "), forwarded) << summary;
  EXPECT_EQ(figure_after(summary, "camera 0: "), 150U) << summary;
  RecordProperty("relay_dropped", std::to_string(dropped));
  expect_right_through_a_lossy_link(live.events(), run_events(late_camera_scenario(live.dir.path()), live.dir.path()));
}

// Several people (issue 13): the two walkers of scenarios/people, each skeleton of a camera frame
// its own datagram under its track id, watched by one PeopleMonitor as run's.
TEST(LiveLoopback, SeveralPeopleGiveTheCellVerdictsOfRun) {
  LiveRun live(udp(17520), udp(17521), true, {}, kTwoWalkersCell);
  expect_the_cell_verdicts_of_run(live, kTwoWalkers, 142, 71);
}

TEST(LiveLoopback, SeveralPeopleWithARobotThatFollowsGiveTheCellVerdictsOfRunsClosedLoop) {
  LiveRun live(udp(17525), udp(17526), true, udp(17527), kTwoWalkersCell);
  expect_the_cell_verdicts_of_run(live, kTwoWalkers, 142, 71);
}

// The worker of task 3, hit by the arm, and someone walking past 3 m out who leaves the cameras'
// view half way (gone beyond monitor.leave_distance 2 m, so no longer expected): the cell's
// verdict is the worker's stop for the predicted contact (the most severe), as run's, and the
// passer's going gives no `no data`.
TEST(LiveLoopback, TheCellStopsForTheWorkerWhileSomeoneElseWalksPastAndLeaves) {
  test::TempDir files;
  const std::filesystem::path scenario = edited_copy(
      kCollision, files / "worker-and-passer.yaml",
      {{"human:\n  source: ../data/mocap/cmu/79_13.bvh\n  placement: {xyz: [-1.03, 0.35, 0.0], yaw_deg: 90}\n  camera_rate: 27\n",
        "humans:\n  - id: worker\n    source: ../data/mocap/cmu/79_13.bvh\n    placement: {xyz: [-1.03, 0.35, 0.0], yaw_deg: 90}\n"
        "  - id: passer\n    source: ../data/mocap/cmu/07_01.bvh\n    placement: {xyz: [3.0, 0.0, 0.0], yaw_deg: 0}\n"
        "tracking:\n  camera_rate: 27\n"},
       {"monitor:\n", "monitor:\n  max_people: 2\n  leave_distance: 2.0\n"}});
  const std::filesystem::path cell =
      edited_copy(kCell, files / "worker-and-passer.cell.yaml", {{"monitor:\n", "monitor:\n  max_people: 2\n  leave_distance: 2.0\n"}});
  LiveRun live(udp(17530), udp(17531), false, {}, cell);
  ASSERT_EQ(live.play(scenario), 0) << read_text(live.dir / "play.err");
  live.stop_watch();
  const std::vector<Json> run = run_events(scenario, live.dir.path());
  const std::vector<Json> watched = live.events();
  expect_same_cell_verdicts(watched, run);
  const std::vector<Json> cells = cell_verdicts_of_frames(watched);
  std::optional<double> first_stop;
  for (const Json& c : cells)
    if (!first_stop && c["verdict"] == "stop" && c["reason"] == "collision predicted") {
      first_stop = c["t"].get<double>();
      EXPECT_EQ(c["people"], 2) << "the passer was watched too";
    }
  ASSERT_TRUE(first_stop.has_value());
  const std::optional<double> run_stop = first_collision_stop(cell_verdicts_of_frames(run));
  ASSERT_TRUE(run_stop.has_value());
  EXPECT_LE(std::abs(*first_stop - *run_stop), 1.0 / 27.0);
  // The passer's frames end well before the worker's; then one person is watched, never blind.
  const std::vector<Json> a = frames_of_person(watched, 0);
  const std::vector<Json> b = frames_of_person(watched, 1);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  const double passer_gone = std::min(a.back()["t"].get<double>(), b.back()["t"].get<double>());
  ASSERT_LT(passer_gone, cells.back()["t"].get<double>() - 1.0);
  bool one_left = false;
  for (const Json& c : cells) {
    if (c["t"].get<double>() <= cells.front()["t"].get<double>() + 0.2) continue;
    EXPECT_NE(c["reason"], "no data") << "at " << c["t"];
    one_left |= c["people"] == 1;
  }
  EXPECT_TRUE(one_left) << "the passer never left";
}

// One of the two walkers hidden from the camera part way (its clip ends at 1.2 s; the other walks
// on): past the stale timeout since it was last seen the cell is blind, `no data`, though frames
// of the other keep coming — as run says of the same scenario.
TEST(LiveLoopback, APersonHiddenPastTheStaleTimeoutGivesNoData) {
  test::TempDir files;
  const std::filesystem::path scenario =
      edited_copy(kTwoWalkers, files / "one-hidden.yaml",
                  {{"placement: {xyz: [2.169, 0.000, 0.0], yaw_deg: 180}", "placement: {xyz: [2.169, 0.000, 0.0], yaw_deg: 180}\n    clip: [0.0, 1.2]"}});
  LiveRun live(udp(17535), udp(17536), false, {}, kTwoWalkersCell);
  ASSERT_EQ(live.play(scenario), 0) << read_text(live.dir / "play.err");
  live.stop_watch();
  const std::vector<Json> watched = live.events();
  const Cell cell = load_cell(kTwoWalkersCell);
  // The hidden one: the person whose frames end first.
  const std::vector<Json> a = frames_of_person(watched, 0);
  const std::vector<Json> b = frames_of_person(watched, 1);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  const double hidden_from = std::min(a.back()["t"].get<double>(), b.back()["t"].get<double>());
  const double seen_until = std::max(a.back()["t"].get<double>(), b.back()["t"].get<double>());
  ASSERT_LT(hidden_from, seen_until - 0.5);
  // run's verdicts but within a period of the stale timeout's end (three periods after the last
  // sighting: the frame there is on the boundary, and watch's clock may be a little ahead).
  const double blind_from = hidden_from + cell.monitor.stale_timeout_s;
  expect_same_cell_verdicts(watched, run_events(scenario, live.dir.path()), blind_from - 1.0 / 27.0, blind_from + 1.0 / 27.0);
  std::size_t blind = 0;
  for (const Json& c : cell_verdicts_of_frames(watched)) {
    const double t = c["t"].get<double>();
    if (t > blind_from + 1e-6) {
      EXPECT_EQ(c["verdict"], "stop") << t;
      EXPECT_EQ(c["reason"], "no data") << t;
      ++blind;
    } else if (t > 0.5) {
      EXPECT_NE(c["reason"], "no data") << t;
    }
  }
  EXPECT_GT(blind, 10U);  // frames of the other came on
}

// Three walkers where the cell watches at most two: `too many people`, every frame, as run says of
// the same scenario with the same max_people.
TEST(LiveLoopback, MorePeopleThanMaxPeopleGiveTooManyPeople) {
  test::TempDir files;
  const std::string third = "  - id: walker-far\n    source: ../../data/mocap/cmu/07_01.bvh\n    placement: {xyz: [3.0, 0.000, 0.0], yaw_deg: 0}\ntracking:";
  const std::filesystem::path scenario =
      edited_copy(kTwoWalkers, files / "three-walkers.yaml", {{"tracking:", third}, {"monitor:\n", "monitor:\n  max_people: 2\n"}});
  const std::filesystem::path cell = edited_copy(kTwoWalkersCell, files / "two-at-most.cell.yaml", {{"max_people: 4", "max_people: 2"}});
  LiveRun live(udp(17545), udp(17546), false, {}, cell);
  ASSERT_EQ(live.play(scenario), 0) << read_text(live.dir / "play.err");
  live.stop_watch();
  const std::vector<Json> watched = live.events();
  expect_same_cell_verdicts(watched, run_events(scenario, live.dir.path()));
  const std::vector<Json> cells = cell_verdicts_of_frames(watched);
  ASSERT_EQ(cells.size(), 71U);
  for (const Json& c : cells) {
    EXPECT_EQ(c["verdict"], "stop") << c["t"];
    EXPECT_EQ(c["reason"], "too many people") << c["t"];
  }
  const std::string summary = read_text(live.dir / "watch.out");
  EXPECT_EQ(figure_after(summary, "expected at the end (at most 2), "), 71U) << summary;  // one body each frame
  EXPECT_NE(summary.find("71 given to nobody"), std::string::npos) << summary;
}

TEST(LiveLoopback, KillingTheSenderGivesNoDataWithinTheStaleTimeout) {
  LiveRun live(17420, false);
  Program play({"play", kClear.string(), "--to", udp(17420)}, live.dir / "play.out", live.dir / "play.err");
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  play.signal(SIGKILL);
  (void)play.wait();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  live.stop_watch();
  expect_no_data_within_the_stale_timeout(live.events(), load_cell(kCell));
}

TEST(LiveLoopback, StoppingTheJointStatesGivesNoRobotState) {
  const Cell cell = load_cell(kCell);
  LiveRun live(17430, false);
  constexpr double kRobotUntil = 2.0;
  ASSERT_EQ(live.play(kClear, {"--robot-until", "2.0"}), 0);
  live.stop_watch();
  const std::vector<Json> frames = frames_of(live.events());
  ASSERT_FALSE(frames.empty());
  std::size_t said = 0;
  for (const Json& e : frames) {
    const double t = e["t"].get<double>();
    // Frames keep coming: past the robot-state timeout (and a frame's spacing) every one is a stop,
    // `no robot state` (or `no data`, which takes precedence, should a loaded machine hold a frame
    // back for longer than the stale timeout).
    if (t > kRobotUntil + cell.robot_state_timeout_s + 1.0 / 27.0) {
      EXPECT_EQ(e["verdict"], "stop") << t;
      EXPECT_TRUE(e["reason"] == "no robot state" || e["reason"] == "no data") << t << ": " << e["reason"];
      said += e["reason"] == "no robot state" ? 1 : 0;
    } else if (t > 1.0 && t < kRobotUntil) {
      EXPECT_NE(e["reason"], "no robot state") << t;  // while the states came
    }
  }
  EXPECT_GT(said, 0U);
}

TEST(LiveLoopback, ListenReportsStopByItselfWhenWatchDies) {
  LiveRun live(17440);
  expect_listen_stops_when_watch_dies(live);
}

// The valid stream beside the flood, long enough to outlast it: the collision scenario with its
// person (CMU 79_13) at 0.4 of the recorded speed — the BVH's Frame Time × 2.5, 13.9 s instead
// of 5.5 s; the robot holds its last pose after its 6 s task as before — and its cell, the
// bundled one with the schedule kept to 15 s. Its camera at 10 Hz (139 frames) and the stale and
// robot-state timeouts 0.5 s, in the cell and the scenario alike: on this crowded two-core machine
// (load 10 to 11) frames reached watch up to 193 ms after their stamps, dropped as late at 27 Hz's
// three periods (111 ms) and five (185 ms, the most a cell allows at 27 Hz) — the machine's delay,
// not the flood's doing (no datagram was lost), and the flood is what is under test. Written
// into `dir`, every data path absolute. The oracle is `run` of this very scenario.
struct FloodStream {
  std::filesystem::path scenario;
  std::filesystem::path cell;
};
FloodStream slowed_collision_stream(const test::TempDir& dir) {
  const auto replace_once = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::string monitor = "monitor:\n  grid: 0.01\n";
  const std::string patient_monitor = "monitor:\n  stale_timeout: 0.5\n  grid: 0.01\n";
  const std::filesystem::path bvh = dir / "79_13-at-0.4.bvh";
  std::ofstream(bvh) << replace_once(read_text(kRepo / "data/mocap/cmu/79_13.bvh"), "Frame Time: .0083333", "Frame Time: .02083325");
  std::string scenario = replace_once(read_text(kCollision), "../data/mocap/cmu/79_13.bvh", bvh.string());
  scenario = replace_once(with_absolute_data_paths(scenario, "../data/"), monitor, patient_monitor);
  scenario = replace_once(scenario, "camera_rate: 27\n", "camera_rate: 10\n");
  std::string cell = replace_once(with_absolute_data_paths(read_text(kCell), "../../data/"), "schedule_end: 10.0", "schedule_end: 15.0");
  cell = replace_once(replace_once(cell, monitor, patient_monitor), "robot_state_timeout: 0.1\n", "robot_state_timeout: 0.5\n");
  cell = replace_once(cell, "rate: 27\n", "rate: 10\n");
  FloodStream s{dir / "slowed-collision.yaml", dir / "slowed-collision.cell.yaml"};
  std::ofstream(s.scenario) << scenario;
  std::ofstream(s.cell) << cell;
  return s;
}

// Memory flat under the flood: from the warm-up on (the flood's third second, the stream's
// fourth: the valid stream alone grows watch's memory once, by 296 kB about 2 s in, as its
// monitor's buffers reach their working size, and not after) watch's resident anonymous memory
// (RssAnon: where a leak lands) and its peak resident set (VmHWM: which also sees a growth freed
// again between two samples) grow by less than this. A leak of one allocation per datagram breaks
// it: glibc's smallest chunk is 32 bytes, and the test makes sure watch counted at least 32,768
// datagrams after the warm-up (of the 70,000 sent), which would leak at least 1,024 kB, twice the
// bound.
constexpr std::uint64_t kFloodMemoryBound_kB = 512;
constexpr std::size_t kWarmUpSecond = 3;
constexpr std::uint64_t kSmallestLeak_B = 32;  // glibc malloc's smallest chunk on 64 bits (malloc(1) takes 32)

// The flood: 10,000 malformed datagrams per second for 10 s beside a valid stream, every
// one counted by its reason, the stream's verdicts those of `run`, watch's memory flat.
TEST(LiveLoopback, AFloodOfMalformedDatagramsIsCountedByReasonAndChangesNoVerdict) {
  constexpr double kSeconds = 10.0;
  constexpr std::uint64_t kPerSecond = 10000;
  constexpr std::uint64_t kTotal = static_cast<std::uint64_t>(kSeconds) * kPerSecond;
  constexpr std::uint64_t kBurst = 10;
  const test::TempDir files;
  const FloodStream stream = slowed_collision_stream(files);
  LiveRun live(udp(17450), udp(17451), false, {}, stream.cell);
  const UdpSocket flood(UdpEndpoint{0x7F000001, 0});
  const UdpEndpoint to{0x7F000001, 17450};
  // A valid frame of the stream's own camera and person, sequence 1: once the stream is past it,
  // a reordered datagram.
  SkeletonFrame frame = test::cmu_walk().frames[0];
  frame.timestamp = 1.0;
  const std::string reordered = encode_skeleton_datagram(frame, 1);
  // A source of its own (camera 0, person 1) that only ever sends sequence 7: the first, sent
  // before the stream starts, is let through by the sequence gate and dropped as before the
  // schedule's clock (no robot state yet); every copy in the flood repeats its sequence number
  // (were one let through, its stamp, then older than the stale timeout, would drop it as late).
  frame.person_id = 1;
  frame.timestamp = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const std::string repeated = encode_skeleton_datagram(frame, 7);
  ASSERT_EQ(flood.send_to(repeated, to), SendStatus::Sent);
  frame.person_id = 0;
  frame.camera_id = 9;
  const std::string unknown_camera = encode_skeleton_datagram(frame, 1);
  const std::string kNull17 = "null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null";
  const std::vector<std::pair<std::string, std::string>> bad{
      {"bad json", "{\"t\":1.0,\"joints\":["},
      {"wrong joint count", "{\"t\":1.0,\"camera\":0,\"joints\":[" + kNull17 + "],\"seq\":5}"},
      {"not finite", "{\"t\":1.0,\"camera\":0,\"joints\":[[NaN,0,0,1]," + kNull17 + "],\"seq\":5}"},
      {"oversize", std::string(kMaxDatagramBytes + 100, ' ')},
      {"unknown camera", unknown_camera},
      {"nested too deep", "[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]"},
      {"reordered sequence", reordered},
      {"repeated sequence", repeated}};
  std::vector<std::uint64_t> sent(bad.size(), 0);
  Program play({"play", stream.scenario.string(), "--to", udp(17450)}, live.dir / "play.out", live.dir / "play.err");
  ASSERT_TRUE(play.wait_for("playing"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the stream is past sequence 1
  // Bounded in count and in time (twice the flood's length), paced at kPerSecond; watch's memory
  // sampled every second and at the end.
  std::vector<ProcessMemory> memory;
  const auto sample = [&] {
    const std::optional<ProcessMemory> m = process_memory(live.watch->pid());
    if (m) memory.push_back(*m);
  };
  const std::optional<ProcessMemory> before_flood = process_memory(live.watch->pid());
  ASSERT_TRUE(before_flood.has_value());
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration<double>(2.0 * kSeconds);
  std::uint64_t i = 0;
  const double watch_cpu_before_s = process_cpu_seconds(live.watch->pid()).value_or(0.0);
  for (; i < kTotal && Clock::now() < deadline; ++i) {
    if (i > 0 && i % kPerSecond == 0) sample();
    if (i % kBurst == 0)  // kBurst at a time: one wake-up a millisecond, not ten
      std::this_thread::sleep_until(start + std::chrono::duration<double>(static_cast<double>(i) / static_cast<double>(kPerSecond)));
    const std::size_t k = i % bad.size();
    if (flood.send_to(bad[k].second, to) == SendStatus::Sent) ++sent[k];
  }
  const double flood_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // watch reads what is still in its buffer
  sample();
  const double watch_cpu_s = process_cpu_seconds(live.watch->pid()).value_or(0.0) - watch_cpu_before_s;
  const bool stream_outlasted_the_flood = play.running();
  EXPECT_EQ(play.wait(), 0) << read_text(live.dir / "play.err");
  live.stop_watch();
  EXPECT_TRUE(stream_outlasted_the_flood) << "the valid stream ended before the flood did (" << flood_s << " s)";
  ::testing::Test::RecordProperty("flood_datagrams", std::to_string(i));
  ::testing::Test::RecordProperty("flood_seconds", std::to_string(flood_s));
  ::testing::Test::RecordProperty("watch_cpu_seconds_during_the_flood", std::to_string(watch_cpu_s));

  // Each counted by its reason; what the kernel dropped for a full buffer (it never reached the
  // socket, so it has no reason) makes up the rest exactly. The repeated source's first datagram:
  // before the schedule's clock.
  const std::string summary = read_text(live.dir / "watch.out");
  const auto figure = [&](const std::string& label) { return figure_after(summary, label + ": "); };
  EXPECT_EQ(figure("dropped, before the schedule clock"), 1U) << summary;
  std::uint64_t sent_total = 0;
  std::uint64_t counted_total = 0;
  for (std::size_t k = 0; k < bad.size(); ++k) {
    const std::uint64_t counted = figure("dropped, " + bad[k].first);
    EXPECT_LE(counted, sent[k]) << bad[k].first;
    EXPECT_GT(counted, 0U) << bad[k].first << "\n" << summary;
    sent_total += sent[k];
    counted_total += counted;
  }
  const std::uint64_t kernel_drops = figure("lost in the kernel (receive buffer full)");
  EXPECT_EQ(counted_total + kernel_drops, sent_total) << summary;
  EXPECT_EQ(summary.find("dropped, bad field"), std::string::npos) << "a valid frame was refused\n" << summary;
  EXPECT_EQ(summary.find("dropped, late"), std::string::npos) << "a frame of the stream came late\n" << summary;
  ::testing::Test::RecordProperty("kernel_drops", std::to_string(kernel_drops));
  const std::string lag = "clock offset (arrival - stamp), camera 0: ";  // the stream's lag beside the flood
  if (const std::size_t at = summary.find(lag); at != std::string::npos)
    ::testing::Test::RecordProperty("stream_arrival_minus_stamp", summary.substr(at + lag.size(), summary.find('\n', at) - at - lag.size()));
  expect_same_verdicts(live.events(), run_events(stream.scenario, live.dir.path()));

  // Memory flat.
  ASSERT_GT(memory.size(), kWarmUpSecond) << "watch's memory was not sampled past the warm-up";
  const ProcessMemory& warm = memory[kWarmUpSecond - 1];
  std::string anon_kB, peak_kB;
  std::uint64_t anon_growth_kB = 0;
  for (std::size_t k = 0; k < memory.size(); ++k) {
    anon_kB += std::to_string(memory[k].rss_anon_kB) + " ";
    peak_kB += std::to_string(memory[k].peak_rss_kB) + " ";
    if (k >= kWarmUpSecond - 1 && memory[k].rss_anon_kB > warm.rss_anon_kB)
      anon_growth_kB = std::max(anon_growth_kB, memory[k].rss_anon_kB - warm.rss_anon_kB);
  }
  const std::uint64_t peak_growth_kB = memory.back().peak_rss_kB - warm.peak_rss_kB;
  ::testing::Test::RecordProperty("rss_anon_kB_before_the_flood", std::to_string(before_flood->rss_anon_kB));
  ::testing::Test::RecordProperty("rss_anon_kB_each_second", anon_kB);
  ::testing::Test::RecordProperty("vm_hwm_kB_each_second", peak_kB);
  ::testing::Test::RecordProperty("rss_anon_growth_from_warm_up_kB", std::to_string(anon_growth_kB));
  ::testing::Test::RecordProperty("vm_hwm_growth_from_warm_up_kB", std::to_string(peak_growth_kB));
  // Under AddressSanitizer freed memory waits in its quarantine (256 MB by default), so the heap
  // grows by design there; its LeakSanitizer finds a leak instead (scripts/test_sanitized.sh).
  if (!test::kSanitized) {
    EXPECT_LT(anon_growth_kB, kFloodMemoryBound_kB) << "RssAnon, kB, each second: " << anon_kB;
    EXPECT_LT(peak_growth_kB, kFloodMemoryBound_kB) << "VmHWM, kB, each second: " << peak_kB;
  }
  // The bound catches a leak of one allocation per datagram: watch counted enough of them after
  // the warm-up (at least all it counted less all that was sent before).
  const std::uint64_t sent_in_warm_up = kWarmUpSecond * kPerSecond;
  const std::uint64_t counted_after_warm_up = counted_total > sent_in_warm_up ? counted_total - sent_in_warm_up : 0;
  ::testing::Test::RecordProperty("counted_after_warm_up_at_least", std::to_string(counted_after_warm_up));
  EXPECT_GE(counted_after_warm_up * kSmallestLeak_B, 2 * kFloodMemoryBound_kB * 1024) << summary;
}

}  // namespace
}  // namespace sweepwatch
