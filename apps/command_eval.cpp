// sweepwatch eval SUITE: an evaluation suite against ground truth and the dither test, written as
// a report (Markdown, CSV, SVG plots) and, per run, an HTML run report.

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "command.hpp"
#include "progress.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/io/bvh.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/viewer/run_report.hpp"

namespace sweepwatch::app {
namespace {

struct EvalArgs {
  std::string suite;
  std::string output = "sweepwatch-eval";
  std::string standing_clip = std::string(SWEEPWATCH_SCENARIO_DIR) + "/../data/mocap/cmu/79_13.bvh";
  bool no_reports = false;
};

int run_eval(const EvalArgs& a) {
  const Suite suite = load_suite(a.suite);
  const std::filesystem::path reports = std::filesystem::path(a.output) / "reports";
  if (!a.no_reports) std::filesystem::create_directories(reports);
  const auto wall0 = std::chrono::steady_clock::now();
  std::map<std::string, SweptVolume> robots;  // one robot sweep per scenario file
  std::vector<RunMetrics> runs;
  Progress progress("eval", "run", suite.runs.size());
  for (const SuiteRun& run : suite.runs) {
    progress.update(runs.size(), run.name);
    const Scenario s = load_suite_run(run);
    auto it = robots.find(run.scenario.string());
    if (it == robots.end()) it = robots.emplace(run.scenario.string(), sweep_schedule(s)).first;
    // Each run twice: the open loop (the robot runs its plan: the figures as before) and the closed
    // loop beside it (the robot follows the monitor); the HTML report is the closed loop's.
    std::optional<viewer::RunRecorder> recorder;
    EventCallback record;
    if (!a.no_reports) {
      recorder.emplace(s, it->second);
      record = [&](const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) { recorder->record(e, m, input); };
    }
    runs.push_back(evaluate_suite_run(s, it->second, record));
    if (recorder) recorder->write(reports / (run.name + ".html"));
    spdlog::info("{}: contact {} stop {}", run.name, runs.back().true_contact, runs.back().first_stop_s.value_or(-1.0));
  }
  progress.update(runs.size());
  std::vector<DitherRun> dither;
  if (suite.dither) {
    Scenario base = load_scenario(suite.runs.front().scenario);
    if (suite.plausibility) base.monitor.plausibility = *suite.plausibility;
    const Recording standing = read_bvh(a.standing_clip);
    const std::size_t per_variant = kDitherPoints * suite.dither_runs;
    Progress dither_progress("dither test", "run", per_variant * suite.dither_variants.size());
    for (const DitherVariant& v : suite.dither_variants) {
      const std::size_t before = per_variant * dither.size();
      dither.push_back({v, dither_test(base, standing, suite.dither_runs,
                                       [&](std::size_t done, std::size_t) { dither_progress.update(before + done); }, v,
                                       suite.dither_approach_from_m)});
    }
  }
  std::cout << write_report(a.output, suite.name, runs, dither);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("\nwrote report.md, runs.csv, dither.csv, plots%s to %s (%zu runs, %s s)\n", a.no_reports ? "" : " and reports/*.html",
              a.output.c_str(), runs.size(), format_fixed(seconds, 1).c_str());
  return 0;
}

}  // namespace

Command add_eval_command(CLI::App& program) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = program.add_subcommand("eval", "run an evaluation suite against ground truth and write a report (Markdown, CSV, SVG plots)");
  cmd->add_option("SUITE", a->suite, "suite file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", a->output, "report folder")->capture_default_str();
  cmd->add_option("--standing-clip", a->standing_clip, "BVH whose first frame is the dither test's standing pose")->check(CLI::ExistingFile);
  cmd->add_flag("--no-reports", a->no_reports, "skip the HTML run report of every run (reports/*.html, ~2 MB each)");
  return {cmd, [a] { return run_eval(*a); }};
}

}  // namespace sweepwatch::app
