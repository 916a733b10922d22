// The viewer with several people (issue 13): the live feed's snapshot and the run report hold
// every person, each with the pose the monitor was given (oracle: the scenario's delivered
// frames, told apart by their track ids), and the cell's verdict (oracle: the replay's cell
// events, as `run --events` writes them).

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/viewer/live_feed.hpp"
#include "sweepwatch/viewer/run_report.hpp"
#include "sweepwatch/viewer/scene_json.hpp"
#include "swept_fixtures.hpp"
#include "test_support.hpp"

namespace sweepwatch::viewer {
namespace {

using nlohmann::json;

// JSON positions are rounded to 0.1 mm (scene_json.cpp), from floats.
constexpr double kJsonTolerance_m = 0.6e-4;

class PeopleViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    swept_ = std::make_unique<test::SweptScenario>(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / "people" /
                                                   "two-walkers-pass-ur5.yaml");
  }
  static void TearDownTestSuite() { swept_.reset(); }
  static inline std::unique_ptr<test::SweptScenario> swept_;
};

// Whether a person's joints in the JSON are the delivered frame `f` (as sensed: null where the
// frame has no joint).
bool same_pose(const json& joints, const SkeletonFrame& f) {
  if (joints.size() != kJointCount) return false;
  for (Joint j : kAllJoints) {
    const json& sensed = joints[index(j)]["sensed"];
    if (!f[j].observed()) {
      if (!sensed.is_null()) return false;
      continue;
    }
    if (sensed.is_null()) return false;
    for (int a = 0; a < 3; ++a)
      if (std::abs(sensed[a].get<double>() - f[j].position[a]) > kJsonTolerance_m) return false;
  }
  return true;
}

// The track id of the scenario's delivered frame a shown person's pose is (at the person's event
// time), or none when no delivered frame is.
std::optional<std::uint32_t> delivered_track(const json& person, const Scenario& s) {
  std::optional<std::uint32_t> found;
  const double t = person["t"].get<double>();
  for (const CameraDelivery& d : s.camera_deliveries) {
    if (d.frame.timestamp != t || !same_pose(person["joints"], d.frame)) continue;
    if (found) return std::nullopt;  // two frames alike: it tells nobody apart
    found = d.frame.person_id;
  }
  return found;
}

// Every person's pose in a several-people frame is a delivered frame, and each person index
// stays one track id (one scenario person) over the run, a different one for each index.
class PoseOracle {
 public:
  explicit PoseOracle(const Scenario& s) : s_(s) {}
  /// The replay gave person p the delivered frame `input` (its track id names the walker).
  void given(std::size_t p, const SkeletonFrame* input) {
    if (input == nullptr) return;
    const auto [it, first] = given_track_.emplace(static_cast<std::int32_t>(p), input->person_id);
    EXPECT_EQ(it->second, input->person_id) << "the monitor's person " << p << " was given both walkers";
  }
  void check(const json& frame) {
    for (const json& person : frame["people"]) {
      const std::int32_t id = person["person"].get<std::int32_t>();
      const std::optional<std::uint32_t> track = delivered_track(person, s_);
      ASSERT_TRUE(track.has_value()) << "person " << id << " at " << person["t"] << " is no delivered frame";
      const auto [it, first] = track_of_.emplace(id, *track);
      EXPECT_EQ(it->second, *track) << "person " << id << " changed from one walker to the other at " << person["t"];
      const auto given = given_track_.find(id);
      ASSERT_NE(given, given_track_.end()) << "person " << id << " shown before the monitor was given a frame of it";
      EXPECT_EQ(given->second, *track) << "person " << id << " shows the other walker's pose";
      ++checked_;
    }
  }
  [[nodiscard]] std::size_t checked() const { return checked_; }
  [[nodiscard]] const std::map<std::int32_t, std::uint32_t>& tracks() const { return track_of_; }

 private:
  const Scenario& s_;
  std::map<std::int32_t, std::uint32_t> track_of_;
  std::map<std::int32_t, std::uint32_t> given_track_;
  std::size_t checked_ = 0;
};

