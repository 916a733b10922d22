// The live path end to end on loopback UDP: `sweepwatch play` → `sweepwatch watch` → `sweepwatch
// listen` as separate processes (tests/live/live_programs.hpp), judged against `sweepwatch run`
// on the same scenario (an independent path: no network, no clocks). Every process is bounded in
// time, every load loop in count and time.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "live_programs.hpp"
#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/net/skeleton_datagram.hpp"
#include "sweepwatch/net/udp_socket.hpp"

namespace sweepwatch {
namespace {

using namespace live_test;

TEST(LiveLoopback, PlayWatchListenGivesTheVerdictsOfRun) {
  LiveRun live(17410);
  expect_the_verdicts_of_run(live);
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

// Malformed datagrams beside a valid stream: every one counted by its reason, the stream's
// verdicts those of `run`. SWEEPWATCH_FLOOD_SECONDS (default 3; the 10 as an opt-in) at
// SWEEPWATCH_FLOOD_RATE per second (default 10000).
TEST(LiveLoopback, AFloodOfMalformedDatagramsIsCountedByReasonAndChangesNoVerdict) {
  const double seconds = std::getenv("SWEEPWATCH_FLOOD_SECONDS") ? std::atof(std::getenv("SWEEPWATCH_FLOOD_SECONDS")) : 3.0;
  const double rate = std::getenv("SWEEPWATCH_FLOOD_RATE") ? std::atof(std::getenv("SWEEPWATCH_FLOOD_RATE")) : 10000.0;
  ASSERT_TRUE(seconds > 0.0 && seconds <= 60.0 && rate > 0.0 && rate <= 100000.0);
  LiveRun live(17450, false);
  Program play({"play", kCollision.string(), "--to", udp(17450)}, live.dir / "play.out", live.dir / "play.err");
  // One valid frame of the stream's own camera and person, sequence 1: once the stream is past
  // it, a reordered datagram.
  SkeletonFrame frame = test::cmu_walk().frames[0];
  frame.timestamp = 1.0;
  const std::string reordered = encode_skeleton_datagram(frame, 1);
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
      {"reordered sequence", reordered}};
  std::vector<std::uint64_t> sent(bad.size(), 0);
  ASSERT_TRUE(play.wait_for("playing"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the stream is past sequence 1
  const UdpSocket flood(UdpEndpoint{0x7F000001, 0});
  const UdpEndpoint to{0x7F000001, 17450};
  const auto start = Clock::now();
  const auto total = static_cast<std::uint64_t>(seconds * rate);
  for (std::uint64_t i = 0; i < total; ++i) {  // bounded in count, paced in time
    std::this_thread::sleep_until(start + std::chrono::duration<double>(static_cast<double>(i) / rate));
    const std::size_t k = i % bad.size();
    if (flood.send_to(bad[k].second, to) == SendStatus::Sent) ++sent[k];
  }
  EXPECT_EQ(play.wait(), 0);
  live.stop_watch();
  // Each counted by its reason; what the kernel dropped for a full buffer (it never reached the
  // socket, so it has no reason) makes up the rest exactly.
  const std::string summary = read_text(live.dir / "watch.out");
  const auto figure = [&](const std::string& label) -> std::uint64_t {
    const std::size_t at = summary.find(label + ": ");
    return at == std::string::npos ? 0 : std::stoull(summary.substr(at + label.size() + 2));
  };
  std::uint64_t sent_total = 0;
  std::uint64_t counted_total = 0;
  for (std::size_t k = 0; k < bad.size(); ++k) {
    const std::uint64_t counted = figure("dropped, " + bad[k].first);
    EXPECT_LE(counted, sent[k]) << bad[k].first;
    EXPECT_GT(counted, 0U) << bad[k].first << "\n" << summary;
    sent_total += sent[k];
    counted_total += counted;
  }
  EXPECT_EQ(counted_total + figure("lost in the kernel (receive buffer full)"), sent_total) << summary;
  EXPECT_EQ(summary.find("dropped, bad field"), std::string::npos) << "a valid frame was refused\n" << summary;
  expect_same_verdicts(live.events(), run_events(kCollision, live.dir.path()));
}

}  // namespace
}  // namespace sweepwatch
