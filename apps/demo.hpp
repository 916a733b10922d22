#pragma once
// `sweepwatch run`, `truth` and `demo`: scenarios through the monitor, beside the ground truth.

#include <filesystem>
#include <string>

namespace sweepwatch::app {

/// The live viewer (`--viewer`): served while the replay runs, and `hold_s` after it ends
/// (negative: until interrupted).
struct ViewerArgs {
  bool enabled = false;
  std::string host = "127.0.0.1";
  int port = 8765;
  double hold_s = -1.0;
};

struct RunArgs {
  std::string scenario;
  std::string events;      // JSON Lines events, "-" = stdout
  std::string timing_csv;
  std::string robot_sweep;  // cache file: loaded when it matches, written when absent
  std::string report;       // HTML run report to write
  bool realtime = false;
  bool progress = true;
  ViewerArgs viewer;
};

int run_scenario(const RunArgs& args);
int print_truth(const std::string& scenario);
/// Runs every *.yaml in `scenarios`, writes events, timings, PLY sweeps of the colliding moments,
/// an HTML report per scenario and summary.md into `output`. With the viewer, in real time.
/// Returns 3 when a true contact was not predicted before it.
int run_demo(const std::filesystem::path& scenarios, const std::filesystem::path& output, const ViewerArgs& viewer);

}  // namespace sweepwatch::app

namespace sweepwatch::app {
/// Runs an evaluation suite (and the dither test) and writes the report into `output`, with an
/// HTML run report per run in output/reports when `html_reports`.
int run_eval(const std::filesystem::path& suite, const std::filesystem::path& output, const std::filesystem::path& standing_clip,
             bool html_reports);
}  // namespace sweepwatch::app