TEST_F(PeopleViewTest, FeedSnapshotHoldsEveryPersonWithThePoseTheMonitorWasGivenAndTheCellsVerdict) {
  const Scenario& s = swept_->scenario;
  ASSERT_GT(s.people.max_people, 1U);
  LiveFeedOptions fo;
  fo.snapshot_period_s = 0.0;  // a snapshot every cycle
  fo.idle_after_s = 1e9;
  LiveFeed feed(s, swept_->robot, fo);
  FrameSnapshot snap;
  feed.latest(0, snap);  // watched from the start
  PoseOracle poses(s);
  std::uint64_t version = 0;
  std::size_t two_people = 0;
  std::set<std::int32_t> predicted;  // people whose predicted curves were shown
  ReplayOptions o;
  o.on_person_event = [&](std::size_t p, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    feed.publish_person(p, e, m, input);
    poses.given(p, input);
  };
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    feed.publish_cell(c, expected_people(people));
    if (c.sequence % 5 != 0) return;  // a sample of the cycles
    const std::uint64_t v = feed.latest(version, snap);
    ASSERT_NE(v, 0U) << "no snapshot at cycle " << c.sequence;
    version = v;
    const json j = json::parse(snapshot_json(snap, v, feed.scene().run_id));
    EXPECT_EQ(j["schema"], 2);
    EXPECT_EQ(j["seq"], c.sequence);
    EXPECT_EQ(j["t"], c.time);
    EXPECT_EQ(j["verdict"], to_string(c.verdict));
    EXPECT_EQ(j["speed_scale"], c.speed_scale);
    EXPECT_EQ(j["reason"], to_string(c.reason));
    if (c.person < 0) {
      EXPECT_TRUE(j["person"].is_null());
    } else {
      EXPECT_EQ(j["person"], c.person);
    }
    EXPECT_FALSE(j.contains("joints"));  // the people's are in "people"
    ASSERT_EQ(j["people"].size(), c.people);
    poses.check(j);
    for (const json& person : j["people"]) {
      const auto id = person["person"].get<std::size_t>();
      ASSERT_TRUE(people.expected(id));
      // Both walkers are in every frame: each person's verdict is its monitor's last.
      const MonitorEvent& last = people.person(id).last_event();
      EXPECT_EQ(person["verdict"], to_string(last.verdict));
      EXPECT_EQ(person["speed_scale"], last.speed_scale);
      EXPECT_FALSE(person["curves"].empty());
      if (!person["predicted_curves"].empty()) predicted.insert(static_cast<std::int32_t>(id));
    }
    if (j["people"].size() == 2) ++two_people;
  };
  replay(s, swept_->robot, o);
  EXPECT_GT(two_people, 10U);
  EXPECT_EQ(poses.checked(), 2 * two_people);
  ASSERT_EQ(poses.tracks().size(), 2U);
  EXPECT_NE(poses.tracks().at(0), poses.tracks().at(1)) << "both people shown as the same walker";
  EXPECT_EQ(predicted, (std::set<std::int32_t>{0, 1}));  // constant velocity: each person's prediction is drawn
}

