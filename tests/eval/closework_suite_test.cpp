// The close-work suite (evaluation/closework.yaml, scenarios/closework/): every scenario loads,
// and each description states what its ground truth measures now: the near misses their closest
// approach (a moving link 5-30 cm away), the contact scenarios their first contact (with the
// moving arm) and deepest penetration. One run is evaluated in both loops.
// The suite itself is `sweepwatch eval evaluation/closework.yaml` (about a minute), not run here.

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const std::filesystem::path kSource(SWEEPWATCH_SOURCE_DIR);

TEST(CloseWorkSuite, TheSuiteRunsEveryCloseWorkScenarioAsPlacedWithThreeTrackers) {
  const Suite suite = load_suite(kSource / "evaluation" / "closework.yaml");
  std::set<std::string> in_suite;
  for (const SuiteRun& r : suite.runs) {
    in_suite.insert(std::filesystem::weakly_canonical(r.scenario).string());
    EXPECT_EQ(r.offset_m, Eigen::Vector2d::Zero()) << r.name;  // the closest approach is measured as placed
  }
  std::set<std::string> on_disk;
  for (const auto& e : std::filesystem::directory_iterator(kSource / "scenarios" / "closework"))
    if (e.path().extension() == ".yaml") on_disk.insert(std::filesystem::weakly_canonical(e.path()).string());
  EXPECT_EQ(in_suite, on_disk);
  EXPECT_GE(on_disk.size(), 12U);
  EXPECT_EQ(suite.runs.size(), 3 * on_disk.size());
  EXPECT_FALSE(suite.dither);
}

TEST(CloseWorkSuite, TheEstimatorVariantRunsTheSameRunsWithEachSensorsNoiseToldToTheEstimator) {
  // evaluation/closework-estimator.yaml: the close-work runs one for one, every monitor on the
  // estimator; told 1 mm for the clean frames (its `noise:`), each simulated camera's own sigma
  // (the suite file's noise_scale times the simulator's defaults).
  const Suite cv = load_suite(kSource / "evaluation" / "closework.yaml");
  const Suite est = load_suite(kSource / "evaluation" / "closework-estimator.yaml");
  ASSERT_EQ(est.runs.size(), cv.runs.size());
  const TrackerModel defaults;
  for (std::size_t i = 0; i < est.runs.size(); ++i) {
    EXPECT_EQ(est.runs[i].name, cv.runs[i].name);
    EXPECT_EQ(est.runs[i].scenario.filename(), cv.runs[i].scenario.filename());
    if (est.runs[i].scenario.filename() != "cw01-walk-across-ur5-m1.yaml") continue;  // loading one scenario's runs is enough
    const Scenario s = load_suite_run(est.runs[i]);
    EXPECT_EQ(s.monitor.prediction.mode, PredictionMode::Estimator) << s.name;
    ASSERT_EQ(s.monitor.estimator.cameras.size(), 1U) << s.name;
    const double scale = est.runs[i].tracker.name == "camera-b-noisy" ? 2.0 : 1.0;
    const PerJointClass& sigma = s.monitor.estimator.cameras[0].sigma_m;
    if (est.runs[i].tracker.name == "clean") {
      EXPECT_FALSE(s.tracker.has_value());
      EXPECT_EQ(sigma.torso, 0.001);
      EXPECT_EQ(sigma.limb, 0.001);
      EXPECT_EQ(sigma.extremity, 0.001);
    } else {
      ASSERT_TRUE(s.tracker.has_value()) << s.name;
      EXPECT_DOUBLE_EQ(sigma.torso, scale * defaults.noise_torso_m) << s.name;
      EXPECT_DOUBLE_EQ(sigma.limb, scale * defaults.noise_limb_m) << s.name;
      EXPECT_DOUBLE_EQ(sigma.extremity, scale * defaults.noise_extremity_m) << s.name;
    }
  }
  // A simulated camera's noise is its noise_scale: `noise:` there is refused, naming the field.
  const test::TempDir dir;
  test::write_file(dir / "bad.yaml", "sweepwatch_suite: 1\nscenarios: [" + (kSource / "scenarios" / "fig7-still-robot-touched.yaml").string() +
                                         "]\ntrackers:\n  - {name: a, camera: [2, 2, 2], seeds: [1], noise: {limb: 0.001}}\n");
  try {
    (void)load_suite(dir / "bad.yaml");
    ADD_FAILURE() << "noise of a simulated camera taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trackers[0].noise") << e.what();
    EXPECT_EQ(e.line(), 4U) << e.what();
  }
}

