// sweepwatch command line program: inspect, convert and calibrate skeleton recordings.

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>

#include "demo.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/io/ply.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/robot/robot_sweep_cache.hpp"
#include "sweepwatch/io/inspection.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"
#include "sweepwatch/io/source.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/calibration.hpp"

namespace sw = sweepwatch;

namespace {

// Options every command that reads a skeleton source accepts.
struct SourceArgs {
  std::string path;
  std::optional<double> rate_hz;
  double unit_m = 1.0;
  std::optional<double> bvh_scale;
  bool bvh_keep_first = false;
  bool bvh_drop_first = false;

  void add_to(CLI::App& cmd, const std::string& name, const std::string& what) {
    cmd.add_option(name, path, what)->required();
    cmd.add_option("--rate", rate_hz, "frame rate in Hz, for formats without timestamps (OpenPose, COCO-17, upper-body text)")
        ->check(CLI::PositiveNumber);
    cmd.add_option("--unit", unit_m, "metres per file unit for OpenPose / COCO-17 (0.001 for millimetres)")->check(CLI::PositiveNumber);
    cmd.add_option("--bvh-scale", bvh_scale, "metres per BVH unit (default: CMU 0.056444, bvh11 1.0)")->check(CLI::PositiveNumber);
    auto* keep = cmd.add_flag("--bvh-keep-first", bvh_keep_first, "keep the first BVH frame (default for bvh11)");
    cmd.add_flag("--bvh-drop-first", bvh_drop_first, "drop the first BVH frame, an added T-pose (default for CMU)")->excludes(keep);
  }

