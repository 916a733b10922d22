#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A scenario over `source`, placed off the origin and turned, clipped and started late; the
// robot holds still far away, so the tracker sees the person unoccluded.
std::string scenario_text(const std::string& source, const std::string& extra = "") {
  return "sweepwatch_scenario: 1\nhuman:\n  source: " + source +
         "\n  placement: {xyz: [0.7, -0.4, 0.1], yaw_deg: 130}\n  clip: [1.0, 3.0]\n  start_time: 5.0\n  camera_rate: 30\n" + extra +
         "robot:\n  model: ur5\n  base: {xyz: [0.3, 0.6, 0.8], yaw_deg: 0}\n  tasks:\n    - hold: [0, -1.2, 1.0, 0, 0, 0]\n      duration: 20\n";
}

TEST(GroundTruthModel, ABvhScenarioHasEveryBonePlacedClippedAndTimedAsItsPoints) {
  test::TempDir dir;
  test::write_file(dir / "s.yaml", scenario_text(test::data_file("mocap/cmu/79_13.bvh").string()));
  Scenario s = load_scenario(dir / "s.yaml");
  const HierarchyMotion& h = s.human_hierarchy;
  ASSERT_EQ(h.frame_count(), s.human.frames.size());
  EXPECT_EQ(scenario_truth_model(s), TruthBodyModel::WholeBody);
  // CMU names (data/mocap/cmu/SOURCE.md): the wrists are LeftHand / RightHand, the elbows
  // LeftForeArm / RightForeArm, the ankles LeftFoot / RightFoot.
  const std::pair<Joint, std::string> both[] = {{Joint::LWrist, "LeftHand"},  {Joint::RWrist, "RightHand"}, {Joint::LElbow, "LeftForeArm"},
                                                {Joint::RAnkle, "RightFoot"}, {Joint::Neck, "Neck1"}};
  const auto agree = [&](const Scenario& sc) {
    for (const auto& [joint, name] : both) {
      std::size_t p = 0;
      while (p < sc.human_hierarchy.point_count() && sc.human_hierarchy.names[p] != name) ++p;
      ASSERT_LT(p, sc.human_hierarchy.point_count()) << name;
      for (std::size_t f = 0; f < sc.human.frames.size(); ++f) {
        ASSERT_EQ(sc.human_hierarchy.timestamps[f], sc.human.frames[f].timestamp);
        ASSERT_TRUE(sc.human_hierarchy.frame(f)[p].isApprox(sc.human.frames[f][joint].position, 1e-12)) << name << " frame " << f;
      }
    }
  };
  agree(s);
  // The clip starts at start_time: its first frame is the first at or after it (120 Hz).
  EXPECT_GE(s.human.frames.front().timestamp, 5.0 - 1e-9);
  EXPECT_LT(s.human.frames.front().timestamp, 5.0 + 1.0 / 120.0);
  place_human(s, Eigen::Translation3d(0.1, 0.25, 0.0) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  agree(s);
}

TEST(GroundTruthModel, TheWholeBodyIsTheUnionOfEveryBoneAndTheEighteenPoints) {
  // The bundled fig7 contact (a hand raised into the still robot): the scenario's truth measures
  // the union, so its closest approach and first contact are the smaller of the two models' own.
  const Scenario s = load_scenario(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios/fig7-still-robot-touched.yaml");
  const GroundTruth bones = whole_body_ground_truth(s.human_hierarchy, s.robot, s.schedule, s.t_begin, s.t_end);
  const GroundTruth points = ground_truth(s.human, s.robot, s.schedule, s.t_begin, s.t_end);
  const GroundTruth both = scenario_ground_truth(s);
  ASSERT_TRUE(bones.collides() && points.collides());
  EXPECT_DOUBLE_EQ(both.min_distance_m, std::min(bones.min_distance_m, points.min_distance_m));
  EXPECT_DOUBLE_EQ(both.first_contact(), std::min(bones.first_contact(), points.first_contact()));
  EXPECT_EQ(both.body_model, TruthBodyModel::WholeBody);
  EXPECT_EQ(both.capsules, bones.capsules + points.capsules);
}

TEST(GroundTruthModel, TheTrackerDoesNotChangeTheTruth) {
  // The truth measures the true motion (Scenario::human and its hierarchy), never what the
  // simulated tracker reports.
  test::TempDir dir;
  const std::string source = test::data_file("mocap/cmu/62_08.bvh").string();
  test::write_file(dir / "clean.yaml", scenario_text(source));
  test::write_file(dir / "tracked.yaml", scenario_text(source, "  tracker: {camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0], seed: 3}\n"));
  const Scenario clean = load_scenario(dir / "clean.yaml");
  const Scenario tracked = load_scenario(dir / "tracked.yaml");
  ASSERT_TRUE(tracked.tracker.has_value());
  const GroundTruth a = scenario_ground_truth(clean);
  const GroundTruth b = scenario_ground_truth(tracked);
  EXPECT_EQ(a.body_model, TruthBodyModel::WholeBody);
  EXPECT_EQ(b.body_model, TruthBodyModel::WholeBody);
  EXPECT_EQ(a.min_distance_m, b.min_distance_m);
  EXPECT_EQ(a.min_distance_time_s, b.min_distance_time_s);
  EXPECT_EQ(a.contacts.size(), b.contacts.size());
}

TEST(GroundTruthModel, ASourceWithOnlyTheEighteenPointsKeepsThePointModel) {
  test::TempDir dir;
  write_recording_jsonl(test::cmu_walk(), dir / "walk.jsonl");
  test::write_file(dir / "s.yaml", scenario_text((dir / "walk.jsonl").string()));
  const Scenario s = load_scenario(dir / "s.yaml");
  EXPECT_EQ(s.human_hierarchy.frame_count(), 0U);
  EXPECT_EQ(scenario_truth_model(s), TruthBodyModel::Points18);
  const GroundTruth gt = scenario_ground_truth(s);
  EXPECT_EQ(gt.body_model, TruthBodyModel::Points18);
  EXPECT_EQ(gt.capsules, 19U);
}

TEST(GroundTruthModel, TheReportNamesTheModelOfEveryRun) {
  test::TempDir dir;
  RunMetrics whole;
  whole.name = "bvh run";
  whole.truth_model = TruthBodyModel::WholeBody;
  RunMetrics points;
  points.name = "jsonl run";
  points.truth_model = TruthBodyModel::Points18;
  const std::string md = write_report(dir.path(), "t", {whole, points}, {});
  const std::string csv = test::read_file(dir / "runs.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",truth_model,"), std::string::npos) << header;
  EXPECT_NE(csv.find("\"bvh run\",0,0,0,whole body,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"jsonl run\",0,0,0,18 points,"), std::string::npos) << csv;
  EXPECT_NE(md.find("| bvh run | whole body |"), std::string::npos) << md;
  EXPECT_NE(md.find("| jsonl run | 18 points |"), std::string::npos) << md;
  EXPECT_NE(md.find("whole body in 1 of 2 runs"), std::string::npos) << md;
}

}  // namespace
}  // namespace sweepwatch