TEST(CloseWorkSuite, TheImmSuitesOfEvaluationMdAreTheirBaseSuitesWithTheImm) {
  // EVALUATION.md's IMM figures come from evaluation/closework-imm.yaml, dither-imm.yaml and
  // dither-imm-060.yaml: the runs and dither tests of closework-estimator.yaml, suite.yaml and
  // dither-approach-060.yaml, every estimator on the IMM (and so every one of them loads).
  const Suite cv = load_suite(kSource / "evaluation" / "closework-estimator.yaml");
  const Suite imm = load_suite(kSource / "evaluation" / "closework-imm.yaml");
  ASSERT_EQ(imm.runs.size(), cv.runs.size());
  for (std::size_t i = 0; i < imm.runs.size(); ++i) {
    EXPECT_EQ(imm.runs[i].name, cv.runs[i].name);
    EXPECT_EQ(imm.runs[i].tracker.prediction, cv.runs[i].tracker.prediction) << imm.runs[i].name;
    EXPECT_EQ(imm.runs[i].tracker.estimator_model, MotionModel::InteractingMultipleModel) << imm.runs[i].name;
    EXPECT_FALSE(cv.runs[i].tracker.estimator_model.has_value()) << cv.runs[i].name;
  }
  EXPECT_FALSE(imm.dither);
  for (const char* file : {"dither-imm.yaml", "dither-imm-060.yaml"}) {
    const Suite d = load_suite(kSource / "evaluation" / file);
    ASSERT_TRUE(d.dither) << file;
    EXPECT_EQ(d.dither_runs, 10U) << file;
    ASSERT_EQ(d.dither_variants.size(), 2U) << file;
    for (const DitherVariant& v : d.dither_variants) {
      EXPECT_EQ(v.prediction, PredictionMode::Estimator) << file << ": " << v.name;
      EXPECT_EQ(v.estimator_model, MotionModel::InteractingMultipleModel) << file << ": " << v.name;
    }
  }
  const Suite at_040 = load_suite(kSource / "evaluation" / "dither-imm.yaml");
  EXPECT_DOUBLE_EQ(at_040.dither_approach_from_m, load_suite(kSource / "evaluation" / "suite.yaml").dither_approach_from_m);
  EXPECT_EQ(at_040.dither_variants[0].cameras, 1U);
  EXPECT_EQ(at_040.dither_variants[1].cameras, 2U);
  const Suite at_060 = load_suite(kSource / "evaluation" / "dither-imm-060.yaml");
  EXPECT_DOUBLE_EQ(at_060.dither_approach_from_m, load_suite(kSource / "evaluation" / "dither-approach-060.yaml").dither_approach_from_m);
  EXPECT_EQ(at_060.dither_variants[0].cameras, 2U);
  EXPECT_EQ(at_060.dither_variants[1].cameras, 3U);
}

