#include "demo.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include "sweepwatch/io/ply.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"
#include "sweepwatch/viewer/live_feed.hpp"
#include "sweepwatch/viewer/run_report.hpp"
#include "sweepwatch/viewer/viewer_server.hpp"

namespace sweepwatch::app {
namespace {

GroundTruth truth_of(const Scenario& s) { return ground_truth(s.human, s.robot, s.schedule, s.t_begin, s.t_end); }

std::string describe_truth(const GroundTruth& gt) {
  char buf[160];
  if (gt.collides()) {
    const ContactInterval& c = gt.contacts.front();
    std::snprintf(buf, sizeof buf, "contact at %.3f s (%s, link %zu)", c.begin_s, std::string(body_part_name(c.body_part)).c_str(),
                  c.link + 1);
  } else {
    std::snprintf(buf, sizeof buf, "no contact (closest %.3f m at %.3f s)", gt.min_distance_m, gt.min_distance_time_s);
  }
  return buf;
}

// Progress on a terminal: one line, rewritten.
class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled)
      : label_(std::move(label)), total_(total), enabled_(enabled && isatty(STDERR_FILENO)) {}
  void update(std::size_t done) {
    if (!enabled_ || (done % 25 != 0 && done != total_)) return;
    std::fprintf(stderr, "\r%s: frame %zu / %zu", label_.c_str(), done, total_);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  std::string label_;
  std::size_t total_;
  bool enabled_;
};

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) { g_interrupted = true; }

// The live viewer of one scenario: its feed (published after every event) and its server.
class LiveView {
 public:
  // The feed is made first (it coarsens the robot's sweep, sizes its buffers): a server being
  // replaced is down only while the new one binds.
  LiveView(std::unique_ptr<viewer::LiveFeed> feed, const ViewerArgs& a) : feed_(std::move(feed)), server_(*feed_, {a.host, a.port}) {
    std::fprintf(stderr, "sweepwatch viewer: %s (%s)\n", server_.url().c_str(), feed_->scene().scenario.c_str());
    if (a.host != "127.0.0.1" && a.host != "::1" && a.host != "localhost")
      spdlog::warn("the viewer listens on {}: anyone who can reach this address can watch (it serves no files, takes no commands)",
                   a.host);
  }
  void publish(const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) { feed_->publish(e, m, input); }
  [[nodiscard]] int port() const { return server_.port(); }
  // Keeps serving after the run: `seconds` < 0 until SIGINT / SIGTERM.
  void hold(double seconds) const {
    feed_->flush();  // the run's last verdict, whatever hand-overs a busy reader made the monitor skip
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    if (seconds < 0) std::fprintf(stderr, "sweepwatch viewer: run finished; serving until interrupted (Ctrl-C)\n");
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!g_interrupted && (seconds < 0 || std::chrono::steady_clock::now() < until))
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

 private:
  std::unique_ptr<viewer::LiveFeed> feed_;
  viewer::ViewerServer server_;
};

// The paper's Table II layout: one row per run, mean / std of each submodule, then its mean row.
std::string format_table_ii(const std::vector<std::pair<std::string, TimingSummary>>& rows) {
  std::string s;
  char buf[320];
  std::snprintf(buf, sizeof buf, "%-36s %15s %15s %15s %15s %15s %9s\n", "run", "curves", "sweep", "check", "total raw",
                "total no outl.", "rejected");
  s += buf;
  auto cell = [](const TimingStats& t) {
    char c[32];
    std::snprintf(c, sizeof c, "%6.3f / %6.3f", t.mean, t.stddev);
    return std::string(c);
  };
  for (const auto& [name, t] : rows) {
    std::snprintf(buf, sizeof buf, "%-36s %15s %15s %15s %15s %15s %9zu\n", name.c_str(), cell(t.curves).c_str(), cell(t.sweep).c_str(),
                  cell(t.check).c_str(), cell(t.total).c_str(), cell(t.total_without_outliers).c_str(), t.frames_rejected);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "%-36s %15s %15s %15s %15s %15s %9s\n", "paper (Table II mean)", " 1.33 /  2.72", " 1.45 /  3.04",
                " 5.60 /  4.55", "14.08 / 61.53", " 8.56 /  4.94", "-");
  s += buf;
  return s;
}

}  // namespace

