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
#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/scenario/timing_summary.hpp"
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

// The joint estimator, per person per monitor cycle (issue 13): the frames of two cameras that
// arrived since the last cycle (27 Hz each, so two per 37 ms cycle) update it, then the estimate at
// the cycle's time and the pose predicted 0.5 s ahead.
// Arg 0: camera 1 sees each frame 18 ms after camera 0 and delivers it in time order. Arg 1:
// camera 1's frame is captured 19 ms before camera 0's and arrives after it (a late camera): each
// of its joints is put in its place and camera 0's measurement filtered again after it.
void BM_JointEstimatorCycle(benchmark::State& state) {
  const std::vector<SkeletonFrame> frames = camera_frames();
  const bool late = state.range(0) != 0;
  EstimatorSettings settings;
  settings.cameras.assign(2, CameraNoise{});
  settings.model = state.range(1) != 0 ? MotionModel::InteractingMultipleModel : MotionModel::ConstantVelocity;
  JointEstimator estimator(settings);
  PoseEstimate now;
  PoseEstimate ahead;
  const PredictionSettings prediction;
  Latency lat;
  std::size_t k = 0;
  double t = 0.0;
  for (auto _ : state) {
    // The walk played forwards on a clock that only advances.
    SkeletonFrame a = frames[k % frames.size()];
    SkeletonFrame b = a;
    t = 0.037 * static_cast<double>(k++);
    a.timestamp = t;
    b.timestamp = late ? t - 0.019 : t + 0.018;
    b.camera_id = 1;
    lat.start();
    const FrameUpdate ua = estimator.update(a);
    const FrameUpdate ub = estimator.update(b);
    estimator.estimate(t + 0.02, now);
    estimator.predict(t + 0.02, prediction, ahead);
    lat.stop();
    benchmark::DoNotOptimize(ua);
    benchmark::DoNotOptimize(ub);
    benchmark::DoNotOptimize(ahead);
  }
  lat.publish(state);
}
BENCHMARK(BM_JointEstimatorCycle)->ArgNames({"late_camera", "imm"})->ArgsProduct({{0, 1}, {0, 1}});

// The estimator inside the monitor (issue 13), per person per cycle: task3-stays-in-the-way seen by
// the evaluation suite's two cameras (a, and b at twice the noise), every delivery a cycle of
// Monitor::process in PredictionMode::Estimator; the estimator's part (FrameTiming::estimator_ms:
// the frame's update, the estimate, the prediction and its margins) and the whole cycle.
void BM_MonitorEstimatorStage(benchmark::State& state) {
  static const auto run = [] {
    Scenario s = load_scenario(std::filesystem::path(SWEEPWATCH_SCENARIO_DIR) / "task3-stays-in-the-way-collision.yaml");
    TrackerModel a;
    a.camera_position = {2.0, 2.5, 1.8};
    a.look_at = {0.0, 0.5, 1.0};
    TrackerModel b = a;
    b.camera_id = 1;
    b.camera_position = {-2.2, 1.5, 2.2};
    b.noise_torso_m *= 2.0;
    b.noise_limb_m *= 2.0;
    b.noise_extremity_m *= 2.0;
    b.seed = 2;
    s.cameras = {a, b};
    s.monitor.prediction.mode = PredictionMode::Estimator;
    place_human(s, Eigen::Isometry3d::Identity());  // simulates both cameras
    SweptVolume robot = sweep_schedule(s);
    return std::make_pair(std::move(s), std::move(robot));
  }();
  Latency estimator;
  Latency cycle;
  std::size_t cycles = 0;
  for (auto _ : state) {
    Monitor monitor(run.first.monitor, run.second);
    for (const CameraDelivery& d : run.first.camera_deliveries) {
      cycle.start();
      const MonitorEvent& e = monitor.process(d.frame);
      cycle.stop();
      if (e.timing.estimator_ms > 0.0) estimator.add(1e3 * e.timing.estimator_ms);
      ++cycles;
    }
  }
  state.counters["cycles"] = static_cast<double>(cycles);
  estimator.publish(state);
  cycle.publish(state, "cycle_");
}
BENCHMARK(BM_MonitorEstimatorStage)->Unit(benchmark::kMillisecond)->Iterations(3);

