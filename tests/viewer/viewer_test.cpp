// The viewer's data path: coarsening sweeps for display (against brute force), the live feed's
// hand-over (versions, history ring), the JSON the page reads, and the self-contained report.

#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/viewer/live_feed.hpp"
#include "sweepwatch/viewer/run_report.hpp"
#include "sweepwatch/viewer/scene_json.hpp"
#include "sweepwatch/viewer/viewer_server.hpp"
#include "test_support.hpp"

// After Eigen: <resolv.h>, which cpp-httplib pulls in, defines a macro `_res` that Eigen uses as a name.
#include <httplib.h>

namespace sweepwatch::viewer {
namespace {

std::filesystem::path scenario_file(const std::string& name) {
  return std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / (name + ".yaml");
}

int floor_div(int a, int b) { return static_cast<int>(std::floor(static_cast<double>(a) / b)); }

TEST(Decimator, EmptyVolumeGivesNoCells) {
  const SweptVolume empty(0.01);
  Decimator d(100);
  DisplayCloud out;
  d.decimate(empty, 3, 0.0, out);
  EXPECT_TRUE(out.cells.empty());
  EXPECT_FALSE(out.truncated);
  EXPECT_EQ(out.source_voxels, 0U);
  EXPECT_DOUBLE_EQ(out.cell_m, 0.03);
}

TEST(Decimator, IdenticalIntervalsOfOneCellBecomeOneEntry) {
  SweptVolume v(0.01);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) v.add_interval(pack_voxel(i - 2, j, k), {1.0, 1.5, 7});  // cell (-1, 0, 0) at factor 2
  Decimator d(100);
  DisplayCloud out;
  d.decimate(v, 2, 0.0, out);
  ASSERT_EQ(out.cells.size(), 1U);
  EXPECT_EQ(out.cells[0].i, -1);
  EXPECT_EQ(out.cells[0].j, 0);
  EXPECT_FLOAT_EQ(out.cells[0].t_begin, 1.0F);
  EXPECT_FLOAT_EQ(out.cells[0].t_end, 1.5F);
}

TEST(Decimator, BudgetTruncatesAndSaysSo) {
  SweptVolume v(0.01);
  for (int i = 0; i < 50; ++i) v.add_interval(pack_voxel(10 * i, 0, 0), {0.0, 1.0, 0});
  Decimator d(10);
  DisplayCloud out;
  d.decimate(v, 1, 0.0, out);
  EXPECT_EQ(out.cells.size(), 10U);
  EXPECT_TRUE(out.truncated);
  EXPECT_EQ(out.source_voxels, 50U);
}

// Brute force: per cell, the union of its voxels' intervals must equal the union of its entries,
// sampled finely in time, and entries of one cell must not overlap.
TEST(Decimator, AgreesWithBruteForceOnRandomSweeps) {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> c(-12, 12);
  std::uniform_real_distribution<double> t(0.0, 4.0), len(0.05, 0.6);
  for (int factor : {1, 2, 3, 5}) {
    SweptVolume v(0.01);
    for (int n = 0; n < 600; ++n) {
      const double t0 = t(rng);
      v.add_interval(pack_voxel(c(rng), c(rng), c(rng)), {t0, t0 + len(rng), 0});
    }
    Decimator d(100000);
    DisplayCloud out;
    d.decimate(v, factor, 0.0, out);
    ASSERT_FALSE(out.truncated);
    using Cell = std::array<int, 3>;
    std::map<Cell, std::vector<std::pair<double, double>>> want, got;
    v.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
      const Eigen::Vector3i p = unpack_voxel(k);
      const Cell cell{floor_div(p.x(), factor), floor_div(p.y(), factor), floor_div(p.z(), factor)};
      for (auto i = head; i != SweptVolume::kNone; i = v.node(i).next) want[cell].emplace_back(v.node(i).interval.t_begin, v.node(i).interval.t_end);
    });
    for (const DisplayCell& e : out.cells) got[{e.i, e.j, e.k}].emplace_back(e.t_begin, e.t_end);
    ASSERT_EQ(got.size(), want.size()) << "factor " << factor;
    for (const auto& [cell, intervals] : want) {
      const auto& entries = got.at(cell);
      for (std::size_t a = 0; a < entries.size(); ++a)
        for (std::size_t b = a + 1; b < entries.size(); ++b)
          EXPECT_TRUE(entries[a].second < entries[b].first || entries[b].second < entries[a].first) << "overlapping entries";
      for (double s = 0.0; s < 5.0; s += 0.01) {
        const auto inside = [s](const auto& list) {
          for (const auto& [b, e] : list)
            if (s >= b + 1e-5 && s <= e - 1e-5) return 1;
          for (const auto& [b, e] : list)
            if (s >= b - 1e-5 && s <= e + 1e-5) return 2;  // on a boundary: float rounding decides
          return 0;
        };
        const int w = inside(intervals), g = inside(entries);
        if (w != 2 && g != 2) {
          ASSERT_EQ(w, g) << "factor " << factor << " t " << s;
        }
      }
    }
  }
}

class LiveFeedTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(load_scenario(scenario_file("fig7-still-robot-touched")));
    robot_ = new SweptVolume(sweep_schedule(*scenario_));
  }
  static void TearDownTestSuite() {
    delete robot_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static SweptVolume* robot_;
};
Scenario* LiveFeedTest::scenario_ = nullptr;
SweptVolume* LiveFeedTest::robot_ = nullptr;

TEST_F(LiveFeedTest, HistoryKeepsTheNewestRowsInOrderAndSnapshotsFollowTheRateOnlyWhileWatched) {
  LiveFeedOptions o;
  o.history_capacity = 8;
  LiveFeed feed(*scenario_, *robot_, o);
  Monitor monitor(scenario_->monitor, *robot_);
  FrameSnapshot snap;
  // Nobody has looked yet: a snapshot only where the verdict changes (from the initial stop).
  std::uint64_t changes = 0;
  Verdict last = Verdict::Stop;
  for (std::size_t i = 0; i < 5; ++i) {
    const MonitorEvent& e = monitor.process(scenario_->camera.frames[i]);
    changes += e.verdict != last ? 1 : 0;
    last = e.verdict;
    feed.publish(e, monitor, &scenario_->camera.frames[i]);
  }
  EXPECT_EQ(feed.stats().published, changes);
  EXPECT_LE(changes, 2U);
  feed.latest(0, snap);  // ... and now somebody looks
  for (std::size_t i = 5; i < 20; ++i) feed.publish(monitor.process(scenario_->camera.frames[i]), monitor, &scenario_->camera.frames[i]);
  const std::uint64_t v = feed.latest(0, snap);
  ASSERT_GT(v, 0U);
  EXPECT_GE(snap.sequence, 5U);  // built after somebody looked, at most every snapshot_period_s
  EXPECT_LE(snap.sequence, 19U);
  EXPECT_EQ(snap.frames, snap.sequence + 1);  // no ticks: every event is a frame
  EXPECT_EQ(feed.latest(v, snap), 0U);  // nothing newer
  std::vector<HistoryRecord> rows;
  feed.history(0, rows);
  ASSERT_EQ(rows.size(), 8U);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].sequence, 12U + i);
  feed.history(17, rows);
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_EQ(rows.front().sequence, 17U);
  const FeedStats stats = feed.stats();
  EXPECT_EQ(stats.skipped, 0U);
  EXPECT_GE(stats.published, 1U);
}

TEST_F(LiveFeedTest, JsonHoldsWhatThePageDraws) {
  LiveFeed feed(*scenario_, *robot_);
  FrameSnapshot snap;
  feed.latest(0, snap);  // watched from the start
  Monitor monitor(scenario_->monitor, *robot_);
  bool saw_collision = false;
  for (const SkeletonFrame& f : scenario_->camera.frames) {
    SkeletonFrame input = f;
    input.clear(Joint::LEar);  // a joint the camera did not deliver: null as sensed, repaired after
    const MonitorEvent& e = monitor.process(input);
    feed.publish(e, monitor, &input);
    if (e.reason != VerdictReason::CollisionPredicted) continue;
    const std::uint64_t v = feed.latest(0, snap);
    if (v == 0 || snap.reason != VerdictReason::CollisionPredicted) continue;
    const nlohmann::json j = nlohmann::json::parse(snapshot_json(snap, v, feed.scene().run_id));
    EXPECT_EQ(j["run"], feed.scene().run_id);
    ASSERT_EQ(j["joints"].size(), kJointCount);
    EXPECT_TRUE(j["joints"][index(Joint::LEar)]["sensed"].is_null());
    EXPECT_EQ(j["joints"][index(Joint::LEar)]["status"], "repaired");
    EXPECT_FALSE(j["joints"][index(Joint::Neck)]["sensed"].is_null());
    ASSERT_FALSE(j["collision"].is_null());
    EXPECT_EQ(j["collision"]["points"].size(), 3 * snap.collision_points.size());
    EXPECT_GT(snap.collision_points.size(), 0U);
    EXPECT_EQ(j["human_sweep"]["cells"].size(), 5 * snap.human_sweep.cells.size());
    EXPECT_EQ(j["robot"].size(), snap.robot.size());
    EXPECT_EQ(j["verdict"], to_string(snap.verdict));
    // The colliding points lie on the human sweep.
    const double h = monitor.human_sweep().spacing();
    for (const Eigen::Vector3f& p : snap.collision_points) {
      VoxelKey k = 0;
      ASSERT_TRUE(voxel_of(p.cast<double>(), h, k));
      EXPECT_NE(monitor.human_sweep().first(k), SweptVolume::kNone);
    }
    saw_collision = true;
    break;
  }
  EXPECT_TRUE(saw_collision);
  const nlohmann::json scene = nlohmann::json::parse(scene_json(feed.scene()));
  EXPECT_EQ(scene["joints"].size(), kJointCount);
  EXPECT_EQ(scene["bones"].size(), kJointCount - 1);
  EXPECT_EQ(scene["robot_sweep"]["cells"].size(), 5 * feed.scene().robot_sweep.cells.size());
  EXPECT_GT(feed.scene().robot_sweep.cells.size(), 0U);
}

