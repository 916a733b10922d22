// `watch` with its live viewer, end to end on loopback: `play` → `watch` (the cell's viewer, its
// port overridden on the command line) → `listen`, the viewer read over HTTP as the page reads it
// (/api/scene, /api/frame, /api/history). The oracles are what watch published — its events file
// and what listen heard — and the played scenario itself (its frames, its robot's plan), not the
// viewer's code.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <regex>
#include <tuple>
#include <thread>

#include "live_programs.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/scenario/scenario.hpp"

// After Eigen: <resolv.h>, which cpp-httplib pulls in, defines a macro `_res` that Eigen uses as a name.
#include <httplib.h>

namespace sweepwatch {
namespace {

using namespace live_test;

constexpr double kJsonRounding_m = 1e-4;  // the viewer's JSON rounds positions to 0.1 mm

// A bundled cell with a `viewer` section, its data paths made absolute (the copy lives elsewhere).
std::filesystem::path cell_with_viewer(const std::filesystem::path& dir, const std::string& viewer,
                                       const std::filesystem::path& bundled = kCell) {
  const std::filesystem::path cell = dir / "viewer.cell.yaml";
  std::ofstream(cell) << with_absolute_data_paths(read_text(bundled), "../../data/") << viewer;
  return cell;
}

// The viewer's port from watch's standard error (`sweepwatch viewer: http://127.0.0.1:PORT/`).
int viewer_port(const std::string& err) {
  std::smatch m;
  static const std::regex url(R"(sweepwatch viewer: http://127\.0\.0\.1:(\d+)/)");
  return std::regex_search(err, m, url) ? std::stoi(m[1].str()) : 0;
}

// listen's line for a verdict (command_listen.cpp's format, without the contact's details).
std::string heard_line(const Json& v) {
  return "verdict seq=" + std::to_string(v["seq"].get<std::uint64_t>()) + " t=" + format_fixed(v["t"].get<double>(), 3) + " " +
         v["verdict"].get<std::string>() + " speed_scale=" + format_fixed(v["speed_scale"].get<double>(), 3) + " reason=\"" +
         v["reason"].get<std::string>() + "\"";
}

// The robot's links at schedule time t as the plan puts them: each link's path, point to point.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> planned_links(const RobotModel& robot, const TaskSchedule& plan, double t) {
  RobotPose pose;
  forward_kinematics(robot, joints_at(plan, t), pose);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;
  for (std::size_t b = 0; b < kRobotDof; ++b)
    for (std::size_t p = 0; p + 1 < robot.link_paths[b].size(); ++p)
      segments.emplace_back(pose.body[b] * robot.link_paths[b][p], pose.body[b] * robot.link_paths[b][p + 1]);
  return segments;
}

Eigen::Vector3d point_of(const Json& p) { return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()}; }