// Several people (issue 13): the bundled two-walker pass (scenarios/people), and at four people
// the same pair again 1.2 m farther out, through PeopleMonitor: one cycle is one camera frame's
// skeletons (association, each person's Monitor::process, the most severe verdict). Open loop,
// clean frames at 27 Hz, the real UR5 Movement 1.
void BM_PeopleCycle(benchmark::State& state) {
  const auto people = static_cast<std::size_t>(state.range(0));
  Scenario s = load_scenario(std::filesystem::path(SWEEPWATCH_SCENARIO_DIR) / "people/two-walkers-pass-ur5.yaml");
  while (s.person_count() < people) {
    ScenarioPerson p{"copy", s.person_motion(s.person_count() - 2), s.person_hierarchy(s.person_count() - 2)};
    const Eigen::Isometry3d out(Eigen::Translation3d(1.2 * static_cast<double>(s.person_count() / 2), 0.0, 0.0));
    for (SkeletonFrame& f : p.human.frames) f.transform(out);
    p.hierarchy.transform(out);
    s.more_people.push_back(std::move(p));
  }
  s.people.max_people = people;
  place_human(s, Eigen::Isometry3d::Identity());  // every person's deliveries
  const SweptVolume robot = sweep_schedule(s);
  Latency cycle;
  std::size_t cycles = 0;
  std::vector<SkeletonFrame> batch;
  batch.reserve(kMaxSkeletonsPerFrame);
  for (auto _ : state) {
    PeopleMonitor monitor(s.people, s.monitor, robot, &s.robot);
    for (std::size_t d = 0; d < s.camera_deliveries.size();) {
      batch.clear();
      const double t = s.camera_deliveries[d].frame.timestamp;
      while (d < s.camera_deliveries.size() && s.camera_deliveries[d].frame.timestamp == t) batch.push_back(s.camera_deliveries[d++].frame);
      monitor.observe_robot(planned_robot_state(s.schedule, t));
      cycle.start();
      const CellEvent& c = monitor.process(batch);
      cycle.stop();
      benchmark::DoNotOptimize(c.speed_scale);
      ++cycles;
    }
  }
  state.counters["cycles"] = static_cast<double>(cycles);
  state.counters["people"] = static_cast<double>(people);
  cycle.publish(state);
}
BENCHMARK(BM_PeopleCycle)->ArgName("people")->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_BoundaryCurves(benchmark::State& state) {
  std::vector<SkeletonFrame> frames = camera_frames();
  for (SkeletonFrame& f : frames)
    if (!clean_frame(f, default_adult_profile()).accepted()) throw std::runtime_error("benchmark fixture: a walk frame was rejected");
  const BodyProfile profile = default_adult_profile();
  CurveSet c = make_human_curve_set();
  Latency lat;
  std::size_t i = 0;
  for (auto _ : state) {
    lat.start();
    const CurveStatus built = build_human_curves(frames[i++ % frames.size()], profile, c);
    lat.stop();
    if (!ok_or_skip(state, built, "human curves")) return;
    benchmark::DoNotOptimize(c.points.data());
  }
  lat.publish(state);
}
BENCHMARK(BM_BoundaryCurves);


// The paper's setting: a sweep between the last two frames (33 ms apart), caps on, 10 mm grid.
void BM_HumanSweepTwoFrames(benchmark::State& state) {
  const std::vector<CurveSet> curves = human_curves();
  SweptVolume v(kGrid);
  v.reserve(1 << 16, 1 << 16);
  v.reserve_dense(std::size_t{1} << 22);
  const bool dense = state.range(1) != 0;
  Latency lat;
  std::size_t i = 0;
  std::size_t voxels = 0;
  std::size_t samples = 0;
  const SweepOptions options{.interior = state.range(0) != 0};
  for (auto _ : state) {
    const std::size_t k = i++ % (curves.size() - 1);
    const CurveSet poses[2] = {curves[k], curves[k + 1]};
    const double times[2] = {0.0, 0.033};
    lat.start();
    v.clear();
    if (dense) {
      const CurveSet* sets[2] = {&poses[0], &poses[1]};
      Eigen::Vector3i lo, hi;
      if (curve_box(sets, kGrid, lo, hi)) v.set_dense_box(lo, hi);
    }
    const SweepStatus swept = sweep_sequence(poses, times, options, v);
    lat.stop();
    if (!ok_or_skip(state, swept, "human sweep")) return;
    voxels += v.voxel_count();
    samples += v.samples();
  }
  state.counters["voxels"] = benchmark::Counter(static_cast<double>(voxels), benchmark::Counter::kAvgIterations);
  state.counters["samples"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kAvgIterations);
  lat.publish(state);
}
BENCHMARK(BM_HumanSweepTwoFrames)->ArgNames({"caps", "dense"})->Args({1, 1})->Args({1, 0})->Args({0, 1})->Args({0, 0});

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
    const CheckStatus checked = checker.check(humans[i++ % humans.size()].volume, robot, r);
    lat.stop();
    if (!ok_or_skip(state, checked, "check")) return;
    hits += r.collision ? 1 : 0;
  }
  state.counters["collision_rate"] = benchmark::Counter(static_cast<double>(hits), benchmark::Counter::kAvgIterations);
  state.counters["robot_voxels"] = static_cast<double>(robot.voxel_count());
  lat.publish(state);
}
BENCHMARK(BM_CollisionCheck)->ArgName("mask")->Arg(1)->Arg(0);

