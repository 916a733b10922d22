#include "sweepwatch/scenario/replay.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <thread>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/robot/robot_sweep_cache.hpp"

namespace sweepwatch {

RobotModel swept_robot_model(const Scenario& s) {
  RobotModel inflated = s.robot;
  for (double& r : inflated.link_radius_m) r += s.robot_margin_m;
  return inflated;
}

SweptVolume cached_schedule_sweep(const Scenario& s, const std::filesystem::path& cache, double merge_gap_s) {
  const RobotSweepKey key = robot_sweep_key(swept_robot_model(s), s.schedule, s.monitor.grid_spacing_m, merge_gap_s);
  if (std::filesystem::exists(cache)) return load_robot_sweep(cache, key);
  SweptVolume v = sweep_schedule(s, merge_gap_s);
  save_robot_sweep(cache, key, v);
  return v;
}

SweptVolume sweep_schedule(const Scenario& s, double merge_gap_s) {
  SweptVolume v(s.monitor.grid_spacing_m, merge_gap_s);
  const RobotCurveBuilder builder(swept_robot_model(s), s.monitor.grid_spacing_m);
  for (const RobotTask& task : s.schedule) {
    const SweepStatus st = sweep_robot_task(builder, task, {}, v);
    if (st != SweepStatus::Ok) throw std::runtime_error("robot sweep of task '" + task.name + "' failed: " + to_string(st));
  }
  return v;
}

SweptVolume slice_in_time(const SweptVolume& volume, double t0, double t1) {
  SweptVolume out(volume.spacing(), volume.merge_gap());
  volume.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    for (auto i = head; i != SweptVolume::kNone; i = volume.node(i).next) {
      const OccupancyInterval& iv = volume.node(i).interval;
      if (iv.t_begin <= t1 && iv.t_end >= t0) out.append_interval(k, iv);
    }
  });
  return out;
}

TimingStats timing_stats(std::vector<double> x) {
  TimingStats s;
  s.count = x.size();
  if (x.empty()) return s;
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - s.mean) * (v - s.mean);
  s.stddev = x.size() > 1 ? std::sqrt(var / static_cast<double>(x.size() - 1)) : 0.0;
  std::sort(x.begin(), x.end());
  s.median = x[x.size() / 2];
  s.p99 = x[std::min(x.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(x.size())))];
  s.max = x.back();
  return s;
}