TEST_F(LiveFeedTest, ReportIsOneSelfContainedFile) {
  test::TempDir dir;
  RunRecorder recorder(*scenario_, *robot_);
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) { recorder.record(e, m, input); };
  replay(*scenario_, *robot_, o);
  EXPECT_GT(recorder.keyframes(), 10U);
  recorder.write(dir / "run.html");
  const std::string html = test::read_file(dir / "run.html");
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0U);
  EXPECT_EQ(html.find("<script src="), std::string::npos) << "the script must be inlined";
  std::size_t opened = 0, closed = 0;
  for (std::size_t at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1)) ++opened;
  for (std::size_t at = html.find("</script>"); at != std::string::npos; at = html.find("</script>", at + 1)) ++closed;
  EXPECT_EQ(opened, 2U);  // the data and the bundle; nothing inside them closes a script early
  EXPECT_EQ(closed, 2U);
  EXPECT_NE(html.find("window.SWEEPWATCH_REPORT = {\"scene\":"), std::string::npos);
  EXPECT_THROW(recorder.write(dir / "no-such-folder" / "run.html"), std::runtime_error);
}

TEST_F(LiveFeedTest, ServerRefusesAPortInUse) {
  LiveFeed feed(*scenario_, *robot_);
  const ViewerServer first(feed, {"127.0.0.1", 0});
  ASSERT_GT(first.port(), 0);
  EXPECT_EQ(first.url(), "http://127.0.0.1:" + std::to_string(first.port()) + "/");
  EXPECT_THROW(ViewerServer(feed, {"127.0.0.1", first.port()}), std::runtime_error);
  EXPECT_THROW(ViewerServer(feed, {"203.0.113.1", 0}), std::runtime_error);  // not an address of this machine
}

// A page that knew another run (the previous scenario of a demo) gets this run's frame whatever
// version it asks after; a page of this run gets nothing new until there is something new.
TEST_F(LiveFeedTest, FrameRouteTellsRunsApart) {
  LiveFeed feed(*scenario_, *robot_);
  FrameSnapshot snap;
  feed.latest(0, snap);  // watched
  Monitor monitor(scenario_->monitor, *robot_);
  for (std::size_t i = 0; i < 10; ++i) feed.publish(monitor.process(scenario_->camera.frames[i]), monitor, &scenario_->camera.frames[i]);
  const ViewerServer server(feed, {"127.0.0.1", 0});
  httplib::Client client("127.0.0.1", server.port());
  const std::string run = std::to_string(feed.scene().run_id);
  const auto first = client.Get("/api/frame?after=0&run=" + run);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200);
  const nlohmann::json j = nlohmann::json::parse(first->body);
  const std::string version = std::to_string(j["version"].get<std::uint64_t>());
  const auto same = client.Get("/api/frame?after=" + version + "&run=" + run);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->status, 204);
  const auto other = client.Get("/api/frame?after=" + version + "&run=12345");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 200);
  const auto bad = client.Get("/api/frame?after=1&run=-3");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(bad->body, "run: not an unsigned integer\n");
  const auto history = client.Get("/api/history?from=100000&run=12345");
  ASSERT_TRUE(history);
  EXPECT_EQ(nlohmann::json::parse(history->body)["seq"].size(), 10U);  // another run's "from" does not count
}

}  // namespace
}  // namespace sweepwatch::viewer