// The whole monitor cycle over the bundled scenarios' camera frames (thousands of frames in all),
// each scenario with its own robot sweep: p50 / p99 / max of Monitor::process.
void BM_MonitorCycleDemoScenarios(benchmark::State& state, bool check_driven) {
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
  CycleLatency latency;
  std::size_t frames = 0;
  for (auto _ : state) {
    for (const Run& run : runs) {
      MonitorSettings settings = run.scenario.monitor;
      settings.check_driven_sweep = check_driven;
      Monitor monitor(settings, run.robot);
      for (const SkeletonFrame& f : run.scenario.camera.frames) {
        latency.start();
        latency.stop(monitor.process(f));
        ++frames;
      }
    }
  }
  state.counters["frames"] = static_cast<double>(frames);
  latency.publish(state);
}
BENCHMARK_CAPTURE(BM_MonitorCycleDemoScenarios, CheckDriven, true)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_MonitorCycleDemoScenarios, FullSweep, false)->Unit(benchmark::kMillisecond)->Iterations(2);

// The target setting: the whole Monitor::process with the sweep between the last two
// frames (prediction none), 10 mm grid, one person (the CMU walk at 30 Hz past the robot), a 10 s
// UR5 task. Per-submodule p50 / p99 / max (µs) besides the total.
void BM_FullCyclePaperSetting(benchmark::State& state, bool check_driven) {
  static const RobotTask task = ur5_task_seconds(10.0);
  static const SweptVolume robot = [] {
    SweptVolume v(kGrid, kRobotMergeGap);
    require_ok(sweep_robot_task(RobotCapsules(ur5()), task, {}, v), "robot sweep");
    return v;
  }();
  const std::vector<SkeletonFrame> frames = camera_frames();
  MonitorSettings settings;
  settings.prediction.mode = PredictionMode::None;
  settings.check_driven_sweep = check_driven;
  CycleLatency latency;
  std::size_t stops = 0, n = 0;
  for (auto _ : state) {
    Monitor monitor(settings, robot);
    // The walk played forwards and backwards across the task, 30 frames a second.
    for (std::size_t k = 0; k < 300; ++k, ++n) {
      SkeletonFrame f = frames[ping_pong(k, frames.size())];
      f.timestamp = robot.t_min() + static_cast<double>(k) / 30.0;
      latency.start();
      const MonitorEvent& e = monitor.process(f);
      latency.stop(e);
      stops += e.verdict == Verdict::Stop ? 1 : 0;
    }
  }
  latency.publish(state);
  state.counters["frames"] = static_cast<double>(n);
  state.counters["stop_rate"] = static_cast<double>(stops) / static_cast<double>(std::max<std::size_t>(n, 1));
  state.counters["robot_voxels"] = static_cast<double>(robot.voxel_count());
  // The paper's Table II means beside it, from their one place (bench/report.mjs prints them).
  state.counters["paper_curves_ms"] = kPaperTableII.curves.mean_ms;
  state.counters["paper_sweep_ms"] = kPaperTableII.sweep.mean_ms;
  state.counters["paper_check_ms"] = kPaperTableII.check.mean_ms;
  state.counters["paper_total_ms"] = kPaperTableII.total.mean_ms;
  state.counters["paper_total_without_outliers_ms"] = kPaperTableII.total_without_outliers.mean_ms;
}
BENCHMARK_CAPTURE(BM_FullCyclePaperSetting, CheckDriven, true)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_FullCyclePaperSetting, FullSweep, false)->Unit(benchmark::kMillisecond)->Iterations(3);