namespace {

void number(std::string& s, double v) {
  if (!std::isfinite(v)) {
    s += "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

void key(std::string& s, const char* k) {
  s += '"';
  s += k;
  s += "\":";
}

void text(std::string& s, std::string_view v) {
  s += '"';
  for (char c : v) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  s += '"';
}

}  // namespace

std::string format_event(const MonitorEvent& e) {
  std::string s;
  s.reserve(512);
  s += '{';
  key(s, "seq");
  s += std::to_string(e.sequence);
  s += ',';
  key(s, "t");
  number(s, e.time);
  s += ',';
  key(s, "kind");
  text(s, e.has_frame ? "frame" : "tick");
  s += ',';
  key(s, "camera");
  s += std::to_string(e.camera_id);
  s += ',';
  key(s, "verdict");
  text(s, to_string(e.verdict));
  s += ',';
  key(s, "reason");
  text(s, to_string(e.reason));
  s += ',';
  key(s, "accepted");
  s += e.frame_accepted ? "true" : "false";
  s += ',';
  key(s, "since_accepted");
  number(s, e.since_accepted_s);
  if (e.has_frame && !e.clean.accepted() && e.reason != VerdictReason::TimeNotIncreasing) {
    s += ',';
    key(s, "rejection");
    text(s, rejection_detail(e.clean));
  }
  if (e.frame_accepted) {
    s += ',';
    key(s, "repaired");
    s += '[';
    bool first = true;
    for (Joint j : kAllJoints) {
      if (!e.repaired[j].repaired()) continue;
      if (!first) s += ',';
      first = false;
      std::string m(joint_name(j));
      m += "->";
      m += joint_name(e.repaired[j].mapped_to);
      text(s, m);
    }
    s += "],";
    key(s, "window");
    s += '[';
    number(s, e.window_begin_s);
    s += ',';
    number(s, e.window_end_s);
    s += ']';
  }
  s += ',';
  key(s, "collision");
  if (e.reason == VerdictReason::CollisionPredicted && e.collision.collision) {
    const CollisionResult& c = e.collision;
    s += '{';
    key(s, "t");
    number(s, c.time);
    s += ',';
    key(s, "time_to_contact");
    number(s, e.time_to_contact_s);
    s += ',';
    key(s, "location");
    s += '[';
    number(s, c.location.x());
    s += ',';
    number(s, c.location.y());
    s += ',';
    number(s, c.location.z());
    s += "],";
    key(s, "body_part");
    text(s, body_part_name(label_body_part(c.human_label)));
    s += ',';
    key(s, "curve");
    s += std::to_string(label_curve(c.human_label));
    s += ',';
    key(s, "segment");
    s += std::to_string(label_segment(c.human_label));
    s += ',';
    key(s, "link");
    s += std::to_string(c.robot_label + 1);
    s += ',';
    key(s, "voxels");
    s += std::to_string(c.colliding_voxels);
    s += '}';
  } else {
    s += "null";
  }
  s += '}';
  return s;
}

ReplaySummary replay(const Scenario& scenario, const SweptVolume& robot, const ReplayOptions& o) {
  Monitor monitor(scenario.monitor, robot);
  ReplaySummary sum;
  sum.scenario = scenario.name;
  std::vector<double> filter_repair, curves, sweep, check, total;
  const double period = 1.0 / scenario.camera_rate_hz;
  if (o.timing_csv != nullptr) *o.timing_csv << "seq,t,filter_repair_ms,curves_ms,sweep_ms,check_ms,total_ms\n";
  const auto wall0 = std::chrono::steady_clock::now();
  const double t0 = scenario.camera.frames.front().timestamp;
  auto emit = [&](const MonitorEvent& e, const SkeletonFrame* input) {
    ++sum.events;
    if (e.verdict == Verdict::Stop) {
      ++sum.stops;
      if (e.reason == VerdictReason::CollisionPredicted && !sum.first_stop_s) {
        sum.first_stop_s = e.time;
        sum.first_predicted_contact_s = e.collision.time;
      }
      if (e.reason == VerdictReason::NoData && !sum.first_no_data_stop_s) sum.first_no_data_stop_s = e.time;
    }
    if (e.verdict == Verdict::Warning) {
      ++sum.warnings;
      if (!sum.first_warning_s) sum.first_warning_s = e.time;
    }
    if (o.events != nullptr) *o.events << format_event(e) << '\n';
    if (o.on_event) o.on_event(e, monitor, input);
  };
  double last_time = -std::numeric_limits<double>::infinity();
  for (const SkeletonFrame& f : scenario.camera.frames) {
    // Clock ticks across a gap in the data, one camera period apart.
    for (double tick = last_time + period; std::isfinite(last_time) && tick < f.timestamp - 0.5 * period; tick += period)
      emit(monitor.tick(tick), nullptr);
    if (o.realtime) std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(f.timestamp - t0));
    const MonitorEvent& e = monitor.process(f);
    last_time = f.timestamp;
    ++sum.frames;
    if (e.frame_accepted) {
      ++sum.frames_accepted;
      sum.joints_repaired += e.clean.repair.joints_repaired;
      filter_repair.push_back(e.timing.filter_repair_ms);
      curves.push_back(e.timing.curves_ms);
      sweep.push_back(e.timing.sweep_ms);
      check.push_back(e.timing.check_ms);
      total.push_back(e.timing.total_ms);
    } else if (e.reason == VerdictReason::TimeNotIncreasing) {
      ++sum.rejected_by_reason["frame time not increasing"];
    } else {
      ++sum.rejected_by_reason[rejection_reason(e.clean)];
    }
    if (o.timing_csv != nullptr)
      *o.timing_csv << e.sequence << ',' << e.time << ',' << e.timing.filter_repair_ms << ',' << e.timing.curves_ms << ','
                    << e.timing.sweep_ms << ',' << e.timing.check_ms << ',' << e.timing.total_ms << '\n';
    emit(e, &f);
  }
  TimingSummary& t = sum.timing;
  t.filter_repair = timing_stats(filter_repair);
  t.curves = timing_stats(curves);
  t.sweep = timing_stats(sweep);
  t.check = timing_stats(check);
  t.total = timing_stats(total);
  const double cut = t.total.mean + 3.0 * t.total.stddev;  // the paper's outlier rule
  std::vector<double> kept;
  for (double v : total)
    if (v <= cut) kept.push_back(v);
  t.total_without_outliers = timing_stats(kept);
  t.frames_rejected = sum.frames - sum.frames_accepted;
  return sum;
}

std::string format_timing_summary(const TimingSummary& t) {
  char buf[256];
  std::string s;
  s += "                      mean ms   std ms  median ms   p99 ms   max ms   | paper mean / std ms\n";
  auto row = [&](const char* name, const TimingStats& x, const char* paper) {
    std::snprintf(buf, sizeof buf, "%-20s %8.3f %8.3f %10.3f %8.3f %8.3f   | %s\n", name, x.mean, x.stddev, x.median, x.p99, x.max, paper);
    s += buf;
  };
  row("filter + repair", t.filter_repair, "-");
  row("boundary curves", t.curves, "1.33 / 2.72");
  row("surface sweep", t.sweep, "1.45 / 3.04");
  row("collision check", t.check, "5.60 / 4.55");
  row("total (raw)", t.total, "14.08 / 61.53");
  row("total (no outliers)", t.total_without_outliers, "8.56 / 4.94");
  std::snprintf(buf, sizeof buf, "frames rejected: %zu (over %zu accepted frames timed)\n", t.frames_rejected, t.total.count);
  s += buf;
  return s;
}

}  // namespace sweepwatch
