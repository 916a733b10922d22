// Several people in a scenario (issue 13): the `humans:` list, its refusals naming file, line and
// field, and the tracker simulator delivering every person's frames under the cameras' track ids.

#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/scenario/scenario.hpp"

#include "test_support.hpp"

namespace sweepwatch {
namespace {

// Two walkers beside a UR5 holding still; `people` is spliced in as the humans list (or another
// human section), `tracking` after it.
std::string people_text(const std::string& people, const std::string& tracking = "") {
  return "sweepwatch_scenario: 1\n"  // 1
         + people + tracking +
         "robot:\n"
         "  model: ur5\n"
         "  base: {xyz: [1.5, 0.0, 0.8]}\n"
         "  tasks:\n"
         "    - hold: [0, -1.57, 0, -1.57, 0, 0]\n"
         "      duration: 2\n";
}

std::string walker(const std::string& id, double y) {
  return "  - id: " + id + "\n"
         "    source: " + test::data_file("mocap/cmu/07_01.bvh").string() + "\n"
         "    placement: {xyz: [0, " + std::to_string(y) + ", 0]}\n"
         "    clip: [0, 1.5]\n";
}

std::string load_error(const std::string& text) {
  const test::TempDir dir;
  test::write_file(dir / "s.yaml", text);
  try {
    (void)load_scenario(dir / "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

Scenario load_text(const std::string& text) {
  const test::TempDir dir;
  test::write_file(dir / "s.yaml", text);
  return load_scenario(dir / "s.yaml");
}

TEST(PeopleScenario, TwoPeopleAreReadPlacedAndEachSeenByTheCamera) {
  const Scenario s = load_text(people_text("humans:\n" + walker("a", 0.0) + walker("b", 2.0), "tracking:\n  camera_rate: 27\n"));
  ASSERT_EQ(s.person_count(), 2U);
  EXPECT_EQ(s.human_id, "a");
  EXPECT_EQ(s.more_people[0].id, "b");
  EXPECT_EQ(s.people.max_people, 4U);
  // The placement moved b by 2 m in y against a, frame for frame (same clip).
  ASSERT_EQ(s.human.frames.size(), s.more_people[0].human.frames.size());
  const Eigen::Vector3d d = s.more_people[0].human.frames[5][Joint::Neck].position - s.human.frames[5][Joint::Neck].position;
  EXPECT_NEAR(d.y(), 2.0, 1e-9);
  EXPECT_NEAR(d.x(), 0.0, 1e-9);
  // Every camera frame of each person is delivered, under a track id that is not its index.
  std::map<std::uint32_t, std::size_t> per_track;
  for (const CameraDelivery& c : s.camera_deliveries) ++per_track[c.frame.person_id];
  ASSERT_EQ(per_track.size(), 2U);
  const std::uint32_t track_a = simulated_track_id(0, 2, 0);
  const std::uint32_t track_b = simulated_track_id(1, 2, 0);
  EXPECT_NE(track_a, 0U);
  EXPECT_EQ(per_track[track_a], at_camera_rate(s.human, 27).frames.size());
  EXPECT_EQ(per_track[track_b], at_camera_rate(s.more_people[0].human, 27).frames.size());
  // The frames of a track are that person's: clean frames, so its neck is exactly that person's then.
  std::map<double, Eigen::Vector3d> neck_a;
  for (const SkeletonFrame& f : s.human.frames) neck_a[f.timestamp] = f[Joint::Neck].position;
  for (const CameraDelivery& c : s.camera_deliveries) {
    ASSERT_EQ(neck_a.count(c.frame.timestamp), 1U);
    const bool is_a = (c.frame[Joint::Neck].position - neck_a[c.frame.timestamp]).norm() < 1e-9;
    EXPECT_EQ(c.frame.person_id, is_a ? track_a : track_b);
  }
  // In order of arrival.
  for (std::size_t i = 1; i < s.camera_deliveries.size(); ++i)
    EXPECT_LE(s.camera_deliveries[i - 1].arrival_s, s.camera_deliveries[i].arrival_s);
}

TEST(PeopleScenario, TheSimulatedTrackerSeesEveryPersonWithItsOwnNoise) {
  const Scenario s = load_text(people_text("humans:\n" + walker("a", 0.0) + walker("b", 2.0),
                                           "tracking:\n  camera_rate: 27\n  tracker: {occlusion: false, dropout: 0}\n"));
  ASSERT_EQ(s.camera_stats.size(), 1U);
  std::set<std::uint32_t> tracks;
  for (const CameraDelivery& c : s.camera_deliveries) tracks.insert(c.frame.person_id);
  EXPECT_EQ(tracks.size(), 2U);
  EXPECT_EQ(s.camera_stats[0].frames, s.camera_deliveries.size());
}

TEST(PeopleScenario, OnePersonInTheListIsTheOnePersonForm) {
  const Scenario s = load_text(people_text("humans:\n" + walker("only", 0.0)));
  EXPECT_EQ(s.person_count(), 1U);
  EXPECT_EQ(s.human_id, "only");
  EXPECT_EQ(s.people.max_people, 4U);
}

TEST(PeopleScenario, MaxPeopleAndLeaveDistanceAreRead) {
  const Scenario s = load_text(people_text("humans:\n" + walker("a", 0.0) + walker("b", 2.0)) +
                               "monitor:\n  max_people: 2\n  leave_distance: 3\n");
  EXPECT_EQ(s.people.max_people, 2U);
  EXPECT_DOUBLE_EQ(s.people.leave_distance_m, 3.0);
}

struct PeopleRefusal {
  const char* name;
  std::string text;
  std::size_t line;
  const char* field;
  const char* words;
};

void PrintTo(const PeopleRefusal& r, std::ostream* os) { *os << r.name; }

class PeopleRefused : public ::testing::TestWithParam<PeopleRefusal> {};

TEST_P(PeopleRefused, NamingFileLineAndField) {
  const PeopleRefusal& r = GetParam();
  const std::string what = load_error(r.text);
  EXPECT_NE(what.find("s.yaml:" + std::to_string(r.line) + ": " + r.field + ": "), std::string::npos) << what;
  EXPECT_NE(what.find(r.words), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Entries, PeopleRefused,
    ::testing::Values(
        PeopleRefusal{"duplicate_id", people_text("humans:\n" + walker("a", 0.0) + walker("a", 2.0)), 7, "humans[1].id", "unique"},
        PeopleRefusal{"no_one", people_text("humans: []\n"), 2, "humans", "at least one person"},
        PeopleRefusal{"not_a_list", people_text("humans: 3\n"), 2, "humans", "expected a list"},
        PeopleRefusal{"entry_not_a_mapping", people_text("humans:\n  - 3\n"), 3, "humans[0]", "expected a mapping"},
        PeopleRefusal{"id_missing", people_text("humans:\n  - source: x.bvh\n"), 3, "humans[0].id", "missing"},
        PeopleRefusal{"id_a_list", people_text("humans:\n  - id: [1, 2]\n    source: x.bvh\n"), 3, "humans[0].id", "expected a string"},
        PeopleRefusal{"source_missing", people_text("humans:\n  - id: a\n"), 3, "humans[0].source", "missing"},
        PeopleRefusal{"placement_a_number", people_text("humans:\n" + walker("a", 0.0) + "  - id: b\n    source: x\n    placement: 3\n"),
                      9, "humans[1].placement", "expected a mapping"},
        PeopleRefusal{"camera_in_an_entry", people_text("humans:\n" + walker("a", 0.0) + "    tracker: {}\n"), 7, "humans[0].tracker",
                      "tracking:"},
        PeopleRefusal{"human_and_humans", people_text("human:\n  source: x\nhumans:\n" + walker("a", 0.0)), 5, "humans", "not both"},
        PeopleRefusal{"tracking_with_human", people_text("human:\n  source: x\n", "tracking: {}\n"), 4, "tracking", "humans: form"},
        PeopleRefusal{"max_people_9", people_text("humans:\n" + walker("a", 0.0)) + "monitor:\n  max_people: 9\n", 14,
                      "monitor.max_people", "[1, 8]"},
        PeopleRefusal{"max_people_half", people_text("humans:\n" + walker("a", 0.0)) + "monitor:\n  max_people: 1.5\n", 14,
                      "monitor.max_people", "whole number"},
        PeopleRefusal{"tracking_cameras_not_a_list", people_text("humans:\n" + walker("a", 0.0), "tracking:\n  cameras: 3\n"), 8,
                      "tracking.cameras", "expected a list"}),
    [](const ::testing::TestParamInfo<PeopleRefusal>& row) { return std::string(row.param.name); });

}  // namespace
}  // namespace sweepwatch