// The worst case of the check-driven sweep: every frame near the moving arm. The CMU walk's
// frames, each moved so that its right wrist lies 3 cm outside the margin-grown forearm (link 3)
// of the real UR5 running Movement_No1 at that instant, on the side away from the base, and
// swept 0.5 s ahead with constant velocity: a person pressed against the arm for the whole run.
void BM_PressedAgainstTheArm(benchmark::State& state, bool check_driven) {
  static const RobotTask task = ur5_task_seconds(10.0);
  static const SweptVolume robot = [] {
    SweptVolume v(kGrid, kRobotMergeGap);
    require_ok(sweep_robot_task(RobotCapsules(ur5()), task, {}, v), "robot sweep");
    return v;
  }();
  static const std::vector<SkeletonFrame> frames = [] {
    std::vector<SkeletonFrame> out;
    const std::vector<SkeletonFrame> walk = camera_frames();
    const RobotModel ur = ur5();
    RobotPose pose;
    for (std::size_t k = 0; k < 300; ++k) {
      SkeletonFrame f = walk[ping_pong(k, walk.size())];
      f.timestamp = robot.t_min() + static_cast<double>(k) / 30.0;
      forward_kinematics(ur, task.trajectory.at(task.trajectory.start() + f.timestamp - robot.t_min()), pose);
      const Eigen::Vector3d a = pose.body[2] * ur.link_paths[2].front();
      const Eigen::Vector3d b = pose.body[2] * ur.link_paths[2].back();
      const Eigen::Vector3d mid = 0.5 * (a + b);
      Eigen::Vector3d away(mid.x(), mid.y(), 0.0);
      away = away.norm() > 1e-6 ? away.normalized() : Eigen::Vector3d::UnitX();
      const Eigen::Vector3d target = mid + away * (ur.link_radius_m[2] + 0.03);
      const Joint anchor = f[Joint::RWrist].present() ? Joint::RWrist : Joint::Neck;
      f.transform(Eigen::Isometry3d(Eigen::Translation3d(target - f[anchor].position)));
      out.push_back(f);
    }
    return out;
  }();
  MonitorSettings settings;
  settings.prediction.mode = PredictionMode::ConstantVelocity;
  settings.check_driven_sweep = check_driven;
  CycleLatency latency;
  std::size_t contacts = 0, n = 0;
  for (auto _ : state) {
    Monitor monitor(settings, robot);
    for (const SkeletonFrame& f : frames) {
      latency.start();
      const MonitorEvent& e = monitor.process(f);
      latency.stop(e);
      contacts += e.reason == VerdictReason::CollisionPredicted ? 1 : 0;
      ++n;
    }
  }
  latency.publish(state);
  state.counters["frames"] = static_cast<double>(n);
  state.counters["contact_rate"] = static_cast<double>(contacts) / static_cast<double>(std::max<std::size_t>(n, 1));
}
BENCHMARK_CAPTURE(BM_PressedAgainstTheArm, CheckDriven, true)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PressedAgainstTheArm, FullSweep, false)->Unit(benchmark::kMillisecond)->Iterations(2);

