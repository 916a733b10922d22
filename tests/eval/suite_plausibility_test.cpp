// A suite's `plausibility` (the per-joint form of §3.2, or the paper's whole-frame rule) reaches
// every run's monitor over the scenario's own setting, and a bad value is refused naming the
// suite's file, line and field.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A suite (its line 3: `plausibility_line`) of the one scenario s.yaml, whose monitor section is
// `monitor`, with two placements.
std::filesystem::path suite_of(const test::TempDir& dir, const std::string& plausibility_line, const std::string& monitor) {
  test::write_file(dir / "s.yaml", test::walk_beside_still_ur5("", monitor));
  test::write_file(dir / "suite.yaml", "sweepwatch_suite: 1\nscenarios: [s.yaml]\n" + plausibility_line +
                                           "placements: [[0, 0], [0.1, 0]]\ndither: false\n");
  return dir / "suite.yaml";
}

TEST(SuitePlausibility, TheSuitesRuleIsEveryRunsOverTheScenarios) {
  const test::TempDir dir;
  const Suite joints = load_suite(suite_of(dir, "plausibility: per-joint\n", ""));
  ASSERT_EQ(joints.runs.size(), 2U);
  for (const SuiteRun& r : joints.runs) EXPECT_EQ(load_suite_run(r).monitor.plausibility, PlausibilityRule::PerJoint);
  const Suite frame = load_suite(suite_of(dir, "plausibility: whole-frame\n", "monitor:\n  plausibility: per-joint\n"));
  for (const SuiteRun& r : frame.runs) EXPECT_EQ(load_suite_run(r).monitor.plausibility, PlausibilityRule::WholeFrame);
  // Unset: the scenario's own.
  const Suite own = load_suite(suite_of(dir, "", "monitor:\n  plausibility: per-joint\n"));
  EXPECT_FALSE(own.plausibility.has_value());
  EXPECT_EQ(load_suite_run(own.runs.front()).monitor.plausibility, PlausibilityRule::PerJoint);
}

TEST(SuitePlausibility, AnUnknownRuleIsRefusedWithFileLineAndField) {
  const test::TempDir dir;
  std::string message = "(accepted)";
  try {
    (void)load_suite(suite_of(dir, "plausibility: per-limb\n", ""));
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("suite.yaml:3: plausibility: expected whole-frame or per-joint"), std::string::npos) << message;
}

}  // namespace
}  // namespace sweepwatch
