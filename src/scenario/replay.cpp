#include "sweepwatch/scenario/replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "sweepwatch/human/body_part.hpp"

namespace sweepwatch {

RobotModel swept_robot_model(const Scenario& s) {
  RobotModel inflated = s.robot;
  for (double& r : inflated.link_radius_m) r += s.robot_margin_m;
  return inflated;
}

RobotSweepKey schedule_sweep_key(const Scenario& s, double merge_gap_s) {
  return robot_sweep_key(swept_robot_model(s), s.schedule, s.monitor.grid_spacing_m, merge_gap_s);
}

SweptVolume cached_schedule_sweep(const Scenario& s, const std::filesystem::path& cache, double merge_gap_s) {
  const RobotSweepKey key = schedule_sweep_key(s, merge_gap_s);
  if (std::filesystem::exists(cache)) return load_robot_sweep(cache, key);
  SweptVolume v = sweep_schedule(s, merge_gap_s);
  save_robot_sweep(cache, key, v);
  return v;
}

SweptVolume sweep_schedule(const Scenario& s, double merge_gap_s) {
  SweptVolume v(s.monitor.grid_spacing_m, merge_gap_s);
  const RobotCapsules robot(swept_robot_model(s));
  for (const RobotTask& task : s.schedule) {
    const SweepStatus st = sweep_robot_task(robot, task, {}, v);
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

std::string format_event(const MonitorEvent& e, std::int32_t person) {
  // Keys in this order; a NaN or infinite number is written as null.
  nlohmann::ordered_json j;
  j["seq"] = e.sequence;
  j["t"] = e.time;
  j["kind"] = e.has_frame ? "frame" : "tick";
  j["camera"] = e.camera_id;
  if (person != Association::kNone) j["person"] = person;
  j["verdict"] = to_string(e.verdict);
  j["speed_scale"] = e.speed_scale;
  j["reason"] = to_string(e.reason);
  j["accepted"] = e.frame_accepted;
  j["since_accepted"] = e.since_accepted_s;
  if (e.has_frame && !e.clean.accepted() && e.reason != VerdictReason::TimeNotIncreasing) j["rejection"] = rejection_detail(e.clean);
  if (!e.continuity.same_body) j["jump"] = {{"moved", e.continuity.jump_m}, {"limit", e.continuity.limit_m}};
  if (e.estimated) {
    const FrameUpdate& u = e.estimator_update;
    j["estimator"] = {{"status", to_string(u.status)}, {"accepted", u.accepted}, {"started", u.started}, {"gated", u.gated}, {"rejected", u.rejected}};
    if (e.frame_accepted) {
      const PartMargins& m = e.uncertainty;
      j["uncertainty"] = {{"r_arm", m.r_arm},   {"l_arm", m.l_arm},   {"r_hand", m.r_hand}, {"l_hand", m.l_hand}, {"r_leg", m.r_leg},
                          {"l_leg", m.l_leg},   {"r_foot", m.r_foot}, {"l_foot", m.l_foot}, {"torso", m.torso},   {"head", m.head}};
    }
  }
  if (e.frame_accepted && e.clean.joints_dropped != 0) {  // monitor.plausibility: per-joint
    nlohmann::ordered_json dropped = nlohmann::ordered_json::array();
    for (Joint joint : kAllJoints)
      if ((e.clean.joints_dropped >> index(joint) & 1U) != 0) dropped.push_back(joint_name(joint));
    j["dropped"] = std::move(dropped);
  }
  if (e.frame_accepted) {
    nlohmann::ordered_json repaired = nlohmann::ordered_json::array();
    for (Joint joint : kAllJoints)
      if (e.repaired[joint].repaired())
        repaired.push_back(std::string(joint_name(joint)) + "->" + std::string(joint_name(e.repaired[joint].mapped_to)));
    j["repaired"] = std::move(repaired);
    if (e.reach.joints != 0) {  // monitor.unplaced_reach: the joints swept with their reach
      nlohmann::ordered_json reach = nlohmann::ordered_json::array();
      for (Joint joint : kAllJoints)
        if ((e.reach.joints >> index(joint) & 1U) != 0) reach.push_back(joint_name(joint));
      j["reach"] = std::move(reach);
    }
    j["window"] = {e.window_begin_s, e.window_end_s};
  }
  if (e.reason == VerdictReason::CollisionPredicted && e.collision.collision) {
    const CollisionResult& c = e.collision;
    j["collision"] = {{"t", c.time},
                      {"time_to_contact", e.time_to_contact_s},
                      {"location", {c.location.x(), c.location.y(), c.location.z()}},
                      {"body_part", std::string(body_part_name(label_body_part(c.human_label)))},
                      {"curve", label_curve(c.human_label)},
                      {"segment", label_segment(c.human_label)},
                      {"link", c.robot_label + 1}};
    j["reaction"] = {{"demand", e.demand.speed_scale},
                     {"stopping_time", e.demand.stopping_time_s},
                     {"scale_by_time", e.demand.scale_by_time},
                     {"scale_by_separation", e.demand.scale_by_separation},
                     {"human_speed", e.human_speed_mps},
                     {"robot_speed", e.robot_speed_mps},
                     {"separation", e.separation_m}};
  } else {
    j["collision"] = nullptr;
  }
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string format_cell_event(const CellEvent& c) {
  nlohmann::ordered_json j;
  j["seq"] = c.sequence;
  j["t"] = c.time;
  j["kind"] = "cell";
  j["cycle"] = c.has_frame ? "frame" : "tick";
  j["verdict"] = to_string(c.verdict);
  j["speed_scale"] = c.speed_scale;
  j["reason"] = to_string(c.reason);
  j["person"] = c.person == Association::kNone ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(c.person);
  j["people"] = c.people;
  j["overflow"] = c.overflow;
  j["unassociable"] = c.unassociable;
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void write_cycle_events(std::ostream& out, const PeopleMonitor& people, const CellEvent& cell) {
  const bool several = people.max_people() > 1;
  const auto person_line = [&](std::size_t p) {
    out << format_event(people.person(p).last_event(), several ? static_cast<std::int32_t>(p) : Association::kNone) << '\n';
  };
  if (people.last_event().has_frame) {
    for (const Association& a : people.associations())
      if (a.person != Association::kNone) person_line(static_cast<std::size_t>(a.person));
  } else {
    for (std::size_t p = 0; p < people.max_people(); ++p)
      if (people.expected(p)) person_line(p);
  }
  if (several) out << format_cell_event(cell) << '\n';
}

namespace {

// What reaches the monitor, in order of arrival: every camera's deliveries (human.cameras), or the
// one camera's frames, arriving as they are captured.
std::vector<CameraDelivery> arrivals(const Scenario& scenario) {
  if (!scenario.camera_deliveries.empty()) return scenario.camera_deliveries;
  std::vector<CameraDelivery> out;
  out.reserve(scenario.camera.frames.size());
  for (const SkeletonFrame& f : scenario.camera.frames) out.push_back({f.timestamp, f});
  return out;
}

}  // namespace

ReplaySummary replay(const Scenario& scenario, const SweptVolume& robot, const ReplayOptions& o) {
  const std::vector<CameraDelivery> deliveries = arrivals(scenario);
  if (deliveries.empty()) throw std::invalid_argument("replay: the scenario's camera delivered no frame");
  if (!(scenario.camera_rate_hz >= kCameraRateRange.min && scenario.camera_rate_hz <= kCameraRateRange.max))
    throw std::invalid_argument("replay: camera rate " + std::to_string(scenario.camera_rate_hz) + " Hz " + kCameraRateRange.describe());
  if (scenario.cameras.size() > 1 && scenario.monitor.prediction.mode != PredictionMode::Estimator)
    throw std::invalid_argument("replay: several cameras are fused by the joint estimator: set monitor.prediction: estimator");
  const auto by_capture = [](const CameraDelivery& a, const CameraDelivery& b) { return a.frame.timestamp < b.frame.timestamp; };
  const double first_capture = std::min_element(deliveries.begin(), deliveries.end(), by_capture)->frame.timestamp;
  const double last_capture = std::max_element(deliveries.begin(), deliveries.end(), by_capture)->frame.timestamp;
  // At most kMaxScenarioSpan_s × the rate events: what a run may write is bounded.
  if (const double span = last_capture - first_capture; !(span <= kMaxScenarioSpan_s))
    throw std::invalid_argument("replay: the camera frames span " + std::to_string(span) + " s, more than a scenario may (" +
                                std::to_string(kMaxScenarioSpan_s) + " s)");
  // The model without the margin: the reaction's separation is surface to surface, the margin is
  // its intrusion term (reaction.hpp).
  MonitorSettings settings = scenario.monitor;
  settings.closed_loop = o.closed_loop;
  settings.robot_obeys_verdicts = o.closed_loop && o.robot_obeys_verdicts;  // the simulated robot below takes each command at once
  PeopleMonitor people(scenario.people, settings, robot, &scenario.robot);
  const bool several = people.max_people() > 1;
  ReplaySummary sum;
  sum.scenario = scenario.name;
  // Open loop the robot runs its plan: its state is the schedule's at the monitor's time. Closed
  // loop it waits at rest at the first frame's schedule time and then follows the command of the
  // last event, held until the next (the governor's robot starts stopped too).
  const ScheduleClockLimits limits = robot_clock_limits(settings.reaction);
  ScheduleClock clock(limits, first_capture, first_capture, 0.0);
  double commanded = 0.0;
  sum.robot_clock = ScheduleTimeline(limits);
  const auto robot_at = [&](double t) {
    if (!o.closed_loop) return planned_robot_state(scenario.schedule, t);
    clock.advance_to(t, commanded);
    return following_robot_state(scenario.schedule, t, clock.schedule_time(), clock.speed_scale());
  };
  std::vector<double> filter_repair, curves, sweep, check, total;
  const double period = 1.0 / scenario.camera_rate_hz;
  if (o.timing_csv != nullptr) *o.timing_csv << "seq,t,filter_repair_ms,curves_ms,sweep_ms,check_ms,total_ms\n";
  const auto wall0 = std::chrono::steady_clock::now();
  const double t0 = deliveries.front().arrival_s;
  // One person's event, handed on (written with the cycle's, emit_cell).
  auto emit_person = [&](const MonitorEvent& e, std::size_t person, const SkeletonFrame* input) {
    if (o.on_event) o.on_event(e, people.person(person), input);
    if (o.on_person_event) o.on_person_event(person, e, people.person(person), input);
  };
  // The cell's verdict after a cycle: the cycle's events written, what the robot is commanded,
  // and what the summary counts.
  auto emit_cell = [&](const CellEvent& c) {
    if (o.events != nullptr) write_cycle_events(*o.events, people, c);
    if (o.closed_loop) {
      commanded = c.speed_scale;
      sum.robot_clock.record(clock, commanded);
    }
    ++sum.events;
    if (c.verdict == Verdict::Stop) {
      ++sum.stops;
      if (c.reason == VerdictReason::CollisionPredicted && !sum.first_stop_s) {
        sum.first_stop_s = c.time;
        sum.first_predicted_contact_s = people.person(static_cast<std::size_t>(c.person)).last_event().collision.time;
      }
      if (c.reason == VerdictReason::NoData && !sum.first_no_data_stop_s) sum.first_no_data_stop_s = c.time;
    }
    if (c.verdict == Verdict::Slow) {
      ++sum.slows;
      if (!sum.first_slow_s) sum.first_slow_s = c.time;
    }
    if (o.on_cell_event) o.on_cell_event(c, people);
  };
  double last_time = -std::numeric_limits<double>::infinity();
  // One camera frame's skeletons go in together (several people: the association's cost matrix
  // spans them); one person: each frame alone, as it arrives.
  std::vector<SkeletonFrame> batch;
  batch.reserve(kMaxSkeletonsPerFrame);
  for (std::size_t d = 0; d < deliveries.size();) {
    const CameraDelivery& delivery = deliveries[d];
    const SkeletonFrame& f = delivery.frame;
    batch.clear();
    std::size_t next = d;
    while (next < deliveries.size() && (next == d || several) && deliveries[next].frame.camera_id == f.camera_id &&
           deliveries[next].frame.timestamp == f.timestamp && deliveries[next].arrival_s == delivery.arrival_s) {
      batch.push_back(deliveries[next].frame);
      ++next;
    }
    // Clock ticks across a gap in the data, one camera period apart: tick k at last + k·period,
    // a fresh product each time, so the clock advances by construction; the span bound above
    // caps their number. A late camera's frame (captured before the newest) brings none.
    if (std::isfinite(last_time))
      for (std::uint64_t k = 1;; ++k) {
        const double tick = last_time + static_cast<double>(k) * period;
        if (!(tick < f.timestamp - 0.5 * period && tick > last_time)) break;
        people.observe_robot(robot_at(tick));
        const CellEvent& c = people.tick(tick);
        for (std::size_t p = 0; p < people.max_people(); ++p)
          if (people.expected(p)) emit_person(people.person(p).last_event(), p, nullptr);
        emit_cell(c);
      }
    if (o.realtime) std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(delivery.arrival_s - t0));
    const double now = std::max(last_time, f.timestamp);  // the monitor's cycle time (monitor.hpp)
    people.observe_robot(robot_at(now));
    const CellEvent& c = people.process(batch);
    last_time = now;
    const std::span<const Association> associated = people.associations();
    for (std::size_t i = 0; i < batch.size(); ++i) {
      ++sum.frames;
      const Association a = i < associated.size() ? associated[i] : Association{.overflow = true};
      if (a.person == Association::kNone) {
        ++sum.rejected_by_reason[a.unassociable ? "no neck or hips to associate" : "too many people"];
        continue;
      }
      const MonitorEvent& e = people.person(static_cast<std::size_t>(a.person)).last_event();
      if (e.frame_accepted) {
        ++sum.frames_accepted;
        sum.joints_repaired += e.clean.repair.joints_repaired;
        sum.wild_joints_dropped += e.clean.wild_joints_dropped;
        sum.joints_dropped_beyond += e.clean.joints_dropped_beyond;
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
      emit_person(e, static_cast<std::size_t>(a.person), &batch[i]);
    }
    emit_cell(c);
    d = next;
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

}  // namespace sweepwatch
