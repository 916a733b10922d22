// Per-submodule benchmarks of the per-frame path on real data (CMU walk, real UR5 trajectory):
// filter + repair (§3.2, §3.4), boundary curves (§3.3), sweep (§3.5), collision check (§4),
// and the offline robot sweep. Each reports p50 / p99 / max besides Google Benchmark's mean.

#include <algorithm>
#include <filesystem>
#include <random>

#include "bench_support.hpp"
#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/io/bvh.hpp"
#include "sweepwatch/monitor/replay.hpp"
#include "sweepwatch/monitor/scenario.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/skeleton/frame_cleaning.hpp"
#include "sweepwatch/sweep/sweep.hpp"

namespace sweepwatch::bench {
namespace {

void BM_FilterAndRepair(benchmark::State& state) {
  const std::vector<SkeletonFrame> frames = camera_frames();
  const BodyProfile profile = default_adult_profile();
  Latency lat;
  std::size_t i = 0;
  for (auto _ : state) {
    SkeletonFrame f = frames[i++ % frames.size()];
    lat.start();
    const CleanResult r = clean_frame(f, profile);
    lat.stop();
    benchmark::DoNotOptimize(r);
  }
  lat.publish(state);
}
BENCHMARK(BM_FilterAndRepair);

void BM_BoundaryCurves(benchmark::State& state) {
  std::vector<SkeletonFrame> frames = camera_frames();
  for (SkeletonFrame& f : frames) clean_frame(f, default_adult_profile());
  const BodyProfile profile = default_adult_profile();
  CurveSet c = make_human_curve_set();
  Latency lat;
  std::size_t i = 0;
  for (auto _ : state) {
    lat.start();
    build_human_curves(frames[i++ % frames.size()], profile, c);
    lat.stop();
    benchmark::DoNotOptimize(c.points.data());
  }
  lat.publish(state);
}
BENCHMARK(BM_BoundaryCurves);


// The paper's setting: a sweep between the last two frames (33 ms apart), caps on, 10 mm grid.
void BM_HumanSweepTwoFrames(benchmark::State& state) {
  const std::vector<CurveSet> curves = human_curves();
  SweptVolume v(kGrid);
  v.reserve(1 << 15, 1 << 15);
  Latency lat;
  std::size_t i = 0;
  std::size_t voxels = 0;
  std::size_t samples = 0;
  const SweepOptions options{.caps = state.range(0) != 0};
  for (auto _ : state) {
    const std::size_t k = i++ % (curves.size() - 1);
    const CurveSet poses[2] = {curves[k], curves[k + 1]};
    const double times[2] = {0.0, 0.033};
    lat.start();
    v.clear();
    sweep_sequence(poses, times, options, v);
    lat.stop();
    voxels += v.voxel_count();
    samples += v.samples();
  }
  state.counters["voxels"] = benchmark::Counter(static_cast<double>(voxels), benchmark::Counter::kAvgIterations);
  state.counters["samples"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kAvgIterations);
  lat.publish(state);
}
BENCHMARK(BM_HumanSweepTwoFrames)->ArgName("caps")->Arg(1)->Arg(0);

void BM_CollisionCheck(benchmark::State& state) {
  const SweptVolume& robot = robot_sweep();
  const std::vector<FrameSweep>& humans = frame_sweeps();
  CollisionChecker checker(kGrid, {});
  if (state.range(0) != 0) checker.prepare(robot);
  Latency lat;
  std::size_t i = 0;
  std::size_t hits = 0;
  for (auto _ : state) {
    CollisionResult r;
    lat.start();
    checker.check(humans[i++ % humans.size()].volume, robot, r);
    lat.stop();
    hits += r.collision ? 1 : 0;
  }
  state.counters["collision_rate"] = benchmark::Counter(static_cast<double>(hits), benchmark::Counter::kAvgIterations);
  state.counters["robot_voxels"] = static_cast<double>(robot.voxel_count());
  lat.publish(state);
}
BENCHMARK(BM_CollisionCheck)->ArgName("mask")->Arg(1)->Arg(0);

// The whole monitor cycle over the bundled scenarios' camera frames (thousands of frames in all),
// each scenario with its own robot sweep: p50 / p99 / max of Monitor::process.
void BM_MonitorCycleDemoScenarios(benchmark::State& state) {
  struct Run {
    Scenario scenario;
    SweptVolume robot;
  };
  static std::vector<Run> runs = [] {
    std::vector<Run> r;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(SWEEPWATCH_SCENARIO_DIR))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      Scenario s = load_scenario(f);
      SweptVolume v = sweep_schedule(s);
      r.push_back({std::move(s), std::move(v)});
    }
    return r;
  }();
  Latency total;
  std::size_t frames = 0;
  for (auto _ : state) {
    for (const Run& run : runs) {
      Monitor monitor(run.scenario.monitor, run.robot);
      for (const SkeletonFrame& f : run.scenario.camera.frames) {
        total.start();
        const MonitorEvent& e = monitor.process(f);
        total.stop();
        benchmark::DoNotOptimize(e.verdict);
        ++frames;
      }
    }
  }
  state.counters["frames"] = static_cast<double>(frames);
  total.publish(state);
}
BENCHMARK(BM_MonitorCycleDemoScenarios)->Unit(benchmark::kMillisecond)->Iterations(2);

// Offline: the whole robot sweep of the real UR5 Movement_No1 (35.8 s) at 10 mm.
void BM_RobotSweepPrecompute(benchmark::State& state) {
  const RobotTask task = ur5_task();
  const RobotCurveBuilder builder(ur5(), kGrid);
  std::size_t bytes = 0;
  Latency lat;
  for (auto _ : state) {
    SweptVolume v(kGrid, kRobotMergeGap);
    lat.start();
    sweep_robot_task(builder, task, {}, v);
    lat.stop();
    bytes = v.memory_bytes();
    benchmark::DoNotOptimize(v.voxel_count());
  }
  lat.publish(state);
  state.counters["trajectory_s"] = task.trajectory.duration();
  state.counters["ms_per_trajectory_s"] = state.counters["p50_us"] * 1e-3 / task.trajectory.duration();
  state.counters["MiB"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
}
BENCHMARK(BM_RobotSweepPrecompute)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace sweepwatch::bench

BENCHMARK_MAIN();