int print_truth(const std::string& path) {
  const Scenario s = load_scenario(path);
  const GroundTruth gt = truth_of(s);
  std::cout << s.name << ": " << describe_truth(gt) << "\n";
  for (const ContactInterval& c : gt.contacts)
    std::printf("  contact %.3f - %.3f s: %s, link %zu\n", c.begin_s, c.end_s, std::string(body_part_name(c.body_part)).c_str(), c.link + 1);
  return 0;
}

int run_scenario(const RunArgs& a) {
  const Scenario s = load_scenario(a.scenario);
  spdlog::info("scenario {}: {} camera frames at {} Hz, {} robot tasks", s.name, s.camera.frames.size(), s.camera_rate_hz,
               s.schedule.size());
  const SweptVolume robot = a.robot_sweep.empty() ? sweep_schedule(s) : cached_schedule_sweep(s, a.robot_sweep);
  spdlog::info("robot sweep: {} voxels", robot.voxel_count());
  std::ofstream events_file;
  std::ofstream timing_file;
  ReplayOptions o;
  o.realtime = a.realtime;
  if (a.events == "-") {
    o.events = &std::cout;
  } else if (!a.events.empty()) {
    events_file.open(a.events);
    o.events = &events_file;
  }
  if (!a.timing_csv.empty()) {
    timing_file.open(a.timing_csv);
    o.timing_csv = &timing_file;
  }
  Progress progress(s.name, s.camera.frames.size(), a.progress && a.events != "-");
  std::size_t frames = 0;
  std::optional<LiveView> view;
  if (a.viewer.enabled) view.emplace(std::make_unique<viewer::LiveFeed>(s, robot), a.viewer);
  std::optional<viewer::RunRecorder> recorder;
  if (!a.report.empty()) recorder.emplace(s, robot);
  o.on_event = [&](const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    if (e.has_frame) progress.update(++frames);
    if (view) view->publish(e, m, input);
    if (recorder) recorder->record(e, m, input);
  };
  const ReplaySummary r = replay(s, robot, o);
  if (recorder) {
    recorder->write(a.report);
    spdlog::info("wrote run report {} ({} keyframes)", a.report, recorder->keyframes());
  }
  std::ostream& out = a.events == "-" ? std::cerr : std::cout;
  out << s.name << ": " << r.frames << " frames, " << r.frames_accepted << " accepted, " << r.stops << " stop, " << r.warnings
      << " warning events\n";
  if (r.first_stop_s) out << "first stop for a predicted collision at " << *r.first_stop_s << " s\n";
  out << format_timing_summary(r.timing);
  if (!a.report.empty()) out << "run report: " << a.report << "\n";
  out.flush();
  if (view) view->hold(a.viewer.hold_s);
  return 0;
}