  [[nodiscard]] sw::Recording read() const {
    sw::SourceOptions o;
    o.rate_hz = rate_hz;
    o.unit_m = unit_m;
    o.bvh_scale = bvh_scale;
    if (bvh_keep_first) o.bvh_drop_first_frame = false;
    if (bvh_drop_first) o.bvh_drop_first_frame = true;
    sw::Recording r = sw::read_source(path, o);
    spdlog::info("read {} frames from {} ({})", r.frames.size(), r.source, r.format);
    return r;
  }
};

sw::BodyProfile load_profile(const std::string& path) {
  if (path.empty()) return sw::default_adult_profile();
  sw::BodyProfile p = sw::load_body_profile(path);
  spdlog::info("body profile '{}' from {}", p.name, path);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sweepwatch: predictive spatio-temporal collision watchdog for human-robot collaboration"};
  app.require_subcommand(1);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));

  // inspect
  auto* inspect = app.add_subcommand("inspect", "read a skeleton source and report frames, rate, missing joints, rejections, repairs");
  SourceArgs inspect_src;
  inspect_src.add_to(*inspect, "SOURCE", "recording (.jsonl), BVH, OpenPose .json or folder, COCO-17 .json, upper-body .txt");
  std::string inspect_profile;
  inspect->add_option("--profile", inspect_profile, "body profile (YAML) for the filter; default: the built-in adult profile")
      ->check(CLI::ExistingFile);

  // convert
  auto* convert = app.add_subcommand("convert", "convert any skeleton source to a sweepwatch recording (.jsonl)");
  SourceArgs convert_src;
  convert_src.add_to(*convert, "IN", "skeleton source");
  std::string convert_out;
  convert->add_option("OUT", convert_out, "output recording (.jsonl)")->required();

  // calibrate
  auto* calibrate = app.add_subcommand("calibrate", "measure a body profile (segment lengths, tolerances, histograms) from a recording");
  SourceArgs calib_src;
  calib_src.add_to(*calibrate, "RECORDING", "skeleton source taken under good conditions");
  std::string calib_out = "body_profile.yaml";
  std::string calib_csv;
  std::string calib_svg;
  std::string calib_name = "calibrated";
  sw::CalibrationOptions calib_opts;
  calibrate->add_option("-o,--output", calib_out, "body profile to write (YAML)")->capture_default_str();
  calibrate->add_option("--name", calib_name, "profile name")->capture_default_str();
  calibrate->add_option("--histograms-csv", calib_csv, "histogram CSV (default: OUTPUT with .histograms.csv)");
  calibrate->add_option("--histograms-svg", calib_svg, "histogram image (default: OUTPUT with .histograms.svg)");
  calibrate->add_option("-k,--k-sigma", calib_opts.k_sigma, "tolerance = k * standard deviation")->check(CLI::PositiveNumber)->capture_default_str();
  calibrate->add_option("--floor", calib_opts.tolerance_floor_m, "smallest tolerance, metres")->check(CLI::PositiveNumber)->capture_default_str();
  calibrate->add_option("--ceiling", calib_opts.tolerance_ceiling_m, "largest tolerance, metres")->check(CLI::PositiveNumber)->capture_default_str();

  // sweep-robot
  auto* sweep_robot = app.add_subcommand("sweep-robot", "compute a robot task's swept volume offline and save it as a cache");
  std::string robot_name = "ur5";
  std::string urdf_file;
  std::string urdf_base = "base_link";
  std::string urdf_tip = "tool0";
  std::string trajectory_file;
  std::string cache_out;
  std::string robot_ply;
  double grid = sw::kDefaultGridSpacing_m;
  double task_start = 0.0;
  std::vector<double> base_pose;
  bool force = false;
  double merge_gap = 0.1;
  sweep_robot->add_option("--robot", robot_name, "built-in model: ur5, ur5e, ur10e")->capture_default_str();
  sweep_robot->add_option("--urdf", urdf_file, "URDF file instead of a built-in model")->check(CLI::ExistingFile);
  sweep_robot->add_option("--base-link", urdf_base, "URDF link the chain starts at")->capture_default_str();
  sweep_robot->add_option("--tip-link", urdf_tip, "URDF link the chain ends at")->capture_default_str();
  std::string sweep_scenario;
  auto* traj_opt = sweep_robot->add_option("--trajectory", trajectory_file, "joint trajectory CSV: t, q1..q6 (s, rad)")->check(CLI::ExistingFile);
  sweep_robot->add_option("--scenario", sweep_scenario, "sweep the whole task schedule of a scenario (its robot, base, margin, grid)")
      ->check(CLI::ExistingFile)
      ->excludes(traj_opt);
  sweep_robot->add_option("--grid", grid, "grid spacing, metres (0.005-0.05)")->check(CLI::Range(sw::kMinGridSpacing_m, sw::kMaxGridSpacing_m))->capture_default_str();
  sweep_robot->add_option("--start", task_start, "monitor time at which the task starts, s")->capture_default_str();
  sweep_robot->add_option("--base", base_pose, "robot base in the cell: x y z (m) yaw (deg)")->expected(4);
  sweep_robot->add_option("-o,--output", cache_out, "cache file to write")->required();
  sweep_robot->add_option("--ply", robot_ply, "also write the sweep as PLY (time as colour)");
  sweep_robot->add_option("--merge-gap", merge_gap,
                          "merge a voxel's occupancy intervals closer than this, s (a tube passing through a voxel occupies it "
                          "from its front to its back surface)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sweep_robot->add_flag("--force", force, "recompute even when the cache is up to date");

  // run, truth, demo
  auto* run = app.add_subcommand("run", "replay a scenario through the monitor: verdict per frame, Table II summary");
  sw::app::RunArgs run_args;
  run->add_option("SCENARIO", run_args.scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("--events", run_args.events, "write events as JSON Lines to this file ('-': standard output)");
  run->add_option("--timing", run_args.timing_csv, "write per-frame milliseconds per submodule (CSV)");
  run->add_flag("--realtime", run_args.realtime, "feed frames at their recorded times instead of as fast as possible");
  run->add_option("--robot-sweep", run_args.robot_sweep,
                  "robot sweep cache: loaded when it matches the scenario, written when absent, refused otherwise");
  run->add_option("--report", run_args.report, "write a self-contained HTML report of the run (3D view along time, plots)");
  // The live viewer, for run and demo alike.
  const auto add_viewer_options = [](CLI::App& cmd, sw::app::ViewerArgs& v) {
    cmd.add_flag("--viewer", v.enabled, "serve the live web viewer while the scenario runs");
    cmd.add_option("--viewer-host", v.host, "address the viewer binds (another than 127.0.0.1 exposes it beyond this machine)")
        ->capture_default_str();
    cmd.add_option("--viewer-port", v.port, "TCP port of the viewer (0: a free one, printed)")->check(CLI::Range(0, 65535))->capture_default_str();
    cmd.add_option("--viewer-hold", v.hold_s, "keep serving this many seconds after the run (negative: until interrupted)")
        ->capture_default_str();
  };
  add_viewer_options(*run, run_args.viewer);
  auto* truth = app.add_subcommand("truth", "print a scenario's ground-truth contacts (capsules, 2 ms steps)");
  std::string truth_scenario;
  truth->add_option("SCENARIO", truth_scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  auto* demo = app.add_subcommand("demo", "run the bundled scenarios: predicted collisions, true contacts, Table II");
  std::string demo_dir = SWEEPWATCH_SCENARIO_DIR;
  std::string demo_out = "sweepwatch-demo";
  demo->add_option("--scenarios", demo_dir, "folder of scenarios")->capture_default_str()->check(CLI::ExistingDirectory);
  demo->add_option("-o,--output", demo_out, "output folder")->capture_default_str();
  sw::app::ViewerArgs demo_viewer;
  add_viewer_options(*demo, demo_viewer);

  auto* eval = app.add_subcommand("eval", "run an evaluation suite against ground truth and write a report (Markdown, CSV, SVG plots)");
  std::string eval_suite;
  std::string eval_out = "sweepwatch-eval";
  std::string eval_stand = std::string(SWEEPWATCH_SCENARIO_DIR) + "/../data/mocap/cmu/79_13.bvh";
  eval->add_option("SUITE", eval_suite, "suite file (YAML)")->required()->check(CLI::ExistingFile);
  eval->add_option("-o,--output", eval_out, "report folder")->capture_default_str();
  eval->add_option("--standing-clip", eval_stand, "BVH whose first frame is the dither test's standing pose")->check(CLI::ExistingFile);
  bool eval_no_reports = false;
  eval->add_flag("--no-reports", eval_no_reports, "skip the HTML run report of every run (reports/*.html, ~2 MB each)");

  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_default_logger(spdlog::default_logger());

  try {
    if (*inspect) {
      const sw::Recording rec = inspect_src.read();
      std::cout << sw::format_inspection(sw::inspect(rec, load_profile(inspect_profile)));
    } else if (*convert) {
      const sw::Recording rec = convert_src.read();
      sw::write_recording_jsonl(rec, convert_out);
      std::cout << "wrote " << rec.frames.size() << " frames to " << convert_out << "\n";
    } else if (*calibrate) {
      const sw::Recording rec = calib_src.read();
      sw::BodyProfile base = sw::default_adult_profile();
      base.name = calib_name;
      const sw::Calibration cal = sw::calibrate(rec.frames, base, calib_opts);
      std::filesystem::path out(calib_out);
      if (calib_csv.empty()) calib_csv = std::filesystem::path(out).replace_extension(".histograms.csv").string();
      if (calib_svg.empty()) calib_svg = std::filesystem::path(out).replace_extension(".histograms.svg").string();
      sw::save_body_profile(cal.profile, out);
      sw::write_histograms_csv(cal, calib_csv);
      sw::write_histograms_svg(cal, calib_svg);
      std::printf("%-12s %8s %9s %9s %9s\n", "segment", "samples", "mean_m", "sd_m", "tol_m");
      for (sw::Segment s : sw::kAllSegments) {
        const sw::SegmentLimits& l = cal.profile[s];
        std::printf("%-12s %8zu %9.4f %9.4f %9.4f%s\n", std::string(sw::segment_name(s)).c_str(), l.samples, l.nominal_m, l.stddev_m,
                    l.tolerance_m, l.samples == 0 ? "  (not measured: default kept)" : "");
      }
      std::cout << "wrote " << calib_out << ", " << calib_csv << ", " << calib_svg << "\n";
    } else if (*run) {
      return sw::app::run_scenario(run_args);
    } else if (*truth) {
      return sw::app::print_truth(truth_scenario);
    } else if (*eval) {
      return sw::app::run_eval(eval_suite, eval_out, eval_stand, !eval_no_reports);
    } else if (*demo) {
      return sw::app::run_demo(demo_dir, demo_out, demo_viewer);
    } else if (*sweep_robot && !sweep_scenario.empty()) {
      const sw::Scenario s = sw::load_scenario(sweep_scenario);
      if (std::filesystem::exists(cache_out) && !force) {
        try {
          sw::cached_schedule_sweep(s, cache_out, merge_gap);
          std::cout << cache_out << " is up to date; --force recomputes it\n";
          return 0;
        } catch (const sw::InputError& e) {
          std::cout << "recomputing: " << e.what() << "\n";
        }
      }
      std::filesystem::remove(cache_out);
      const sw::SweptVolume v = sw::cached_schedule_sweep(s, cache_out, merge_gap);
      std::printf("%s: %s schedule of %zu tasks, %zu voxels, %.1f MiB\n", cache_out.c_str(), s.name.c_str(), s.schedule.size(),
                  v.voxel_count(), static_cast<double>(v.memory_bytes()) / (1024.0 * 1024.0));
    } else if (*sweep_robot) {
      if (trajectory_file.empty()) throw sw::InputError("sweep-robot", 0, "--trajectory", "give --trajectory FILE or --scenario FILE");
      sw::RobotModel model = urdf_file.empty() ? sw::builtin_robot(robot_name) : sw::load_urdf_robot(urdf_file, urdf_base, urdf_tip);
      if (base_pose.size() == 4)
        model.T_world_base = Eigen::Translation3d(base_pose[0], base_pose[1], base_pose[2]) *
                             Eigen::AngleAxisd(base_pose[3] * M_PI / 180.0, Eigen::Vector3d::UnitZ());
      sw::RobotTask task;
      task.name = trajectory_file;
      std::size_t cut = 0;
      task.trajectory = sw::read_joint_trajectory_csv(trajectory_file, &cut);
      if (cut > 0) spdlog::warn("{}:{}: last line cut short: dropped", trajectory_file, cut);
      task.start_time_s = task_start;
      const sw::RobotSweepKey key = sw::robot_sweep_key(model, task, grid, merge_gap);
      if (!force && std::filesystem::exists(cache_out)) {
        try {
          const sw::SweptVolume cached = sw::load_robot_sweep(cache_out, key);
          std::cout << cache_out << " is up to date (" << cached.voxel_count() << " voxels); --force recomputes it\n";
          return 0;
        } catch (const sw::InputError& e) {
          std::cout << "recomputing: " << e.what() << "\n";
        }
      }
      const auto t0 = std::chrono::steady_clock::now();
      sw::SweptVolume volume(grid, merge_gap);
      sw::RobotSweepStats stats;
      const sw::SweepStatus status = sw::sweep_robot_task(sw::RobotCurveBuilder(model, grid), task, {}, volume, &stats);
      if (status != sw::SweepStatus::Ok) {
        std::cerr << "error: robot sweep failed: " << sw::to_string(status) << "\n";
        return 1;
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      sw::save_robot_sweep(cache_out, key, volume);
      if (!robot_ply.empty()) sw::write_sweep_ply(robot_ply, volume);
      std::printf("%s: %s, %.3f s of trajectory (%zu waypoints, %zu poses swept), grid %.3f m\n", cache_out.c_str(), model.name.c_str(),
                  task.trajectory.duration(), stats.waypoints, stats.poses_swept, grid);
      std::printf("%zu voxels, %zu intervals, %.1f MiB, computed in %.3f s (%.1f ms per second of trajectory)\n", volume.voxel_count(),
                  volume.interval_count(), static_cast<double>(volume.memory_bytes()) / (1024.0 * 1024.0), seconds,
                  1e3 * seconds / std::max(task.trajectory.duration(), 1e-9));
    }
  } catch (const sw::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
