#pragma once
// Shared set-up of the benchmarks: the bundled real data, and per-iteration latency percentiles
// (Google Benchmark reports means; a watchdog is judged by its tail).

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <string>
#include <string_view>
#include <vector>

#include <random>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/io/bvh.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/skeleton/frame_cleaning.hpp"
#include "sweepwatch/sweep/sweep.hpp"

namespace sweepwatch::bench {

inline std::string data_path(const std::string& relative) { return std::string(SWEEPWATCH_DATA_DIR) + "/" + relative; }

inline constexpr double kGrid = 0.010;
inline constexpr double kRobotMergeGap = 0.1;  // the `sweepwatch sweep-robot` default
inline constexpr std::size_t kFramesPerCameraFrame = 4;  // 120 Hz mocap → ~30 Hz camera: 33 ms apart

/// A stage that fails makes a figure meaningless: fixtures throw (setup code may), timed loops end
/// the benchmark with an error instead of timing a failure.
template <typename Status>
void require_ok(Status status, const char* stage) {
  if (status != Status::Ok) throw std::runtime_error(std::string("benchmark fixture: ") + stage + " failed");
}
template <typename Status>
[[nodiscard]] bool ok_or_skip(benchmark::State& state, Status status, const char* stage) {
  if (status == Status::Ok) return true;
  state.SkipWithError((std::string(stage) + " failed").c_str());
  return false;
}

// The CMU walk placed so that the person walks past a UR5 at the cell origin.
inline const Recording& walk() {
  static const Recording r = [] {
    BvhImportOptions o;
    o.T_world_mocap = Eigen::Translation3d(0.2, -0.6, 0.0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
    return read_bvh(data_path("mocap/cmu/07_01.bvh"), o);
  }();
  return r;
}

// Camera-like frames: every 4th mocap frame, with one random arm or leg joint lost per frame so
// that repair has work to do.
inline std::vector<SkeletonFrame> camera_frames() {
  std::vector<SkeletonFrame> out;
  std::mt19937 rng(1);
  const Joint lose[] = {Joint::RWrist, Joint::LElbow, Joint::RAnkle, Joint::LKnee, Joint::REar, Joint::Nose};
  for (std::size_t i = 0; i < walk().frames.size(); i += kFramesPerCameraFrame) {
    SkeletonFrame f = walk().frames[i];
    f.clear(lose[rng() % std::size(lose)]);
    out.push_back(f);
  }
  return out;
}

inline std::vector<CurveSet> human_curves() {
  std::vector<CurveSet> out;
  for (SkeletonFrame f : camera_frames()) {
    if (!clean_frame(f, default_adult_profile()).accepted()) throw std::runtime_error("benchmark fixture: a walk frame was rejected");
    CurveSet c = make_human_curve_set();
    require_ok(build_human_curves(f, default_adult_profile(), c), "human curves");
    out.push_back(c);
  }
  return out;
}

inline RobotTask ur5_task() {
  RobotTask t;
  t.trajectory = read_joint_trajectory_csv(data_path("robot/ur5_recorded/Movement_No1/log_q_actual.csv"));
  return t;
}

/// The first `seconds` of Movement_No1 (the "10 s UR5 task").
inline RobotTask ur5_task_seconds(double seconds) {
  RobotTask t = ur5_task();
  JointTrajectory& tr = t.trajectory;
  const double end = tr.start() + seconds;
  std::size_t n = 0;
  while (n < tr.t.size() && tr.t[n] <= end) ++n;
  tr.t.resize(n);
  tr.q.resize(n);
  return t;
}

inline const SweptVolume& robot_sweep() {
  static const SweptVolume v = [] {
    SweptVolume s(kGrid, kRobotMergeGap);
    require_ok(sweep_robot_task(RobotCapsules(ur5()), ur5_task(), {}, s), "robot sweep");
    return s;
  }();
  return v;
}

/// Index k of a sequence of n played forwards, then backwards, and so on: consecutive indices are
/// always neighbours (a jump from the last frame back to the first would teleport the person).
inline std::size_t ping_pong(std::size_t k, std::size_t n) {
  if (n < 2) return 0;
  const std::size_t period = 2 * n - 2;
  const std::size_t i = k % period;
  return i < n ? i : period - i;
}

/// One human sweep of the paper's setting: two consecutive camera frames, caps on.
struct FrameSweep {
  SweptVolume volume;
  double t0 = 0.0;  ///< window, s on the robot sweep's clock
  double t1 = 0.0;
};

/// The walk's consecutive frame pairs, pair k swept over [t_min + 0.1 k, + 0.033] of the robot's
/// task: the person walks past the moving UR5, and some pairs meet it.
inline const std::vector<FrameSweep>& frame_sweeps() {
  static const std::vector<FrameSweep> sweeps = [] {
    const std::vector<CurveSet> curves = human_curves();
    std::vector<FrameSweep> out;
    for (std::size_t k = 0; k + 1 < curves.size(); ++k) {
      FrameSweep f{SweptVolume(kGrid), robot_sweep().t_min() + 0.1 * static_cast<double>(k), 0.0};
      f.t1 = f.t0 + 0.033;
      const CurveSet poses[2] = {curves[k], curves[k + 1]};
      const double times[2] = {f.t0, f.t1};
      require_ok(sweep_sequence(poses, times, {}, f.volume), "human sweep");
      out.push_back(std::move(f));
    }
    return out;
  }();
  return sweeps;
}

/// Whether Latency reads the calling thread's CPU time instead of the wall clock
/// (SWEEPWATCH_BENCH_CLOCK=cpu): on a shared machine a section is preempted for other people's
/// work, which the wall clock counts and the CPU time does not.
inline bool bench_clock_is_cpu() {
  static const bool cpu = [] {
    const char* clock = std::getenv("SWEEPWATCH_BENCH_CLOCK");
    return clock != nullptr && std::string_view(clock) == "cpu";
  }();
  return cpu;
}

/// Records the wall time (or with SWEEPWATCH_BENCH_CLOCK=cpu the thread's CPU time) of each timed
/// section and publishes p50 / p99 / max (µs) as counters.
class Latency {
 public:
  explicit Latency(std::size_t expected = 1 << 16) : cpu_(bench_clock_is_cpu()) { samples_.reserve(expected); }
  void start() noexcept { t0_us_ = now_us(); }
  void stop() noexcept { samples_.push_back(now_us() - t0_us_); }
  /// A sample measured elsewhere (µs), e.g. the monitor's own per-submodule timing.
  void add(double us) { samples_.push_back(us); }
  /// Counters `<prefix>p50_us`, `<prefix>p99_us`, `<prefix>max_us`.
  void publish(benchmark::State& state, const std::string& prefix = "") {
    if (samples_.empty()) return;
    std::sort(samples_.begin(), samples_.end());
    const auto at = [&](double q) { return samples_[std::min(samples_.size() - 1, static_cast<std::size_t>(q * static_cast<double>(samples_.size())))]; };
    state.counters[prefix + "p50_us"] = at(0.50);
    state.counters[prefix + "p99_us"] = at(0.99);
    state.counters[prefix + "max_us"] = samples_.back();
    double sum = 0.0;
    for (double s : samples_) sum += s;
    state.counters[prefix + "mean_us"] = sum / static_cast<double>(samples_.size());
  }

 private:
  [[nodiscard]] double now_us() const noexcept {
    if (cpu_) {
      timespec ts{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
    }
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

  bool cpu_;
  std::vector<double> samples_;
  double t0_us_ = 0.0;
};

/// The Table II columns of a run of monitor cycles: the whole process() timed here, the
/// submodules as the monitor timed them; published as `p50_us` … and `<submodule>_p50_us` ….
class CycleLatency {
 public:
  void start() noexcept { total_.start(); }
  /// After process() returned `e`.
  template <typename Event>
  void stop(const Event& e) {
    total_.stop();
    filter_.add(e.timing.filter_repair_ms * 1e3);
    curves_.add(e.timing.curves_ms * 1e3);
    sweep_.add(e.timing.sweep_ms * 1e3);
    check_.add(e.timing.check_ms * 1e3);
  }
  void publish(benchmark::State& state) {
    total_.publish(state);
    filter_.publish(state, "filter_");
    curves_.publish(state, "curves_");
    sweep_.publish(state, "sweep_");
    check_.publish(state, "check_");
  }

 private:
  Latency total_, filter_, curves_, sweep_, check_;
};

}  // namespace sweepwatch::bench