// Pages polling the live feed of a two-person run after every cycle see every snapshot the feed
// captures — at least one per snapshot period of the run's time (the capture rate; oracle: the
// cycles' span and the camera rate) — and each snapshot is completed once, however many read it.
TEST_F(PeopleViewTest, PagesPollingTheFeedSeeEveryCapturedFrameAndEachIsCompletedOnce) {
  const Scenario& s = swept_->scenario;
  LiveFeedOptions fo;  // the live rate: a snapshot every 0.1 s of monitor time
  fo.idle_after_s = 1e9;
  LiveFeed feed(s, swept_->robot, fo);
  constexpr std::size_t kPages = 3;
  std::array<FrameSnapshot, kPages> snaps;
  std::array<std::uint64_t, kPages> after{};
  std::array<std::set<std::uint64_t>, kPages> seen;
  for (FrameSnapshot& snap : snaps) (void)feed.latest(0, snap);  // watched from the start
  std::size_t compared = 0;
  double first_cycle_s = 0.0, last_cycle_s = 0.0;
  ReplayOptions o;
  o.on_person_event = [&](std::size_t p, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    feed.publish_person(p, e, m, input);
  };
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    feed.publish_cell(c, expected_people(people));
    if (c.sequence == 0) first_cycle_s = c.time;
    last_cycle_s = c.time;
    for (std::size_t k = 0; k < kPages; ++k) {
      const std::uint64_t v = feed.latest(after[k], snaps[k]);
      if (v == 0) continue;
      EXPECT_GT(v, after[k]);
      after[k] = v;
      seen[k].insert(v);
      EXPECT_EQ(feed.latest(v, snaps[k]), 0U);  // nothing newer: nothing completed
    }
    // The pages were given one completed snapshot: the same display clouds.
    if (after[0] == after[kPages - 1] && c.sequence % 10 == 0) {
      EXPECT_EQ(snapshot_json(snaps[0], after[0], 1), snapshot_json(snaps[kPages - 1], after[0], 1));
      ++compared;
    }
  };
  replay(s, swept_->robot, o);
  const FeedStats stats = feed.stats();
  EXPECT_EQ(stats.skipped, 0U);  // nobody held the lock as the monitor handed over
  // A snapshot is due every period and taken at the first cycle after (a camera period late at most).
  const auto at_capture_rate =
      static_cast<std::size_t>((last_cycle_s - first_cycle_s) / (fo.snapshot_period_s + 1.0 / s.camera_rate_hz));
  for (std::size_t k = 0; k < kPages; ++k) {
    EXPECT_EQ(seen[k].size(), stats.published) << "page " << k;
    EXPECT_GE(seen[k].size(), at_capture_rate) << "page " << k;
  }
  EXPECT_EQ(stats.completed, stats.published);  // kPages reads of each, one completion
  EXPECT_GT(compared, 3U);
}

// Each shown person's display cloud is that person's whole window swept at the cloud's cell size:
// oracle, the monitor's own full sweep of the window (Monitor::full_human_sweep, at its grid)
// coarsened to that cell size. Sampled at a coarser spacing, a cell the body only grazes may be
// missed or gained, and a first time move by the stretch (SweepOptions::max_stretch_s).
TEST_F(PeopleViewTest, EachPersonsDisplayCloudIsTheWholeSweepOfItsWindowAtTheCellSize) {
  const Scenario& s = swept_->scenario;
  LiveFeedOptions fo;
  fo.snapshot_period_s = 0.0;  // a snapshot every cycle: the monitors' windows are the snapshot's
  fo.idle_after_s = 1e9;
  LiveFeed feed(s, swept_->robot, fo);
  FrameSnapshot snap;
  (void)feed.latest(0, snap);
  const double h = s.monitor.grid_spacing_m;
  std::uint64_t version = 0;
  std::size_t compared = 0;
  ReplayOptions o;
  o.on_person_event = [&](std::size_t p, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    feed.publish_person(p, e, m, input);
  };
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    feed.publish_cell(c, expected_people(people));
    if (c.sequence % 20 != 3) return;  // a sample
    const std::uint64_t v = feed.latest(version, snap);
    ASSERT_NE(v, 0U);
    version = v;
    for (std::size_t p = 0; p < snap.people.size(); ++p) {
      const FrameSnapshot& person = snap.people[p];
      if (!person.shown || person.sweep_spacing_m <= 0.0) continue;
      SweptVolume full(h);
      ASSERT_EQ(people.person(p).full_human_sweep(full), SweepStatus::Ok);
      const DisplayCloud& got = person.human_sweep;
      const int factor = static_cast<int>(std::lround(got.cell_m / h));
      EXPECT_NEAR(got.cell_m, factor * h, 1e-12);
      EXPECT_GE(factor, fo.limits.sweep_cell_voxels);
      EXPECT_LT(factor, fo.limits.sweep_cell_voxels + fo.limits.sweep_cell_tries);
      EXPECT_FALSE(got.truncated);
      EXPECT_LE(got.cells.size(), fo.limits.max_sweep_cells);
      Decimator d(std::size_t{1} << 21);
      DisplayCloud want;
      d.decimate(full, factor, 0.0, want);
      ASSERT_FALSE(want.truncated);
      using Cell = std::tuple<int, int, int>;
      const auto first_times = [](const DisplayCloud& cloud) {
        std::map<Cell, float> t;
        for (const DisplayCell& e : cloud.cells) {
          const auto [it, fresh] = t.emplace(Cell{e.i, e.j, e.k}, e.t_begin);
          if (!fresh) it->second = std::min(it->second, e.t_begin);
        }
        return t;
      };
      const std::map<Cell, float> want_t = first_times(want), got_t = first_times(got);
      std::size_t shared = 0, near_in_time = 0;
      for (const auto& [cell, t] : want_t)
        if (const auto it = got_t.find(cell); it != got_t.end()) {
          ++shared;
          if (std::abs(it->second - t) <= person.sweep_options.max_stretch_s) ++near_in_time;
        }
      ASSERT_GT(want_t.size(), 1000U);
      EXPECT_GE(static_cast<double>(shared), 0.95 * static_cast<double>(want_t.size())) << "cells of the sweep not shown";
      EXPECT_LE(static_cast<double>(got_t.size() - shared), 0.01 * static_cast<double>(got_t.size())) << "cells shown the sweep has not";
      EXPECT_GE(static_cast<double>(near_in_time), 0.95 * static_cast<double>(shared)) << "first times moved beyond the stretch";
      ++compared;
    }
  };
  replay(s, swept_->robot, o);
  EXPECT_GT(compared, 5U);
}