// How cost grows with work: grid spacing (mm), prediction horizon (frames swept ahead, 33 ms
// each) and people (each a phase-shifted copy of the walk), one at a time around 10 mm / 1 / 1;
// check_driven:1 sweeps through the checker's broad phase and cuts at the earliest contact (the
// monitor's open-loop path), 0 everything.
// One iteration: every person's curves, sweep (caps on) and check against a 10 s UR5 task.
void BM_CostGrowth(benchmark::State& state) {
  const double grid = 1e-3 * static_cast<double>(state.range(0));
  const auto horizon = static_cast<std::size_t>(state.range(1));
  const auto people = static_cast<std::size_t>(state.range(2));
  const bool check_driven = state.range(3) != 0;
  const RobotTask task = ur5_task_seconds(10.0);
  SweptVolume robot(grid, kRobotMergeGap);
  require_ok(sweep_robot_task(RobotCapsules(ur5()), task, {}, robot), "robot sweep");
  CollisionChecker checker(grid, {});
  checker.prepare(robot);
  std::vector<SkeletonFrame> frames = camera_frames();
  for (SkeletonFrame& f : frames)
    if (!clean_frame(f, default_adult_profile()).accepted()) throw std::runtime_error("benchmark fixture: a walk frame was rejected");
  std::vector<CurveSet> poses(horizon + 1, make_human_curve_set());
  std::vector<double> times(horizon + 1);
  SweptVolume human(grid);
  human.reserve(1 << 18, 1 << 18);
  human.reserve_dense(std::size_t{1} << 22);  // as the monitor does (a 5 mm person overflows it: hashing)
  std::vector<const CurveSet*> pose_ptrs;
  for (const CurveSet& c : poses) pose_ptrs.push_back(&c);
  Latency lat;
  std::size_t k = 0, voxels = 0, hits = 0;
  for (auto _ : state) {
    const double t = robot.t_min() + 0.1 * static_cast<double>(k % 90);
    lat.start();
    for (std::size_t p = 0; p < people; ++p) {
      for (std::size_t h = 0; h <= horizon; ++h) {
        if (!ok_or_skip(state, build_human_curves(frames[ping_pong(k + 37 * p + h, frames.size())], default_adult_profile(), poses[h]),
                        "human curves"))
          return;
        times[h] = t + 0.033 * static_cast<double>(h);
      }
      human.clear();
      Eigen::Vector3i lo, hi;
      if (curve_box(pose_ptrs, grid, lo, hi)) human.set_dense_box(lo, hi);
      if (check_driven) human.cut_at_earliest_contact(std::numeric_limits<double>::infinity(), times.front());  // as the monitor's open loop
      if (!ok_or_skip(state, sweep_sequence(poses, times, {}, human, check_driven ? &checker : nullptr), "human sweep")) return;
      CollisionResult r;
      if (!ok_or_skip(state, checker.check(human, robot, r), "check")) return;
      voxels += human.voxel_count();
      hits += r.collision ? 1 : 0;
    }
    lat.stop();
    ++k;
  }
  lat.publish(state);
  state.counters["voxels_per_person"] = static_cast<double>(voxels) / static_cast<double>(std::max<std::size_t>(k * people, 1));
  state.counters["robot_voxels"] = static_cast<double>(robot.voxel_count());
  state.counters["robot_MiB"] = static_cast<double>(robot.memory_bytes()) / (1024.0 * 1024.0);
  state.counters["collision_rate"] = static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(k * people, 1));
}
BENCHMARK(BM_CostGrowth)
    ->ArgNames({"grid_mm", "horizon", "people", "check_driven"})
    ->ArgsProduct({{10}, {1}, {1}, {1, 0}})
    ->ArgsProduct({{5, 20}, {1}, {1}, {1, 0}})
    ->ArgsProduct({{10}, {5, 15}, {1}, {1, 0}})
    ->ArgsProduct({{10}, {1}, {2, 4}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

// Offline: the robot sweep of the first 30 s of the real UR5 Movement_No1 at 10 mm (the issue's
// "30 s task" memory target), its tiles filled by `threads` workers (cores used: at most that).
void BM_RobotSweepPrecompute(benchmark::State& state) {
  const RobotTask task = ur5_task_seconds(30.0);
  const RobotCapsules robot(ur5());
  RobotSweepOptions options;
  options.threads = static_cast<unsigned>(state.range(0));
  std::size_t bytes = 0, voxels = 0, intervals = 0;
  RobotSweepStats stats;
  Latency lat;
  for (auto _ : state) {
    SweptVolume v(kGrid, kRobotMergeGap);
    lat.start();
    const SweepStatus swept = sweep_robot_task(robot, task, options, v, &stats);
    lat.stop();
    if (!ok_or_skip(state, swept, "robot sweep")) return;
    bytes = v.memory_bytes();
    voxels = v.voxel_count();
    intervals = v.interval_count();
  }
  state.counters["voxels"] = static_cast<double>(voxels);
  state.counters["intervals"] = static_cast<double>(intervals);
  state.counters["poses"] = static_cast<double>(stats.poses_swept);
  lat.publish(state);
  state.counters["trajectory_s"] = task.trajectory.duration();
  state.counters["ms_per_trajectory_s"] = state.counters["p50_us"] * 1e-3 / task.trajectory.duration();
  state.counters["MiB"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
}
BENCHMARK(BM_RobotSweepPrecompute)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace sweepwatch::bench

BENCHMARK_MAIN();