TEST(WatchViewer, TheViewerShowsTheFramesAndVerdictsWatchPublished) {
  test::TempDir dir;
  const std::filesystem::path cell_file = cell_with_viewer(dir.path(), "viewer: {port: 8765, threads: 8}\n");
  const Cell cell = load_cell(cell_file);
  const Scenario played = load_scenario(kCollision);
  Program listen({"listen", "--from", udp(17581)}, dir / "listen.out", dir / "listen.err");
  ASSERT_TRUE(listen.wait_for("listening on"));
  // The cell names the viewer; the command line moves it to a free port.
  Program watch({"watch", cell_file.string(), "--input", udp(17580), "--output", udp(17581), "--events", (dir / "watch.events").string(),
                 "--viewer-port", "0"},
                dir / "watch.out", dir / "watch.err");
  ASSERT_TRUE(watch.wait_for("watching")) << read_text(dir / "watch.err");
  const int port = viewer_port(read_text(dir / "watch.err"));
  ASSERT_GT(port, 0) << read_text(dir / "watch.err");
  ASSERT_NE(port, 8765);
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(5, 0);
  const auto scene_answer = client.Get("/api/scene");
  ASSERT_TRUE(scene_answer && scene_answer->status == 200);
  const Json scene = Json::parse(scene_answer->body);
  EXPECT_EQ(scene["scenario"], cell.name);
  EXPECT_GT(scene["robot_sweep"]["cells"].size(), 0U);
  const std::string run = std::to_string(scene["run"].get<std::uint64_t>());

  std::vector<Json> snapshots;
  std::uint64_t version = 0;
  const auto look = [&] {
    const auto r = client.Get("/api/frame?after=" + std::to_string(version) + "&run=" + run);
    if (!r || r->status != 200) return;
    snapshots.push_back(Json::parse(r->body));
    version = snapshots.back()["version"].get<std::uint64_t>();
  };
  std::atomic<bool> played_out{false};
  int play_status = -1;
  std::thread player([&] {
    Program play({"play", kCollision.string(), "--to", udp(17580)}, dir / "play.out", dir / "play.err");
    play_status = play.wait();
    played_out = true;
  });
  // A page's polling while play runs (bounded in count: 50 ms apart, at most the process limit).
  for (int i = 0; i < static_cast<int>(kProcessLimit_s * 20) && !played_out; ++i) {
    look();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  player.join();
  ASSERT_EQ(play_status, 0) << read_text(dir / "play.err");
  const std::size_t while_playing = snapshots.size();
  // Then the sender is gone: past the stale timeout the heartbeats say `no data`.
  for (int i = 0; i < 10; ++i) {
    look();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto history_answer = client.Get("/api/history?from=0&run=" + run);
  ASSERT_TRUE(history_answer && history_answer->status == 200);
  const Json history = Json::parse(history_answer->body);
  watch.signal(SIGTERM);
  ASSERT_EQ(watch.wait(), 0) << read_text(dir / "watch.err");
  listen.signal(SIGTERM);
  ASSERT_EQ(listen.wait(), 0);

  const std::vector<Json> published = read_events(dir / "watch.events");
  const std::string heard = read_text(dir / "listen.out");
  ASSERT_EQ(frames_of(published).size(), played.camera.frames.size());
  // The history: every verdict watch had published when it was read, in order, and only those.
  const std::size_t rows = history["seq"].size();
  ASSERT_GT(rows, played.camera.frames.size());
  ASSERT_LE(rows, published.size());
  std::size_t frame_rows = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const Json& e = published[i];
    ASSERT_EQ(history["seq"][i], e["seq"]) << i;
    ASSERT_EQ(history["t"][i].get<double>(), e["t"].get<double>()) << i;
    EXPECT_EQ(history["verdict"][i], e["verdict"]) << i;
    EXPECT_EQ(history["reason"][i], e["reason"]) << i;
    EXPECT_EQ(history["speed_scale"][i].get<double>(), e["speed_scale"].get<double>()) << i;
    EXPECT_EQ(history["accepted"][i], e["accepted"]) << i;
    frame_rows += e["kind"] == "frame" ? 1 : 0;
  }
  EXPECT_EQ(frame_rows, played.camera.frames.size());  // every frame, read after play ended

  // Each snapshot is a verdict watch published and listen heard.
  // (Before the first frame the blind stops are numbered 0, as the first frame: the kind tells them apart.)
  std::map<std::tuple<std::uint64_t, double, bool>, const Json*> published_by_seq;
  for (const Json& e : published) published_by_seq[{e["seq"].get<std::uint64_t>(), e["t"].get<double>(), e["kind"] == "frame"}] = &e;
  std::size_t frames_shown = 0, collisions_shown = 0;
  ASSERT_GT(while_playing, 10U);
  for (const Json& s : snapshots) {
    const auto it = published_by_seq.find({s["seq"].get<std::uint64_t>(), s["t"].get<double>(), s["has_frame"].get<bool>()});
    ASSERT_NE(it, published_by_seq.end()) << "the viewer showed seq " << s["seq"] << " at " << s["t"] << ", which watch never published";
    const Json& e = *it->second;
    EXPECT_EQ(s["verdict"], e["verdict"]);
    EXPECT_EQ(s["reason"], e["reason"]);
    EXPECT_EQ(s["speed_scale"].get<double>(), e["speed_scale"].get<double>());
    if (s["seq"].get<std::uint64_t>() > 0) {
      EXPECT_NE(heard.find(heard_line(e)), std::string::npos) << heard_line(e);
    }
    if (!s["has_frame"].get<bool>()) continue;
    // The frame as played (world coordinates: the cell's camera has the identity pose), at its time.
    const double t = s["t"].get<double>();
    const SkeletonFrame* frame = nullptr;
    for (const SkeletonFrame& f : played.camera.frames)
      if (std::abs(f.timestamp - t) < 1e-6) frame = &f;
    ASSERT_NE(frame, nullptr) << "no played frame at " << t;
    for (Joint j : kAllJoints) {
      const Json& sensed = s["joints"][index(j)]["sensed"];
      if ((*frame)[j].missing()) {
        EXPECT_TRUE(sensed.is_null()) << joint_name(j) << " at " << t;
        continue;
      }
      ASSERT_FALSE(sensed.is_null()) << joint_name(j) << " at " << t;
      EXPECT_LE((point_of(sensed) - (*frame)[j].position).cwiseAbs().maxCoeff(), kJsonRounding_m) << joint_name(j) << " at " << t;
    }
    // The robot where its plan has it at that time (play sends the plan's joint states; watch
    // finds them on the schedule and the viewer draws the measured joints).
    const auto links = planned_links(cell.robot, cell.schedule, t);
    ASSERT_EQ(s["robot"].size(), links.size());
    for (std::size_t k = 0; k < links.size(); ++k) {
      EXPECT_LE((point_of(s["robot"][k]["a"]) - links[k].first).cwiseAbs().maxCoeff(), 2.0 * kJsonRounding_m) << k << " at " << t;
      EXPECT_LE((point_of(s["robot"][k]["b"]) - links[k].second).cwiseAbs().maxCoeff(), 2.0 * kJsonRounding_m) << k << " at " << t;
    }
    ++frames_shown;
    collisions_shown += s["reason"] == "collision predicted" ? 1 : 0;
  }
  EXPECT_GT(frames_shown, 10U);
  ::testing::Test::RecordProperty("snapshots", std::to_string(snapshots.size()));
  ::testing::Test::RecordProperty("snapshots_of_frames", std::to_string(frames_shown));
  ::testing::Test::RecordProperty("history_rows", std::to_string(rows));
  EXPECT_GT(collisions_shown, 0U);  // the collision watch stopped for was shown
  // After the sender went: the last snapshot is a heartbeat's `no data` stop.
  ASSERT_GT(snapshots.size(), while_playing);
  const Json& last = snapshots.back();
  EXPECT_FALSE(last["has_frame"].get<bool>());
  EXPECT_EQ(last["verdict"], "stop");
  EXPECT_EQ(last["reason"], "no data");
}

// Several people (issue 13): the two walkers' cell with a viewer, the walkers played. Every
// snapshot of a frame shows the cell's verdict of a cell line watch wrote, and each person seen on
// that frame with the skeleton of a frame play sent at that time (the scenario's deliveries: one
// per walker), two people apart.
TEST(WatchViewer, SeveralPeopleAreShownEachWithASkeletonPlaySentAndTheCellsVerdict) {
  test::TempDir dir;
  const std::filesystem::path cell_file = cell_with_viewer(dir.path(), "viewer: {port: 0, threads: 8}\n", kTwoWalkersCell);
  const Scenario played = load_scenario(kTwoWalkers);
  ASSERT_FALSE(played.camera_deliveries.empty());
  Program watch({"watch", cell_file.string(), "--input", udp(17590), "--output", udp(17591), "--events", (dir / "watch.events").string()},
                dir / "watch.out", dir / "watch.err");
  ASSERT_TRUE(watch.wait_for("watching")) << read_text(dir / "watch.err");
  const int port = viewer_port(read_text(dir / "watch.err"));
  ASSERT_GT(port, 0) << read_text(dir / "watch.err");
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(5, 0);
  const auto scene_answer = client.Get("/api/scene");
  ASSERT_TRUE(scene_answer && scene_answer->status == 200);
  const std::string run = std::to_string(Json::parse(scene_answer->body)["run"].get<std::uint64_t>());
  std::vector<Json> snapshots;
  std::uint64_t version = 0;
  std::atomic<bool> played_out{false};
  int play_status = -1;
  std::thread player([&] {
    Program play({"play", kTwoWalkers.string(), "--to", udp(17590)}, dir / "play.out", dir / "play.err");
    play_status = play.wait();
    played_out = true;
  });
  for (int i = 0; i < static_cast<int>(kProcessLimit_s * 40) && !played_out; ++i) {  // bounded: 25 ms apart
    const auto r = client.Get("/api/frame?after=" + std::to_string(version) + "&run=" + run);
    if (r && r->status == 200) {
      snapshots.push_back(Json::parse(r->body));
      version = snapshots.back()["version"].get<std::uint64_t>();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  player.join();
  ASSERT_EQ(play_status, 0) << read_text(dir / "play.err");
  watch.signal(SIGTERM);
  ASSERT_EQ(watch.wait(), 0) << read_text(dir / "watch.err");

  std::map<std::pair<std::uint64_t, double>, const Json*> cell_lines;
  const std::vector<Json> published = read_events(dir / "watch.events");
  for (const Json& e : published)
    if (e["kind"] == "cell") cell_lines[{e["seq"].get<std::uint64_t>(), e["t"].get<double>()}] = &e;
  ASSERT_FALSE(cell_lines.empty());
  std::size_t frames_shown = 0, two_seen = 0;
  for (const Json& s : snapshots) {
    if (!s["has_frame"].get<bool>()) continue;
    ASSERT_EQ(s["schema"], 2) << s.dump().substr(0, 200);
    const auto line = cell_lines.find({s["seq"].get<std::uint64_t>(), s["t"].get<double>()});
    ASSERT_NE(line, cell_lines.end()) << "the viewer showed seq " << s["seq"] << " at " << s["t"] << ", a cell line watch never wrote";
    EXPECT_EQ(s["verdict"], (*line->second)["verdict"]);
    EXPECT_EQ(s["reason"], (*line->second)["reason"]);
    EXPECT_EQ(s["speed_scale"].get<double>(), (*line->second)["speed_scale"].get<double>());
    ++frames_shown;
    const double t = s["t"].get<double>();
    std::vector<const SkeletonFrame*> sent;  // the frames play sent captured at t: one per walker
    for (const CameraDelivery& d : played.camera_deliveries)
      if (std::abs(d.frame.timestamp - t) < 1e-6) sent.push_back(&d.frame);
    ASSERT_FALSE(sent.empty()) << "no played frame at " << t;
    std::vector<const SkeletonFrame*> matched;
    for (const Json& person : s["people"]) {
      if (std::abs(person["t"].get<double>() - t) > 1e-6) continue;  // not seen on this frame: its last one is shown
      const SkeletonFrame* same = nullptr;
      for (const SkeletonFrame* f : sent) {
        bool all = true;
        for (Joint j : kAllJoints) {
          const Json& sensed = person["joints"][index(j)]["sensed"];
          all = all && ((*f)[j].missing() ? sensed.is_null()
                                          : !sensed.is_null() && (point_of(sensed) - (*f)[j].position).cwiseAbs().maxCoeff() <= kJsonRounding_m);
        }
        if (all) same = f;
      }
      ASSERT_NE(same, nullptr) << "person " << person["person"] << " at " << t << " shows no skeleton play sent then";
      matched.push_back(same);
    }
    if (matched.size() == 2) {
      EXPECT_NE(matched[0], matched[1]) << "two people shown with one skeleton at " << t;
      ++two_seen;
    }
  }
  ::testing::Test::RecordProperty("snapshots_of_frames", std::to_string(frames_shown));
  ::testing::Test::RecordProperty("snapshots_with_both_walkers", std::to_string(two_seen));
  // The page gets few frames of two people: the feed captures one every 0.1 s while watched, but a
  // read completes the snapshot (every person's sweep) on the reader's thread, and reads came about
  // a second apart (polling /api/frame every 25 ms during `run --realtime --viewer` of the two
  // walkers: 5 versions in 5 s); the walk lasts 2.6 s.
  EXPECT_GE(frames_shown, 1U);
  EXPECT_GE(two_seen, 1U);
}

}  // namespace
}  // namespace sweepwatch
