// sweepwatch run SCENARIO: one scenario through the monitor — events, timings, Table II summary,
// optionally the live viewer and an HTML run report.

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

#include "command.hpp"
#include "live_view.hpp"
#include "progress.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/viewer/run_report.hpp"
#include "viewer_options.hpp"

namespace sweepwatch::app {
namespace {

struct RunArgs {
  std::string scenario;
  std::string events;       // JSON Lines events, "-" = stdout
  std::string timing_csv;
  std::string robot_sweep;  // cache file: loaded when it matches, written when absent
  std::string report;       // HTML run report to write
  bool realtime = false;
  bool open_loop = false;   // the robot runs its plan instead of following the monitor
  bool measured_robot = false;  // closed loop: checked against any command, as watch checks a measured robot
  ViewerArgs viewer;
};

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
  o.closed_loop = !a.open_loop;
  o.robot_obeys_verdicts = !a.measured_robot;
  if (a.events == "-") {
    o.events = &std::cout;
  } else if (!a.events.empty()) {
    events_file.open(a.events);
    if (!events_file) throw InputError(a.events, 0, "--events", "cannot open for writing");
    o.events = &events_file;
  }
  if (!a.timing_csv.empty()) {
    timing_file.open(a.timing_csv);
    if (!timing_file) throw InputError(a.timing_csv, 0, "--timing", "cannot open for writing");
    o.timing_csv = &timing_file;
  }
  Progress progress(s.name, "frame", s.camera.frames.size(), 25, a.events != "-");
  std::size_t frames = 0;
  std::optional<LiveView> view;
  if (a.viewer.enabled) view.emplace(std::make_unique<viewer::LiveFeed>(s, robot), a.viewer);
  std::optional<viewer::RunRecorder> recorder;
  if (!a.report.empty()) recorder.emplace(s, robot);
  // Every person's event and then the cell's verdict: the viewer and the report show every person.
  o.on_person_event = [&](std::size_t person, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    if (e.has_frame) progress.update(++frames);
    if (view) view->publish(person, e, m, input);
    if (recorder) recorder->record_person(person, e, m, input);
  };
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    if (view) view->publish_cell(c, people);
    if (recorder) recorder->record_cell(c, viewer::expected_people(people));
  };
  const ReplaySummary r = replay(s, robot, o);
  if (recorder) {
    recorder->write(a.report);
    spdlog::info("wrote run report {} ({} keyframes)", a.report, recorder->keyframes());
  }
  std::ostream& out = a.events == "-" ? std::cerr : std::cout;
  out << s.name << ": " << r.frames << " frames, " << r.frames_accepted << " accepted, " << r.stops << " stop, " << r.slows
      << " slow events\n";
  if (r.wild_joints_dropped + r.joints_dropped_beyond > 0)
    out << "per-joint plausibility: " << r.wild_joints_dropped << " wild joints dropped, " << r.joints_dropped_beyond
        << " beyond them\n";
  if (r.first_stop_s) out << "first stop for a predicted collision at " << format_fixed(*r.first_stop_s, 3) << " s\n";
  out << format_timing_summary(r.timing);
  if (!a.report.empty()) out << "run report: " << a.report << "\n";
  out.flush();
  if (view) view->hold(a.viewer.hold_s);
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& program) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = program.add_subcommand("run", "replay a scenario through the monitor: verdict per frame, Table II summary");
  cmd->add_option("SCENARIO", a->scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--events", a->events, "write events as JSON Lines to this file ('-': standard output)");
  cmd->add_option("--timing", a->timing_csv, "write per-frame milliseconds per submodule (CSV)");
  cmd->add_flag("--realtime", a->realtime, "feed frames at their recorded times instead of as fast as possible");
  cmd->add_flag("--open-loop", a->open_loop, "the simulated robot runs its plan whatever the monitor says (default: it follows the speed scale)");
  cmd->add_flag("--measured-robot", a->measured_robot,
                "closed loop: the monitor checks the robot against any command, as watch does a measured robot (default: it knows the robot obeys at once)");
  cmd->add_option("--robot-sweep", a->robot_sweep, "robot sweep cache: loaded when it matches the scenario, written when absent, refused otherwise");
  cmd->add_option("--report", a->report, "write a self-contained HTML report of the run (3D view along time, plots)");
  add_viewer_options(*cmd, a->viewer);
  return {cmd, [a] { return run_scenario(*a); }};
}

}  // namespace sweepwatch::app