// Where the people's verdicts differ, the frame's verdict is the cell's and each person's is its own.
TEST(PeopleView, WhereThePeopleDisagreeTheFrameHoldsTheCellsVerdictAndEachPersonsOwn) {
  const test::SweptScenario swept(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / "people" /
                                  "passer-by-and-toucher-ur5.yaml");
  LiveFeedOptions fo;
  fo.snapshot_period_s = 0.0;
  fo.idle_after_s = 1e9;
  LiveFeed feed(swept.scenario, swept.robot, fo);
  FrameSnapshot snap;
  feed.latest(0, snap);
  std::uint64_t version = 0;
  std::size_t disagreeing = 0, checked = 0;
  ReplayOptions o;
  o.on_person_event = [&](std::size_t p, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    feed.publish_person(p, e, m, input);
  };
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    feed.publish_cell(c, expected_people(people));
    // The oracle: each expected person's monitor's last event, when it is of this cycle or the
    // one before (fresh: its verdict is what the person gives the cell).
    std::map<std::size_t, Verdict> verdicts;
    for (std::size_t p = 0; p < people.max_people(); ++p)
      if (people.expected(p) && c.time - people.person(p).last_event().time < 0.1) verdicts[p] = people.person(p).last_event().verdict;
    if (verdicts.size() != 2 || verdicts.begin()->second == verdicts.rbegin()->second) return;
    if (disagreeing++ % 8 != 0) return;  // a sample
    const std::uint64_t v = feed.latest(version, snap);
    ASSERT_NE(v, 0U);
    version = v;
    const json j = json::parse(snapshot_json(snap, v, feed.scene().run_id));
    EXPECT_EQ(j["verdict"], to_string(c.verdict)) << c.time;
    EXPECT_EQ(j["person"], c.person) << c.time;
    ASSERT_EQ(j["people"].size(), 2U) << c.time;
    for (const json& person : j["people"]) EXPECT_EQ(person["verdict"], to_string(verdicts.at(person["person"].get<std::size_t>()))) << c.time;
    ++checked;
  };
  replay(swept.scenario, swept.robot, o);
  EXPECT_GT(checked, 3U);
}

