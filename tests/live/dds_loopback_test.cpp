// The live path end to end on loopback over DDS (Fast DDS, ROS 2 names): the same processes and
// the same judgements as over UDP (tests/live/live_programs.hpp), each test on a DDS domain of its
// own so that tests running beside it cannot meet its participants.

#include <gtest/gtest.h>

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

TEST(DdsLoopback, ListenReportsStopByItselfWhenWatchDies) {
  LiveRun live("dds:153", "dds:153");
  expect_listen_stops_when_watch_dies(live);
}

}  // namespace
}  // namespace sweepwatch
