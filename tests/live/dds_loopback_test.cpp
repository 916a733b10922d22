// The live path end to end on loopback over DDS (Fast DDS, ROS 2 names): the same processes and
// the same judgements as over UDP (tests/live/live_programs.hpp), each test on a DDS domain of its
// own so that tests running beside it cannot meet its participants.

#include <gtest/gtest.h>

#include <fstream>

#include "live_programs.hpp"

namespace sweepwatch {
namespace {

using namespace live_test;

TEST(DdsLoopback, PlayWatchListenGivesTheVerdictsOfRun) {
  LiveRun live("dds:152", "dds:152");
  expect_the_verdicts_of_run(live);
}

TEST(DdsLoopback, ARobotThatFollowsTheVerdictsGivesTheVerdictsOfRunsClosedLoop) {
  LiveRun live("dds:154", "dds:154", true, "dds:154");
  expect_the_verdicts_of_run(live);
}

TEST(DdsLoopback, SeveralPeopleGiveTheCellVerdictsOfRun) {
  LiveRun live("dds:157", "dds:157", true, {}, kTwoWalkersCell);
  expect_the_cell_verdicts_of_run(live, kTwoWalkers, 142, 71);
}

// The DDS cell with an allow-list that names an address no participant here announces (all are
// on 127.0.0.1): play's frames and joint states are counted `sender not allowed`, none is judged,
// and what watch publishes (listen hears it) is a stop, never clear — though run says clear for
// this scenario.
TEST(DdsLoopback, AWatchThatHearsOnlyRefusedSendersNeverSaysClear) {
  test::TempDir cells;
  std::string text = read_text(kRepo / "scenarios/cells/task3-stays-in-the-way-dds.cell.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("../../data/", (kRepo / "data").string() + "/");
  replace("input: dds:0\noutputs: [dds:0]\n", "input: dds:158\nallow: [127.0.0.2]\noutputs: [dds:158]\n");
  const std::filesystem::path cell = cells / "refusing.cell.yaml";
  std::ofstream(cell) << text;
  LiveRun live("dds:158", "dds:158", true, {}, cell);
  ASSERT_EQ(live.play(kClear), 0) << read_text(live.dir / "play.err");
  live.stop_watch();
  live.stop_listen();
  const std::string summary = read_text(live.dir / "watch.out");
  EXPECT_NE(summary.find(": 0 frames, 0 robot states"), std::string::npos) << summary;
  // Of play's 150 frames and 150 joint states, those a reader's history of 10 did not lose.
  const std::string refused = "dropped, sender not allowed: ";
  const std::size_t at = summary.find(refused);
  ASSERT_NE(at, std::string::npos) << summary;
  const int counted = std::stoi(summary.substr(at + refused.size()));
  EXPECT_GT(counted, 0);
  EXPECT_LE(counted, 300);
  const std::vector<Json> events = live.events();
  ASSERT_FALSE(events.empty());
  for (const Json& e : events) EXPECT_EQ(e["verdict"], "stop") << e.dump();
  const std::string heard = read_text(live.dir / "listen.out");
  EXPECT_NE(heard.find("verdict seq="), std::string::npos) << heard;
  EXPECT_EQ(heard.find(" clear "), std::string::npos) << heard;
  EXPECT_EQ(heard.find(" slow "), std::string::npos) << heard;
}

TEST(DdsLoopback, ListenReportsStopByItselfWhenWatchDies) {
  LiveRun live("dds:153", "dds:153");
  expect_listen_stops_when_watch_dies(live);
}

}  // namespace
}  // namespace sweepwatch