int run_demo(const std::filesystem::path& dir, const std::filesystem::path& output, const ViewerArgs& viewer_args_in) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << "error: no scenarios (*.yaml) in " << dir << "\n";
    return 2;
  }
  std::filesystem::create_directories(output);
  ViewerArgs viewer_args = viewer_args_in;
  const auto wall0 = std::chrono::steady_clock::now();
  std::ostringstream md;
  md << "# sweepwatch demo\n\n| scenario | ground truth | first stop (predicted contact) | lead before contact | warnings | "
        "frames (rejected) | outcome |\n|---|---|---|---|---|---|---|\n";
  std::vector<std::pair<std::string, TimingSummary>> tables;
  int missed = 0;
  std::printf("%-36s %-44s %-26s %-10s %s\n", "scenario", "ground truth (capsules, 2 ms)", "first stop (pred. contact)", "lead", "outcome");
  // The scenario being served and what its feed refers to: kept until the next one is ready, so
  // that a watching page sees no gap between scenarios (only the server's swap, microseconds).
  std::unique_ptr<const Scenario> served_scenario;
  std::unique_ptr<const SweptVolume> served_robot;
  std::optional<LiveView> view;
  for (const auto& file : files) {
    auto scenario = std::make_unique<const Scenario>(load_scenario(file));
    const Scenario& s = *scenario;
    const GroundTruth gt = truth_of(s);
    auto robot_sweep = std::make_unique<const SweptVolume>(sweep_schedule(s));
    const SweptVolume& robot = *robot_sweep;
    for (const char* stale : {".collision-human.ply", ".collision-robot.ply"}) std::filesystem::remove(output / (s.name + stale));
    std::ofstream events(output / (s.name + ".events.jsonl"));
    std::ofstream timing(output / (s.name + ".timing.csv"));
    ReplayOptions o;
    o.events = &events;
    o.timing_csv = &timing;
    o.realtime = viewer_args.enabled;  // watched live: at the camera's pace
    if (viewer_args.enabled) {
      auto feed = std::make_unique<viewer::LiveFeed>(s, robot);
      view.reset();  // frees the port; the previous scenario outlives its feed
      view.emplace(std::move(feed), viewer_args);
      viewer_args.port = view->port();  // the next scenario is served on the same port
      served_scenario = std::move(scenario);
      served_robot = std::move(robot_sweep);
    }
    viewer::RunRecorder recorder(s, robot);
    bool saved = false;
    std::vector<VoxelKey> colliding;
    colliding.reserve(1 << 16);
    Progress progress(s.name, s.camera.frames.size(), true);
    std::size_t frames = 0;
    o.on_event = [&](const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
      if (e.has_frame) progress.update(++frames);
      if (view) view->publish(e, m, input);
      recorder.record(e, m, input);
      if (saved || e.verdict != Verdict::Stop || e.reason != VerdictReason::CollisionPredicted) return;
      // The first predicted collision: the human sweep (collisions red) and the robot's sweep
      // over the same window, for Figs 8–10.
      saved = true;
      const CollisionChecker checker(m.settings().grid_spacing_m, m.settings().collision);
      CollisionResult r;
      checker.check(m.human_sweep(), robot, r, &colliding);
      write_sweep_ply(output / (s.name + ".collision-human.ply"), m.human_sweep(), &colliding);
      write_sweep_ply(output / (s.name + ".collision-robot.ply"), slice_in_time(robot, e.window_begin_s, e.window_end_s));
    };
    const ReplaySummary r = replay(s, robot, o);
    recorder.write(output / (s.name + ".html"));
    if (view) view->hold(1.0);  // a moment to see the end before the next scenario
    std::string stop = "none";
    std::string lead = "-";
    std::string outcome;
    char buf[160];
    if (r.first_stop_s) {
      std::snprintf(buf, sizeof buf, "%.3f s (%.3f s)", *r.first_stop_s, r.first_predicted_contact_s.value_or(0.0));
      stop = buf;
    }
    if (gt.collides()) {
      const bool in_time = r.first_stop_s && *r.first_stop_s < gt.first_contact();
      if (r.first_stop_s) {
        std::snprintf(buf, sizeof buf, "%.3f s", gt.first_contact() - *r.first_stop_s);
        lead = buf;
      }
      outcome = in_time ? "collision predicted in time" : "MISSED: no stop before contact";
      missed += in_time ? 0 : 1;
    } else {
      outcome = r.first_stop_s ? "false alarm: stop without contact" : "clear, as it should be";
    }
    std::printf("%-36s %-44s %-26s %-10s %s\n", s.name.c_str(), describe_truth(gt).c_str(), stop.c_str(), lead.c_str(), outcome.c_str());
    md << "| " << s.name << " | " << describe_truth(gt) << " | " << stop << " | " << lead << " | " << r.warnings << " | " << r.frames
       << " (" << r.frames - r.frames_accepted << ") | " << outcome << " |\n";
    tables.emplace_back(s.name, r.timing);
  }
  const std::string table = format_table_ii(tables);
  std::printf("\nTable II (ms per frame, mean / std; the paper's mean row last):\n%s", table.c_str());
  md << "\n## Table II (ms per frame, mean / std)\n\n```\n" << table << "```\n";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  md << "\nA run report per scenario (`*.html`: the 3D view scrubbable along time, timing and verdict plots; opens from disk), "
        "events (`*.events.jsonl`), per-frame timings (`*.timing.csv`) and, for every scenario with a predicted collision, "
        "the human sweep at that moment with the colliding voxels in red (`*.collision-human.ply`) and the robot's sweep over the "
        "same window (`*.collision-robot.ply`) are beside this file.\n";
  std::ofstream(output / "summary.md") << md.str();
  std::printf("\nwrote HTML run reports, events, timings, PLY sweeps and summary.md to %s (%.1f s)\n", output.string().c_str(), seconds);
  return missed > 0 ? 3 : 0;
}

}  // namespace sweepwatch::app

