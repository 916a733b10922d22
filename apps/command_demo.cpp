// sweepwatch demo: every bundled scenario through the monitor beside its ground truth — the
// outcome of each, Table II, events, timings, PLY sweeps of the colliding moments, run reports.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "live_view.hpp"
#include "progress.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/io/ply.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/scenario/timing_summary.hpp"
#include "sweepwatch/sim/ground_truth.hpp"
#include "sweepwatch/viewer/run_report.hpp"
#include "viewer_options.hpp"

namespace sweepwatch::app {
namespace {

struct DemoArgs {
  std::string scenarios = SWEEPWATCH_SCENARIO_DIR;
  std::string output = "sweepwatch-demo";
  bool open_loop = false;  // the robot runs its plan instead of following the monitor
  ViewerArgs viewer;
};

// Writes what the monitor saw at the run's first predicted collision, for Figs 8–10: the human
// sweep (colliding voxels red) and the robot's sweep over the same window. `colliding` is
// scratch space with the capacity to keep.
void write_collision_plys(const std::filesystem::path& output, const std::string& name, const MonitorEvent& e, const Monitor& m,
                          const SweptVolume& robot, std::vector<VoxelKey>& colliding) {
  const CollisionChecker checker(m.settings().grid_spacing_m, m.settings().collision);
  SweptVolume human(m.settings().grid_spacing_m);  // the whole window: the monitor swept only the part near the robot
  if (m.full_human_sweep(human) != SweepStatus::Ok) return;
  CollisionResult r;
  colliding.clear();  // the check appends, while the capacity lasts
  if (checker.check(human, robot, r, &colliding) != CheckStatus::Ok) return;
  write_sweep_ply(output / (name + ".collision-human.ply"), human, &colliding);
  write_sweep_ply(output / (name + ".collision-robot.ply"), slice_in_time(robot, e.window_begin_s, e.window_end_s));
}

// Closed loop the robot follows the monitor, so a contact it prevented leaves no contact in the
// ground truth of its actual motion: what counts is whether it touched anyone while moving.
const char* closed_loop_outcome(const RunMetrics& r) {
  if (r.robot.contacts_moving > 0) return "CONTACT WHILE THE ROBOT MOVED";
  if (r.robot.contacts_stopped > 0) return "touched only while the robot was stopped";
  return r.first_stop_s ? "no contact (stopped)" : "no contact";
}

// Runs every *.yaml in `scenarios`; returns 3 when a true contact was missed (open loop) or came
// while the robot moved (closed loop).
int run_demo(const DemoArgs& a) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(a.scenarios))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(a.scenarios, 0, "", "no scenarios (*.yaml)");
  const std::filesystem::path output = a.output;
  std::filesystem::create_directories(output);
  ViewerArgs viewer_args = a.viewer;
  const auto wall0 = std::chrono::steady_clock::now();
  std::ostringstream md;
  md << "# sweepwatch demo\n\n" << (a.open_loop ? "Open loop: the robot runs its plan.\n\n" : "Closed loop: the robot follows the monitor; the ground truth is its actual motion's.\n\n")
     << "| scenario | ground truth | first stop (predicted contact) | lead before contact | slow frames | frames (rejected) | productivity | "
        "outcome |\n|---|---|---|---|---|---|---|---|\n";
  std::vector<std::pair<std::string, TimingSummary>> tables;
  int missed = 0;
  std::printf("%s\n%-36s %-44s %-26s %-10s %-7s %s\n", a.open_loop ? "open loop: the robot runs its plan" : "closed loop: the robot follows the monitor",
              "scenario", "ground truth (capsules, 2 ms)", "first stop (pred. contact)", "lead", "product.", "outcome");
  // The scenario being served and what its feed refers to: kept until the next one is ready, so
  // that a watching page sees no gap between scenarios (only the server's swap, microseconds).
  std::unique_ptr<const Scenario> served_scenario;
  std::unique_ptr<const SweptVolume> served_robot;
  std::optional<LiveView> view;
  std::vector<VoxelKey> colliding;
  colliding.reserve(1 << 16);
  for (const auto& file : files) {
    auto scenario = std::make_unique<const Scenario>(load_scenario(file));
    const Scenario& s = *scenario;
    const GroundTruth gt = scenario_ground_truth(s);
    auto robot_sweep = std::make_unique<const SweptVolume>(sweep_schedule(s));
    const SweptVolume& robot = *robot_sweep;
    for (const char* stale : {".collision-human.ply", ".collision-robot.ply"}) std::filesystem::remove(output / (s.name + stale));
    std::ofstream events(output / (s.name + ".events.jsonl"));
    std::ofstream timing(output / (s.name + ".timing.csv"));
    ReplayOptions o;
    o.events = &events;
    o.timing_csv = &timing;
    o.realtime = viewer_args.enabled;  // watched live: at the camera's pace
    o.closed_loop = !a.open_loop;
    if (viewer_args.enabled) {
      auto feed = std::make_unique<viewer::LiveFeed>(s, robot);
      view.reset();  // frees the port; the previous scenario outlives its feed
      view.emplace(std::move(feed), viewer_args);
      viewer_args.server.port = view->port();  // the next scenario is served on the same port
      served_scenario = std::move(scenario);
      served_robot = std::move(robot_sweep);
    }
    viewer::RunRecorder recorder(s, robot);
    std::optional<double> predicted_contact_s;  // the contact the first stop predicted
    Progress progress(s.name, "frame", s.camera.frames.size(), 25);
    std::size_t frames = 0;
    o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
      if (view) view->publish_cell(c, people);
      recorder.record_cell(c, viewer::expected_people(people));
    };
    o.on_person_event = [&](std::size_t person, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
      if (e.has_frame) progress.update(++frames);
      if (view) view->publish(person, e, m, input);
      recorder.record_person(person, e, m, input);
      if (predicted_contact_s || e.verdict != Verdict::Stop || e.reason != VerdictReason::CollisionPredicted) return;
      predicted_contact_s = e.collision.time;
      write_collision_plys(output, s.name, e, m, robot, colliding);
    };
    const RunMetrics r = evaluate_run(s, gt, robot, o);  // closed loop: r.truth is the actual robot's
    recorder.write(output / (s.name + ".html"));
    if (view) view->hold(1.0);  // a moment to see the end before the next scenario
    const std::string stop = r.first_stop_s ? format_fixed(*r.first_stop_s, 3) + " s (" + format_fixed(predicted_contact_s.value_or(0.0), 3) + " s)"
                                            : "none";
    const std::string lead = r.true_contact && r.first_stop_s ? format_fixed(r.lead_time_s, 3) + " s" : "-";
    const char* outcome = a.open_loop ? to_string(r.outcome) : closed_loop_outcome(r);
    missed += (a.open_loop ? r.outcome == RunOutcome::Missed : r.robot.contacts_moving > 0) ? 1 : 0;
    std::printf("%-36s %-44s %-26s %-10s %-7s %s\n", s.name.c_str(), describe_truth(r.truth).c_str(), stop.c_str(), lead.c_str(),
                format_fixed(r.robot.productivity, 3).c_str(), outcome);
    md << "| " << s.name << " | " << describe_truth(r.truth) << " | " << stop << " | " << lead << " | " << r.slow_frames << " | " << r.frames
       << " (" << r.frames_rejected << ") | " << format_fixed(r.robot.productivity, 3) << " | " << outcome << " |\n";
    tables.emplace_back(s.name, r.timing);
  }
  const std::string table = format_timing_table(tables);
  std::printf("\nTable II (ms per frame, mean / std; the paper's mean row last):\n%s", table.c_str());
  md << "\n## Table II (ms per frame, mean / std)\n\n```\n" << table << "```\n";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  md << "\nA run report per scenario (`*.html`: the 3D view scrubbable along time, timing and verdict plots; opens from disk), "
        "events (`*.events.jsonl`), per-frame timings (`*.timing.csv`) and, for every scenario with a predicted collision, "
        "the human sweep at that moment with the colliding voxels in red (`*.collision-human.ply`) and the robot's sweep over the "
        "same window (`*.collision-robot.ply`) are beside this file.\n";
  std::ofstream(output / "summary.md") << md.str();
  std::printf("\nwrote HTML run reports, events, timings, PLY sweeps and summary.md to %s (%s s)\n", output.string().c_str(),
              format_fixed(seconds, 1).c_str());
  return missed > 0 ? 3 : 0;
}

}  // namespace

Command add_demo_command(CLI::App& program) {
  auto a = std::make_shared<DemoArgs>();
  CLI::App* cmd = program.add_subcommand("demo", "run the bundled scenarios: predicted collisions, true contacts, Table II");
  cmd->add_option("--scenarios", a->scenarios, "folder of scenarios")->capture_default_str()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", a->output, "output folder")->capture_default_str();
  cmd->add_flag("--open-loop", a->open_loop, "the simulated robot runs its plan whatever the monitor says (default: it follows the speed scale)");
  add_viewer_options(*cmd, a->viewer);
  return {cmd, [a] { return run_demo(*a); }};
}

}  // namespace sweepwatch::app