TEST(CloseWorkSuite, EveryScenarioLoadsAndStatesTheClosestApproachItsGroundTruthMeasures) {
  const std::regex near_miss(
      R"(closest approach (-?[0-9.]+) m at ([0-9.]+) s, ([a-z_]+) to link ([1-6]), whose surface point there moves at ([0-9.]+) m/s)");
  const std::regex first_contact(R"(first contact at ([0-9.]+) s, ([a-z_]+) to link ([1-6]);)");
  const std::regex deepest(R"(deepest (-?[0-9.]+) m at ([0-9.]+) s, ([a-z_]+) to link ([1-6]))");
  std::set<std::string> models;
  std::size_t near_misses = 0, contacts = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource / "scenarios" / "closework")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(e.path());  // throws, naming file and line, on a broken file
    models.insert(s.robot.name);
    const GroundTruth gt = scenario_ground_truth(s);
    std::smatch m;
    if (s.description.starts_with("Contact:")) {  // the moving arm touches the person
      ++contacts;
      ASSERT_TRUE(std::regex_search(s.description, m, first_contact)) << e.path() << ": " << s.description;
      ASSERT_TRUE(gt.collides()) << e.path();
      EXPECT_NEAR(gt.first_contact(), std::stod(m[1].str()), 1e-3) << e.path();
      EXPECT_EQ(std::string(body_part_name(gt.contacts.front().body_part)), m[2].str()) << e.path();
      EXPECT_EQ(gt.contacts.front().link + 1, std::stoul(m[3].str())) << e.path();
      EXPECT_GE(gt.contacts_moving(), 1U) << e.path();
      ASSERT_TRUE(std::regex_search(s.description, m, deepest)) << e.path() << ": " << s.description;
      EXPECT_NEAR(gt.min_distance_m, std::stod(m[1].str()), 5e-4) << e.path();
      EXPECT_NEAR(gt.min_distance_time_s, std::stod(m[2].str()), 1e-3) << e.path();
      EXPECT_EQ(std::string(body_part_name(gt.closest_part)), m[3].str()) << e.path();
      EXPECT_EQ(gt.closest_link + 1, std::stoul(m[4].str())) << e.path();
      continue;
    }
    ++near_misses;
    ASSERT_TRUE(std::regex_search(s.description, m, near_miss)) << e.path() << ": " << s.description;
    EXPECT_FALSE(gt.collides()) << e.path() << ": " << describe_truth(gt);
    EXPECT_NEAR(gt.min_distance_m, std::stod(m[1].str()), 5e-4) << e.path();
    EXPECT_NEAR(gt.min_distance_time_s, std::stod(m[2].str()), 1e-3) << e.path();
    EXPECT_EQ(std::string(body_part_name(gt.closest_part)), m[3].str()) << e.path();
    EXPECT_EQ(gt.closest_link + 1, std::stoul(m[4].str())) << e.path();
    EXPECT_NEAR(gt.closest_link_speed_mps, std::stod(m[5].str()), 5e-3) << e.path();
    // A near miss of a moving link, 5-30 cm.
    EXPECT_GE(gt.min_distance_m, 0.05 - 5e-4) << e.path();
    EXPECT_LE(gt.min_distance_m, 0.30 + 5e-4) << e.path();
    EXPECT_GT(gt.closest_link_speed_mps, kMovingContactSpeed_mps) << e.path();
  }
  EXPECT_GE(near_misses, 12U);
  EXPECT_GE(contacts, 1U);
  EXPECT_TRUE(models.contains("ur5") && models.contains("ur5e") && models.contains("ur10e"));
}

TEST(CloseWorkSuite, OneRunIsEvaluatedInBothLoops) {
  const Suite suite = load_suite(kSource / "evaluation" / "closework.yaml");
  const auto run = std::find_if(suite.runs.begin(), suite.runs.end(), [](const SuiteRun& r) {
    return r.scenario.filename() == "cw01-walk-across-ur5-m1.yaml" && !r.tracker.model;
  });
  ASSERT_NE(run, suite.runs.end());
  const Scenario s = load_suite_run(*run);
  const SweptVolume robot = sweep_schedule(s);
  const GroundTruth plan = scenario_ground_truth(s);
  RunMetrics open = evaluate_run(s, plan, robot);
  ReplayOptions closed;
  closed.closed_loop = true;
  open.closed_loop = evaluate_run(s, plan, robot, closed).robot;
  EXPECT_EQ(open.frames, s.camera.frames.size());
  EXPECT_FALSE(open.true_contact);
  EXPECT_DOUBLE_EQ(open.min_distance_m, plan.min_distance_m);
  EXPECT_DOUBLE_EQ(open.robot_margin_m, s.robot_margin_m);
  EXPECT_GT(open.closed_loop->productivity, 0.0);
  EXPECT_LE(open.closed_loop->productivity, 1.0);
  // A contact-free run: the missed-contact target does not apply, the other three do.
  const RunTargets t = run_targets(open);
  EXPECT_EQ(t.no_missed_contact, TargetVerdict::NotApplicable);
  EXPECT_NE(t.no_contact_while_moving, TargetVerdict::NotApplicable);
  EXPECT_NE(t.no_stop_when_clear, TargetVerdict::NotApplicable);  // 0.150 m ≥ 0.05 + 0.05
  EXPECT_NE(t.productivity, TargetVerdict::NotApplicable);
}

}  // namespace
}  // namespace sweepwatch
