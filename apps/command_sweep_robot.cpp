// sweepwatch sweep-robot: a robot task's (or a scenario's whole schedule's) swept volume, computed
// offline and kept in a cache file.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "command.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/io/ply.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/robot/robot_sweep_cache.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch::app {
namespace {

struct SweepRobotArgs {
  std::string robot = "ur5";
  std::string urdf;
  std::string base_link = "base_link";
  std::string tip_link = "tool0";
  std::string trajectory;
  std::string scenario;
  std::string out;
  std::string ply;
  double grid = kDefaultGridSpacing_m;
  double start_s = 0.0;
  std::vector<double> base_pose;  // x y z (m) yaw (deg)
  double merge_gap_s = 0.1;
  bool force = false;
};

std::string mib(std::size_t bytes) { return format_fixed(static_cast<double>(bytes) / (1024.0 * 1024.0), 1); }

// True (and says so) when the cache is up to date and may be kept; says why when it is recomputed.
bool keep_cache(const SweepRobotArgs& a, const RobotSweepKey& key) {
  if (a.force) return false;
  std::string why_not;
  if (const std::optional<SweptVolume> cached = load_current_robot_sweep(a.out, key, why_not)) {
    std::cout << a.out << " is up to date (" << cached->voxel_count() << " voxels); --force recomputes it\n";
    return true;
  }
  if (!why_not.empty()) std::cout << "recomputing: " << why_not << "\n";
  return false;
}

int sweep_scenario(const SweepRobotArgs& a) {
  const Scenario s = load_scenario(a.scenario);
  const RobotSweepKey key = schedule_sweep_key(s, a.merge_gap_s);
  if (keep_cache(a, key)) return 0;
  const SweptVolume v = sweep_schedule(s, a.merge_gap_s);
  save_robot_sweep(a.out, key, v);
  std::cout << a.out << ": " << s.name << " schedule of " << s.schedule.size() << " tasks, " << v.voxel_count() << " voxels, "
            << mib(v.memory_bytes()) << " MiB\n";
  return 0;
}

int sweep_trajectory(const SweepRobotArgs& a) {
  if (a.trajectory.empty()) throw InputError("sweep-robot", 0, "--trajectory", "give --trajectory FILE or --scenario FILE");
  RobotModel model = a.urdf.empty() ? builtin_robot(a.robot) : load_urdf_robot(a.urdf, a.base_link, a.tip_link);
  if (a.base_pose.size() == 4)
    model.T_world_base = Eigen::Translation3d(a.base_pose[0], a.base_pose[1], a.base_pose[2]) *
                         Eigen::AngleAxisd(a.base_pose[3] * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  RobotTask task;
  task.name = a.trajectory;
  std::size_t cut = 0;
  task.trajectory = read_joint_trajectory_csv(a.trajectory, &cut);
  if (cut > 0) spdlog::warn("{}:{}: last line cut short: dropped", a.trajectory, cut);
  task.start_time_s = a.start_s;
  const RobotSweepKey key = robot_sweep_key(model, task, a.grid, a.merge_gap_s);
  if (keep_cache(a, key)) return 0;
  const auto t0 = std::chrono::steady_clock::now();
  SweptVolume volume(a.grid, a.merge_gap_s);
  RobotSweepStats stats;
  const SweepStatus status = sweep_robot_task(RobotCapsules(model), task, {}, volume, &stats);
  if (status != SweepStatus::Ok) throw std::runtime_error(std::string("robot sweep failed: ") + to_string(status));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  save_robot_sweep(a.out, key, volume);
  if (!a.ply.empty()) write_sweep_ply(a.ply, volume);
  const double duration = task.trajectory.duration();
  std::cout << a.out << ": " << model.name << ", " << format_fixed(duration, 3) << " s of trajectory (" << stats.waypoints
            << " waypoints, " << stats.poses_swept << " poses swept), grid " << format_fixed(a.grid, 3) << " m\n"
            << volume.voxel_count() << " voxels, " << volume.interval_count() << " intervals, " << mib(volume.memory_bytes())
            << " MiB, computed in " << format_fixed(seconds, 3) << " s (" << format_fixed(1e3 * seconds / std::max(duration, 1e-9), 1)
            << " ms per second of trajectory)\n";
  return 0;
}

}  // namespace

Command add_sweep_robot_command(CLI::App& program) {
  auto a = std::make_shared<SweepRobotArgs>();
  CLI::App* cmd = program.add_subcommand("sweep-robot", "compute a robot task's swept volume offline and save it as a cache");
  cmd->add_option("--robot", a->robot, "built-in model: ur5, ur5e, ur10e")->capture_default_str();
  cmd->add_option("--urdf", a->urdf, "URDF file instead of a built-in model")->check(CLI::ExistingFile);
  cmd->add_option("--base-link", a->base_link, "URDF link the chain starts at")->capture_default_str();
  cmd->add_option("--tip-link", a->tip_link, "URDF link the chain ends at")->capture_default_str();
  auto* trajectory = cmd->add_option("--trajectory", a->trajectory, "joint trajectory CSV: t, q1..q6 (s, rad)")->check(CLI::ExistingFile);
  cmd->add_option("--scenario", a->scenario, "sweep the whole task schedule of a scenario (its robot, base, margin, grid)")
      ->check(CLI::ExistingFile)
      ->excludes(trajectory);
  cmd->add_option("--grid", a->grid, "grid spacing, metres (0.005-0.05)")
      ->check(CLI::Range(kMinGridSpacing_m, kMaxGridSpacing_m))
      ->capture_default_str();
  cmd->add_option("--start", a->start_s, "monitor time at which the task starts, s")->capture_default_str();
  cmd->add_option("--base", a->base_pose, "robot base in the cell: x y z (m) yaw (deg)")->expected(4);
  cmd->add_option("-o,--output", a->out, "cache file to write")->required();
  cmd->add_option("--ply", a->ply, "also write the sweep as PLY (time as colour)");
  cmd->add_option("--merge-gap", a->merge_gap_s,
                  "merge a voxel's occupancy intervals closer than this, s (a link that comes back to a voxel that "
                  "soon holds it throughout)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--force", a->force, "recompute even when the cache is up to date");
  return {cmd, [a] { return a->scenario.empty() ? sweep_trajectory(*a) : sweep_scenario(*a); }};
}

}  // namespace sweepwatch::app
