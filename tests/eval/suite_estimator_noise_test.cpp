// A suite's tracker variants and the joint estimator's measurement noise: a camera the estimator
// is told has no noise (noise_scale: 0, a scenario's noise_* = 0) is refused naming the suite's file,
// line and field (the estimator weighs each measurement by 1/σ²; its constructor's bare refusal
// named none), and a clean-frames `noise:` over a scenario that simulates its own tracker (whose σ
// the estimator is told) is refused instead of silently dropped.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A suite of the one scenario s.yaml in `dir` and the tracker variant `tracker` (its line 4).
std::filesystem::path suite_with(const test::TempDir& dir, const std::string& scenario, const std::string& tracker) {
  test::write_file(dir / "s.yaml", scenario);
  test::write_file(dir / "suite.yaml", "sweepwatch_suite: 1\nscenarios: [s.yaml]\ntrackers:\n" + tracker + "dither: false\n");
  return dir / "suite.yaml";
}

// The refusal's "file:line: field: " from loading the suite and then its first run.
std::string refusal(const std::filesystem::path& suite) {
  try {
    const Suite s = load_suite(suite);
    (void)load_suite_run(s.runs.front());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Functions, not namespace-scope strings: the scenario names a data file (test::data_file, which
// asserts that it exists), and an assertion must run inside a test, not at static initialisation.
std::string estimator_scenario() { return test::walk_beside_still_ur5("", "monitor:\n  prediction: estimator\n"); }
std::string constant_velocity_scenario() { return test::walk_beside_still_ur5("", ""); }

TEST(SuiteEstimatorNoise, NoiseScaleZeroWithTheVariantsEstimatorIsRefusedWhereItIsRead) {
  const test::TempDir dir;
  const std::string m =
      refusal(suite_with(dir, constant_velocity_scenario(), "  - {name: a, prediction: estimator, camera: [2, 2, 2], seeds: [1],\n"
                                                         "     noise_scale: 0}\n"));
  EXPECT_NE(m.find("suite.yaml:5: trackers[0].noise_scale: must be > 0"), std::string::npos) << m;
}

TEST(SuiteEstimatorNoise, NoiseScaleZeroOfOneOfSeveralCamerasIsRefused) {
  const test::TempDir dir;
  const std::string m = refusal(suite_with(dir, constant_velocity_scenario(),
                                           "  - name: two\n    cameras: [{camera: [2, 2, 2]}, {camera: [-2, 1, 2], noise_scale: 0}]\n"
                                           "    seeds: [1]\n"));
  EXPECT_NE(m.find("trackers[0].cameras[1].noise_scale: must be > 0"), std::string::npos) << m;
}

TEST(SuiteEstimatorNoise, NoiseScaleZeroOverAScenarioOnTheEstimatorIsRefusedNamingTheVariant) {
  const test::TempDir dir;
  const std::string m = refusal(suite_with(dir, estimator_scenario(), "  - {name: a, camera: [2, 2, 2], seeds: [1], noise_scale: 0}\n"));
  EXPECT_NE(m.find("suite.yaml:4: trackers[0].noise_scale: "), std::string::npos) << m;
  EXPECT_NE(m.find("1/sigma^2"), std::string::npos) << m;
}

TEST(SuiteEstimatorNoise, NoiseScaleZeroWithoutTheEstimatorStillRuns) {
  // The constant velocity prediction needs no σ: exact frames through the simulator are fine.
  const test::TempDir dir;
  const Suite s = load_suite(suite_with(dir, constant_velocity_scenario(), "  - {name: a, camera: [2, 2, 2], seeds: [1], noise_scale: 0}\n"));
  const Scenario run = load_suite_run(s.runs.front());
  ASSERT_TRUE(run.tracker.has_value());
  EXPECT_EQ(run.tracker->noise_limb_m, 0.0);
}

TEST(SuiteEstimatorNoise, AScenariosNoiselessTrackerPutOnTheEstimatorByTheSuiteIsRefused) {
  const test::TempDir dir;
  const std::string m = refusal(
      suite_with(dir, test::walk_beside_still_ur5("  tracker: {noise_torso: 0}\n", ""), "  - {name: clean-estimator, prediction: estimator}\n"));
  EXPECT_NE(m.find("suite.yaml:4: trackers[0].prediction: "), std::string::npos) << m;
}

TEST(SuiteEstimatorNoise, CleanFramesNoiseOverAScenarioWithItsOwnTrackerIsRefused) {
  // Was: the scenario's tracker σ silently replaced the suite's `noise:`.
  const test::TempDir dir;
  const std::string m =
      refusal(suite_with(dir, test::walk_beside_still_ur5("  tracker: {seed: 3}\n", "monitor:\n  prediction: estimator\n"),
                         "  - {name: told, prediction: estimator,\n     noise: {torso: 0.001, limb: 0.001, extremity: 0.001}}\n"));
  EXPECT_NE(m.find("suite.yaml:5: trackers[0].noise: is the clean frames' noise"), std::string::npos) << m;
}

TEST(SuiteEstimatorNoise, CleanFramesNoiseIsToldToTheEstimatorAndTheVariantsModelIsTaken) {
  const test::TempDir dir;
  const Suite s = load_suite(suite_with(dir, constant_velocity_scenario(),
                                        "  - {name: told, prediction: estimator, estimator_model: imm, noise: {limb: 0.003}}\n"));
  const Scenario run = load_suite_run(s.runs.front());
  EXPECT_EQ(run.monitor.prediction.mode, PredictionMode::Estimator);
  EXPECT_EQ(run.monitor.estimator.model, MotionModel::InteractingMultipleModel);
  ASSERT_EQ(run.monitor.estimator.cameras.size(), 1U);
  EXPECT_EQ(run.monitor.estimator.cameras[0].sigma_m.limb, 0.003);
}

TEST(SuiteEstimatorNoise, ADitherVariantTakesItsEstimatorModel) {
  const test::TempDir dir;
  test::write_file(dir / "s.yaml", constant_velocity_scenario());
  test::write_file(dir / "suite.yaml", "sweepwatch_suite: 1\nscenarios: [s.yaml]\ndither:\n  variants:\n"
                                       "    - {name: cv, prediction: estimator}\n"
                                       "    - {name: imm, cameras: 2, estimator_model: imm}\n");
  const Suite s = load_suite(dir / "suite.yaml");
  ASSERT_EQ(s.dither_variants.size(), 2U);
  EXPECT_FALSE(s.dither_variants[0].estimator_model.has_value());
  ASSERT_TRUE(s.dither_variants[1].estimator_model.has_value());
  EXPECT_EQ(*s.dither_variants[1].estimator_model, MotionModel::InteractingMultipleModel);
}

TEST(SuiteEstimatorNoise, AnUnknownEstimatorModelIsRefused) {
  const test::TempDir dir;
  const std::string m = refusal(suite_with(dir, constant_velocity_scenario(), "  - {name: a, estimator_model: kalman}\n"));
  EXPECT_NE(m.find("suite.yaml:4: trackers[0].estimator_model: expected constant-velocity, constant-acceleration or imm"),
            std::string::npos)
      << m;
}

TEST(SuiteEstimatorNoise, AnEstimatorModelOnARunThatDoesNotUseTheEstimatorIsRefused) {
  // Reported as the IMM while the constant-velocity predictor ran: refused at the variant's line.
  const test::TempDir dir;
  const std::string m = refusal(suite_with(dir, constant_velocity_scenario(), "  - {name: a, estimator_model: imm}\n"));
  EXPECT_NE(m.find("suite.yaml:4: trackers[0].estimator_model: is the joint estimator's motion model"), std::string::npos) << m;
  // With the estimator (the variant's or the scenario's) it is taken.
  EXPECT_EQ(refusal(suite_with(dir, constant_velocity_scenario(), "  - {name: b, prediction: estimator, estimator_model: imm}\n")),
            "(accepted)");
  EXPECT_EQ(refusal(suite_with(dir, estimator_scenario(), "  - {name: c, estimator_model: imm}\n")), "(accepted)");
}

// A suite of the scenarios fine.yaml, then late.yaml (`late`, its last runs), with the variants
// `trackers` from line 4: its refusal as load_suite() gives it (no run computed), or "(loaded)".
std::string load_refusal(const test::TempDir& dir, const std::string& late, const std::string& trackers, const std::string& dither = "false") {
  test::write_file(dir / "fine.yaml", constant_velocity_scenario());
  test::write_file(dir / "late.yaml", late);
  test::write_file(dir / "suite.yaml",
                   "sweepwatch_suite: 1\nscenarios: [fine.yaml, late.yaml]\ntrackers:\n" + trackers + "dither: " + dither + "\n");
  try {
    (void)load_suite(dir / "suite.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(SuiteEstimatorNoise, AVariantBadOnlyOverTheLastScenarioIsRefusedWhenTheSuiteIsLoaded) {
  // Each variant below is fine over fine.yaml (the first runs) and meaningless over late.yaml,
  // whose runs come last: refused by load_suite(), naming the suite's file, line and field, before
  // `sweepwatch eval` computes any run (it refused as the bad run began, after every earlier one).
  const test::TempDir dir;
  // A noiseless camera over a scenario on the estimator.
  std::string m = load_refusal(dir, estimator_scenario(),
                               "  - {name: clean}\n  - {name: exact, camera: [2, 2, 2], seeds: [1], noise_scale: 0}\n");
  EXPECT_NE(m.find("suite.yaml:5: trackers[1].noise_scale: "), std::string::npos) << m;
  EXPECT_NE(m.find("late.yaml has noise 0"), std::string::npos) << m;
  // The clean frames' noise over a scenario that simulates its own tracker.
  m = load_refusal(dir, test::walk_beside_still_ur5("  tracker: {seed: 3}\n", ""),
                   "  - {name: clean}\n  - {name: told, prediction: estimator,\n     noise: {limb: 0.001}}\n");
  EXPECT_NE(m.find("suite.yaml:6: trackers[1].noise: is the clean frames' noise, but "), std::string::npos) << m;
  // An estimator model over a scenario that does not predict with the estimator: the first
  // scenario predicts with it, the last does not.
  test::write_file(dir / "est.yaml", estimator_scenario());
  test::write_file(dir / "cv.yaml", constant_velocity_scenario());
  test::write_file(dir / "order.yaml", "sweepwatch_suite: 1\nscenarios: [est.yaml, cv.yaml]\ntrackers:\n"
                                       "  - {name: clean}\n  - {name: imm, estimator_model: imm}\ndither: false\n");
  try {
    (void)load_suite(dir / "order.yaml");
    ADD_FAILURE() << "an estimator model over cv.yaml taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5U) << e.what();
    EXPECT_EQ(e.field(), "trackers[1].estimator_model") << e.what();
  }
  // Fine over both: loaded.
  EXPECT_EQ(load_refusal(dir, constant_velocity_scenario(), "  - {name: clean}\n  - {name: a, camera: [2, 2, 2], seeds: [1]}\n"),
            "(loaded)");
}

TEST(SuiteEstimatorNoise, ADitherVariantsEstimatorModelWithoutTheEstimatorIsRefusedAtItsLine) {
  // The dither test runs over the first scenario (constant velocity here): a one-camera variant's
  // model would be unused and the band reported as the IMM's.
  const test::TempDir dir;
  const std::string m = load_refusal(dir, constant_velocity_scenario(), "  - {name: clean}\n",
                                     "\n  variants:\n    - {name: one}\n    - {name: imm, estimator_model: imm}");
  EXPECT_NE(m.find("suite.yaml:8: dither.variants[1].estimator_model: is the joint estimator's motion model"), std::string::npos) << m;
  EXPECT_EQ(load_refusal(dir, constant_velocity_scenario(), "  - {name: clean}\n",
                         "\n  variants:\n    - {name: imm, prediction: estimator, estimator_model: imm}"),
            "(loaded)");
}

TEST(SuiteEstimatorNoise, AOneCameraVariantReplacesTheScenariosCameras) {
  // The scenario's two cameras would win over the variant's one tracker (the cameras are simulated
  // when there are any): the variant's camera is the run's only one.
  const test::TempDir dir;
  const std::string two_cameras = test::walk_beside_still_ur5("  cameras:\n    - {}\n    - {}\n", "monitor:\n  prediction: estimator\n");
  const Suite s = load_suite(suite_with(dir, two_cameras, "  - {name: one, camera: [2, 2, 2], seeds: [5]}\n"));
  ASSERT_EQ(s.runs.size(), 1U);
  const Scenario run = load_suite_run(s.runs.front());
  EXPECT_TRUE(run.cameras.empty());
  ASSERT_TRUE(run.tracker.has_value());
  EXPECT_EQ(run.tracker->seed, 5U);
}

}  // namespace
}  // namespace sweepwatch