#include <map>

#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/io/bvh.hpp"

namespace sweepwatch::app {

int run_eval(const std::filesystem::path& suite_file, const std::filesystem::path& output, const std::filesystem::path& standing_clip,
             bool html_reports) {
  const Suite suite = load_suite(suite_file);
  const std::filesystem::path reports = output / "reports";
  if (html_reports) std::filesystem::create_directories(reports);
  const auto wall0 = std::chrono::steady_clock::now();
  std::map<std::string, SweptVolume> robots;  // one robot sweep per scenario file
  std::vector<RunMetrics> runs;
  const bool tty = isatty(STDERR_FILENO) != 0;
  for (std::size_t i = 0; i < suite.runs.size(); ++i) {
    const SuiteRun& run = suite.runs[i];
    if (tty) std::fprintf(stderr, "\r[%zu/%zu] %-70s", i + 1, suite.runs.size(), run.name.c_str());
    Scenario s = load_scenario(run.scenario);
    s.name = run.name;
    if (run.tracker.model) {
      TrackerModel m = *run.tracker.model;
      m.rate_hz = s.camera_rate_hz;
      m.seed = run.seed;
      s.tracker = m;
    }
    place_human(s, Eigen::Isometry3d(Eigen::Translation3d(run.offset_m.x(), run.offset_m.y(), 0.0)));
    auto it = robots.find(run.scenario.string());
    if (it == robots.end()) it = robots.emplace(run.scenario.string(), sweep_schedule(s)).first;
    if (html_reports) {
      viewer::RunRecorder recorder(s, it->second);
      runs.push_back(evaluate_run(s, it->second, [&](const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
        recorder.record(e, m, input);
      }));
      recorder.write(reports / (run.name + ".html"));
    } else {
      runs.push_back(evaluate_run(s, it->second));
    }
    spdlog::info("{}: contact {} stop {}", run.name, runs.back().true_contact, runs.back().first_stop_s.value_or(-1.0));
  }
  if (tty) std::fprintf(stderr, "\n");
  std::optional<std::array<DitherResult, kDitherPoints>> dither;
  if (suite.dither) {
    const Scenario base = load_scenario(suite.runs.front().scenario);
    const Recording standing = read_bvh(standing_clip);
    dither = dither_test(base, standing, suite.dither_runs, [&](std::size_t done, std::size_t total) {
      if (tty) std::fprintf(stderr, "\rdither test: %zu / %zu runs", done, total);
    });
    if (tty) std::fprintf(stderr, "\n");
  }
  const std::string md = write_report(output, suite.name, runs, dither);
  std::cout << md;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("\nwrote report.md, runs.csv, dither.csv, plots%s to %s (%zu runs, %.1f s)\n", html_reports ? " and reports/*.html" : "",
              output.string().c_str(), runs.size(), seconds);
  return 0;
}

}  // namespace sweepwatch::app
