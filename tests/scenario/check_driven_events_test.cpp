// The check-driven sweep changes no answer (docs/DESIGN.md 6.3): every bundled scenario, every run
// of the evaluation suite and randomised placements of its people near the robot, replayed with
// the full sweep and with the check-driven one, write the same events, byte for byte (verdict,
// reason, speed scale, contact time, body part, link, location; no event carries the colliding
// voxel count, which the open loop's cut at the earliest contact does not keep); the bundled
// scenarios and the placements also in the closed loop (the robot on its schedule clock).
// The full sweep of a solid body costs tens of milliseconds a frame, so ctest runs every bundled
// scenario both ways, every eleventh suite run (a stride that meets every tracker) and four
// placements; SWEEPWATCH_EQUIVALENCE=all runs every one (84 suite runs, 12 placements: about an
// hour on two cores).

#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch {
namespace {

const std::filesystem::path kSource(SWEEPWATCH_SOURCE_DIR);

// Whether a case beyond the bounded set runs (SWEEPWATCH_EQUIVALENCE=all).
bool every_case() {
  const char* all = std::getenv("SWEEPWATCH_EQUIVALENCE");
  return all != nullptr && std::string(all) == "all";
}

struct Replayed {
  std::vector<std::string> events;
  std::size_t contacts = 0;
};

Replayed replay_events(Scenario s, const SweptVolume& robot, bool check_driven, bool closed_loop) {
  s.monitor.check_driven_sweep = check_driven;
  Replayed out;
  ReplayOptions o;
  o.closed_loop = closed_loop;
  o.on_event = [&out](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
    out.events.push_back(format_event(e));
    out.contacts += e.reason == VerdictReason::CollisionPredicted ? 1 : 0;
  };
  (void)replay(s, robot, o);
  return out;
}

// Returns the number of events with a predicted contact (both ways alike). Closed loop, the robot
// follows the verdicts: the two monitors' robots stay alike only while every verdict is.
std::size_t expect_same_events(const Scenario& s, bool closed_loop = false) {
  const SweptVolume robot = sweep_schedule(s);
  const Replayed full = replay_events(s, robot, false, closed_loop);
  const Replayed driven = replay_events(s, robot, true, closed_loop);
  EXPECT_GT(full.events.size(), 0U);
  EXPECT_EQ(driven.events.size(), full.events.size());
  for (std::size_t i = 0; i < std::min(full.events.size(), driven.events.size()); ++i) {
    EXPECT_EQ(driven.events[i], full.events[i]) << s.name << (closed_loop ? " closed loop" : "") << " event " << i;
    if (driven.events[i] != full.events[i]) break;  // one difference tells it; the rest follow from it
  }
  return full.contacts;
}

class CheckDrivenEvents : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckDrivenEvents, BundledScenarioGivesTheFullSweepsEvents) {
  const std::size_t contacts = expect_same_events(load_scenario(kSource / "scenarios" / (GetParam() + ".yaml")));
  if (GetParam().find("collision") != std::string::npos || GetParam().find("touched") != std::string::npos) {
    EXPECT_GT(contacts, 0U);
  }
}

TEST_P(CheckDrivenEvents, BundledScenarioInClosedLoopGivesTheFullSweepsEvents) {
  (void)expect_same_events(load_scenario(kSource / "scenarios" / (GetParam() + ".yaml")), true);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CheckDrivenEvents,
                         ::testing::Values("fig7-still-robot-touched", "task1-mixing-across-clear", "task1-mixing-across-collision",
                                           "task2-hammering-in-front-clear", "task2-hammering-in-front-collision",
                                           "task3-walks-out-of-the-way-clear", "task3-stays-in-the-way-collision"));

const Suite& suite() {
  static const Suite s = load_suite(kSource / "evaluation" / "suite.yaml");
  return s;
}

class CheckDrivenSuiteRun : public ::testing::TestWithParam<std::size_t> {};

TEST_P(CheckDrivenSuiteRun, EvaluationRunGivesTheFullSweepsEvents) {
  ASSERT_EQ(suite().runs.size(), 84U) << "the suite changed: adjust the instantiation below";
  if (GetParam() % 11 != 0 && !every_case()) GTEST_SKIP() << "every eleventh run by default; SWEEPWATCH_EQUIVALENCE=all runs it";
  (void)expect_same_events(load_suite_run(suite().runs[GetParam()]));
}

INSTANTIATE_TEST_SUITE_P(Suite, CheckDrivenSuiteRun, ::testing::Range<std::size_t>(0, 84));

// People moved at random around their scenario's place (up to 35 cm each way, so that many pass
// close to or through the links), through each tracker of the suite with fresh seeds.
class CheckDrivenPlacement : public ::testing::TestWithParam<int> {};

TEST_P(CheckDrivenPlacement, RandomPlacementNearTheRobotGivesTheFullSweepsEvents) {
  if (GetParam() >= 4 && !every_case()) GTEST_SKIP() << "four placements by default; SWEEPWATCH_EQUIVALENCE=all runs it";
  std::mt19937 rng(static_cast<std::uint32_t>(1000 + GetParam()));
  std::uniform_real_distribution<double> offset(-0.35, 0.35);
  std::uniform_int_distribution<std::size_t> pick(0, suite().runs.size() - 1);
  SuiteRun run = suite().runs[pick(rng)];
  run.offset_m = {offset(rng), offset(rng)};
  run.seed = 500 + static_cast<std::uint64_t>(GetParam());
  run.name += "-placement-" + std::to_string(GetParam());
  (void)expect_same_events(load_suite_run(run));
  (void)expect_same_events(load_suite_run(run), true);
}

INSTANTIATE_TEST_SUITE_P(Random, CheckDrivenPlacement, ::testing::Range(0, 12));

}  // namespace
}  // namespace sweepwatch