// The report's data (window.SWEEPWATCH_REPORT) as JSON.
json report_data(const std::string& html) {
  const std::string start = "window.SWEEPWATCH_REPORT = ";
  const std::size_t from = html.find(start);
  const std::size_t to = html.find(";</script>", from);
  EXPECT_NE(from, std::string::npos);
  EXPECT_NE(to, std::string::npos);
  std::string data = html.substr(from + start.size(), to - from - start.size());
  for (std::size_t at = data.find("<\\/"); at != std::string::npos; at = data.find("<\\/", at)) data.erase(at + 1, 1);
  return json::parse(data);
}

TEST_F(PeopleViewTest, ReportHoldsEveryPersonsEventsAndTheCellsVerdicts) {
  const Scenario& s = swept_->scenario;
  test::TempDir dir;
  RunRecorder recorder(s, swept_->robot);
  PoseOracle poses(s);
  std::ostringstream events;
  ReplayOptions o;
  o.events = &events;
  o.on_person_event = [&](std::size_t p, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    recorder.record_person(p, e, m, input);
    poses.given(p, input);
  };
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) { recorder.record_cell(c, expected_people(people)); };
  replay(s, swept_->robot, o);
  recorder.write(dir / "people.html");
  const json report = report_data(test::read_file(dir / "people.html"));

  // The oracle: the event lines `run --events` writes.
  std::vector<json> cells;
  std::vector<json> person_events;
  std::istringstream lines(events.str());
  for (std::string line; std::getline(lines, line);) {
    json e = json::parse(line);
    (e["kind"] == "cell" ? cells : person_events).push_back(std::move(e));
  }
  ASSERT_GT(cells.size(), 50U);
  // The plots' rows are the cell's verdicts, one per cell event.
  const json& h = report["history"];
  ASSERT_EQ(h["verdict"].size(), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(h["t"][i], cells[i]["t"]) << i;
    EXPECT_EQ(h["verdict"][i], cells[i]["verdict"]) << i;
    EXPECT_EQ(h["speed_scale"][i], cells[i]["speed_scale"]) << i;
    EXPECT_EQ(h["reason"][i], cells[i]["reason"]) << i;
  }
  // Every keyframe is a cell's, with every person's pose a delivered frame.
  const json& keys = report["keyframes"];
  ASSERT_GT(keys.size(), 10U);
  std::map<double, const json*> key_at;
  for (const json& k : keys) {
    EXPECT_EQ(k["schema"], 2);
    EXPECT_EQ(k["people"].size(), 2U);
    const auto cell = std::find_if(cells.begin(), cells.end(), [&](const json& c) { return c["seq"] == k["seq"]; });
    ASSERT_NE(cell, cells.end());
    EXPECT_EQ(k["verdict"], (*cell)["verdict"]);
    EXPECT_EQ(k["t"], (*cell)["t"]);
    poses.check(k);
    key_at[k["t"].get<double>()] = &k;
  }
  EXPECT_EQ(poses.tracks().size(), 2U);
  // Every change of a person's verdict has a keyframe at its time that shows it.
  std::map<std::int32_t, std::string> last;
  std::size_t changes = 0;
  for (const json& e : person_events) {
    const auto p = e["person"].get<std::int32_t>();
    const auto verdict = e["verdict"].get<std::string>();
    const auto it = last.find(p);
    const bool changed = it == last.end() || it->second != verdict;
    last[p] = verdict;
    if (!changed) continue;
    ++changes;
    const auto k = key_at.find(e["t"].get<double>());
    ASSERT_NE(k, key_at.end()) << "person " << p << " turned " << verdict << " at " << e["t"] << ": no keyframe";
    const json& people = (*k->second)["people"];
    const auto shown = std::find_if(people.begin(), people.end(), [&](const json& q) { return q["person"] == p; });
    ASSERT_NE(shown, people.end());
    EXPECT_EQ((*shown)["verdict"], verdict) << "person " << p << " at " << e["t"];
  }
  EXPECT_GT(changes, 2U);  // both people's first verdicts, and some change as they pass the robot
}

}  // namespace
}  // namespace sweepwatch::viewer
