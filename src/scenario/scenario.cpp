#include "sweepwatch/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "core/yaml_reader.hpp"
#include "scenario/scenario_sections.hpp"

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/io/source.hpp"
#include "sweepwatch/monitor/setting_ranges.hpp"

namespace sweepwatch {
namespace {

constexpr int kFormatVersion = 1;

using Yaml = detail::YamlReader;

// The waypoints of `tr` within [t0, t1] of its own clock (interpolated at both ends).
JointTrajectory clip(const JointTrajectory& tr, double t0, double t1) {
  JointTrajectory out;
  out.t.push_back(t0);
  out.q.push_back(tr.at(t0));
  for (std::size_t i = 0; i < tr.t.size(); ++i)
    if (tr.t[i] > t0 && tr.t[i] < t1) {
      out.t.push_back(tr.t[i]);
      out.q.push_back(tr.q[i]);
    }
  out.t.push_back(t1);
  out.q.push_back(tr.at(t1));
  return out;
}

RobotTask hold(const JointVector& q, double from, double to, const std::string& name) {
  RobotTask t;
  t.name = name;
  t.trajectory.t = {0.0, to - from};
  t.trajectory.q = {q, q};
  t.start_time_s = from;
  return t;
}

// A simulated tracker's settings (`human.tracker`, an entry of `human.cameras`) over `t`'s values.
TrackerModel read_tracker(const Yaml& y, const YAML::Node& tr, const std::string& path, TrackerModel t) {
  if (tr["camera"]) t.camera_position = y.vec3(tr["camera"], path + ".camera");
  if (tr["look_at"]) t.look_at = y.vec3(tr["look_at"], path + ".look_at");
  t.noise_torso_m = y.number_in(tr, "noise_torso", path + ".noise_torso", t.noise_torso_m, kTrackerNoiseRange);
  t.noise_limb_m = y.number_in(tr, "noise_limb", path + ".noise_limb", t.noise_limb_m, kTrackerNoiseRange);
  t.noise_extremity_m = y.number_in(tr, "noise_extremity", path + ".noise_extremity", t.noise_extremity_m, kTrackerNoiseRange);
  t.dropout_probability = y.number_in(tr, "dropout", path + ".dropout", t.dropout_probability, kProbabilityRange);
  t.wild_probability = y.number_in(tr, "wild", path + ".wild", t.wild_probability, kProbabilityRange);
  t.occlusion_edge_m = y.number_in(tr, "occlusion_edge", path + ".occlusion_edge", t.occlusion_edge_m, kOcclusionEdgeRange);
  if (tr["occlusion"]) t.occlusion = y.as<bool>(tr["occlusion"], path + ".occlusion", "true or false");
  if (tr["seed"]) t.seed = y.as<std::uint64_t>(tr["seed"], path + ".seed", "a non-negative integer");
  return t;
}

// A simulated camera that monitor.prediction: estimator is told has σ = 0 (zero_noise_key) is
// refused here, naming the field (as `human.noise: 0` is), rather than by the estimator's constructor.
void refuse_noiseless_camera_for_the_estimator(const Yaml& y, const YAML::Node& tr, const std::string& path, const TrackerModel& t) {
  if (const char* key = zero_noise_key(t))
    throw InputError(y.file(), tr[key] ? Yaml::line(tr[key]) : Yaml::line(tr), path + "." + key,
                     "must be > 0 with monitor.prediction: estimator, which weighs each measurement by 1/sigma^2");
}

// What the cameras of `s.cameras` deliver, camera 0's frames as s.camera (the one stream the monitor
// takes today).
void simulate_scenario_cameras(Scenario& s) {
  s.camera_deliveries = simulate_cameras(s.human, s.robot, s.schedule, s.cameras, &s.camera_stats);
  s.camera.frames.clear();
  for (const CameraDelivery& d : s.camera_deliveries)
    if (d.frame.camera_id == 0) s.camera.frames.push_back(d.frame);
  s.camera.nominal_rate_hz = s.cameras.front().rate_hz;
  s.tracker_stats = s.camera_stats.front();
}

// One person's source, placement, clip and start time (`human` or an entry of `humans`, at `path`).
ScenarioPerson read_person(const Yaml& y, const YAML::Node& h, const std::string& path) {
  const std::string& file = y.file();
  SourceOptions so;
  if (h["rate"]) so.rate_hz = y.number_in(h, "rate", path + ".rate", 30.0, kSourceRateRange);
  so.T_world_source = detail::read_placement(y, h, "placement", path + ".placement");
  HierarchyMotion hierarchy;
  Recording rec = read_source(y.relative_path(y.require(h, "source", path + ".source"), path + ".source"), so, &hierarchy);
  const double first = rec.frames.front().timestamp;
  double clip0 = first;
  double clip1 = rec.frames.back().timestamp;
  if (h["clip"]) {
    const std::vector<double> c = y.numbers(h["clip"], path + ".clip", 2);
    clip0 = first + c[0];
    clip1 = first + c[1];
    if (!(clip1 > clip0)) throw InputError(file, Yaml::line(h["clip"]), path + ".clip", "end must be after start");
  }
  const double start = y.number_in(h, "start_time", path + ".start_time", 0.0, kScenarioTimeRange);
  ScenarioPerson p;
  p.human.source = rec.source;
  p.human.format = rec.format;
  p.human.nominal_rate_hz = rec.nominal_rate_hz;
  // The hierarchy (BVH: one frame per frame read) keeps its points and exactly the frames kept,
  // at their times.
  const bool has_hierarchy = hierarchy.frame_count() > 0;
  p.hierarchy.names = hierarchy.names;
  p.hierarchy.parents = hierarchy.parents;
  p.hierarchy.coco_points = hierarchy.coco_points;
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    SkeletonFrame f = rec.frames[i];
    if (f.timestamp < clip0 - 1e-9 || f.timestamp > clip1 + 1e-9) continue;
    f.timestamp = start + (f.timestamp - clip0);
    p.human.frames.push_back(f);
    if (has_hierarchy) p.hierarchy.add_frame(f.timestamp, hierarchy.frame(i));
  }
  if (p.human.frames.size() < 2) throw InputError(file, Yaml::line(h), path + ".clip", "fewer than two frames");
  if (const double span = p.human.frames.back().timestamp - p.human.frames.front().timestamp; !(span <= kMaxScenarioSpan_s))
    throw InputError(file, Yaml::line(h), path + ".clip",
                     "spans " + std::to_string(span) + " s; a scenario spans at most " + std::to_string(kMaxScenarioSpan_s) + " s");
  return p;
}

// Every person's motion, person 0 first.
std::vector<Recording> people_motions(const Scenario& s) {
  std::vector<Recording> out;
  out.reserve(s.person_count());
  for (std::size_t i = 0; i < s.person_count(); ++i) out.push_back(s.person_motion(i));
  return out;
}

// Several people: what the cameras (s.cameras, or the one tracker, or clean frames at the camera
// rate) deliver of every person, each frame with its camera's track id for that person; s.camera
// is the first person's frames of camera 0.
void simulate_scenario_people(Scenario& s) {
  const std::vector<Recording> people = people_motions(s);
  if (!s.cameras.empty() || s.tracker) {
    const std::vector<TrackerModel> cameras = s.cameras.empty() ? std::vector<TrackerModel>{*s.tracker} : s.cameras;
    s.camera_deliveries = simulate_cameras_for_people(people, s.robot, s.schedule, cameras, &s.camera_stats);
    s.tracker_stats = s.camera_stats.front();
  } else {
    s.camera_deliveries.clear();
    for (std::size_t p = 0; p < people.size(); ++p)
      for (SkeletonFrame f : at_camera_rate(people[p], s.camera_rate_hz).frames) {
        f.person_id = simulated_track_id(p, people.size(), 0);
        s.camera_deliveries.push_back({f.timestamp, f});
      }
    order_by_arrival(s.camera_deliveries);
  }
  const std::uint32_t first = simulated_track_id(0, people.size(), 0);
  s.camera.frames.clear();
  for (const CameraDelivery& d : s.camera_deliveries)
    if (d.frame.camera_id == 0 && d.frame.person_id == first) s.camera.frames.push_back(d.frame);
  s.camera.nominal_rate_hz = s.cameras.empty() ? s.camera_rate_hz : s.cameras.front().rate_hz;
}

}  // namespace

namespace detail {

FileHeader read_file_header(const Yaml& y, const YAML::Node& root, const char* version_key, int version, const std::string& file_stem) {
  const double found = y.number(y.require(root, version_key, version_key), version_key);
  if (found != version) throw InputError(y.file(), Yaml::line(root[version_key]), version_key, "unsupported version");
  FileHeader h;
  h.name = root["name"] ? y.as<std::string>(root["name"], "name", "a string") : file_stem;
  if (root["description"]) h.description = y.as<std::string>(root["description"], "description", "a string");
  return h;
}

// {xyz: [x, y, z], yaw_deg: a} → a placement (rotation about z, then translation).
Eigen::Isometry3d read_placement(const Yaml& y, const YAML::Node& parent, const char* key, const std::string& path) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const YAML::Node n = y.section(parent[key], path);
  if (!n) return T;
  const std::vector<double> xyz = n["xyz"] ? y.numbers(n["xyz"], path + ".xyz", 3) : std::vector<double>{0, 0, 0};
  const double yaw = y.number_or(n, "yaw_deg", path + ".yaw_deg", 0.0);
  T = Eigen::Translation3d(xyz[0], xyz[1], xyz[2]) * Eigen::AngleAxisd(yaw * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  return T;
}

CameraNoise read_camera_noise(const Yaml& y, const YAML::Node& node, const std::string& path, CameraNoise noise) {
  const YAML::Node n = y.section(node, path);
  PerJointClass& sigma = noise.sigma_m;
  sigma.torso = y.number_in(n, "torso", path + ".torso", sigma.torso, kMeasurementNoiseRange);
  sigma.limb = y.number_in(n, "limb", path + ".limb", sigma.limb, kMeasurementNoiseRange);
  sigma.extremity = y.number_in(n, "extremity", path + ".extremity", sigma.extremity, kMeasurementNoiseRange);
  return noise;
}

namespace {

// `node` as one of the names `from_name` reads (listed in `names`), refused naming them otherwise.
template <typename Value, typename FromName>
Value read_name(const Yaml& y, const YAML::Node& node, const std::string& field, FromName from_name, const char* names) {
  Value value{};
  if (!from_name(y.as<std::string>(node, field, names), value)) throw InputError(y.file(), Yaml::line(node), field, std::string("expected ") + names);
  return value;
}

}  // namespace

PredictionMode read_prediction_mode(const Yaml& y, const YAML::Node& node, const std::string& field) {
  return read_name<PredictionMode>(y, node, field, prediction_mode_from_name, "paper, none, constant-velocity or estimator");
}

MotionModel read_motion_model(const Yaml& y, const YAML::Node& node, const std::string& field) {
  return read_name<MotionModel>(y, node, field, motion_model_from_name, "constant-velocity, constant-acceleration or imm");
}

PlausibilityRule read_plausibility_rule(const Yaml& y, const YAML::Node& node, const std::string& field) {
  return read_name<PlausibilityRule>(y, node, field, plausibility_rule_from_name, "whole-frame or per-joint");
}

void read_monitor_section(const Yaml& y, const YAML::Node& root, MonitorSettings& m) {
  const std::string& file = y.file();
  if (const YAML::Node mon = y.section(root["monitor"], "monitor")) {
    m.grid_spacing_m = y.number_in(mon, "grid", "monitor.grid", m.grid_spacing_m, kGridSpacingRange);
    if (mon["prediction"]) m.prediction.mode = read_prediction_mode(y, mon["prediction"], "monitor.prediction");
    if (mon["estimator_model"]) {
      m.estimator.model = read_motion_model(y, mon["estimator_model"], "monitor.estimator_model");
      if (m.prediction.mode != PredictionMode::Estimator)
        throw InputError(file, Yaml::line(mon["estimator_model"]), "monitor.estimator_model",
                         "is the joint estimator's motion model, but the monitor does not predict with the estimator: "
                         "set monitor.prediction: estimator, or remove estimator_model");
    }
    PredictionSettings& p = m.prediction;
    p.shift_s = y.number_in(mon, "prediction_shift", "monitor.prediction_shift", p.shift_s, kPredictionShiftRange);
    p.max_speed_mps = y.number_in(mon, "max_prediction_speed", "monitor.max_prediction_speed", p.max_speed_mps, kMaxPredictionSpeedRange);
    p.velocity_time_constant_s = y.number_in(mon, "velocity_time_constant", "monitor.velocity_time_constant",
                                             p.velocity_time_constant_s, kVelocityTimeConstantRange);
    p.limb_horizon_s = y.number_in(mon, "limb_horizon", "monitor.limb_horizon", p.limb_horizon_s, kLimbHorizonRange);
    p.uncertainty_sigmas = y.number_in(mon, "uncertainty_sigmas", "monitor.uncertainty_sigmas", p.uncertainty_sigmas, kUncertaintySigmasRange);
    p.max_uncertainty_margin_m = y.number_in(mon, "max_uncertainty_margin", "monitor.max_uncertainty_margin", p.max_uncertainty_margin_m,
                                             kMaxUncertaintyMarginRange);
    m.carry.hidden_s = y.number_in(mon, "carry_hidden", "monitor.carry_hidden", m.carry.hidden_s, kCarryHiddenRange);
    if (mon["carry_hands"]) m.carry.hands_while_hidden = y.as<bool>(mon["carry_hands"], "monitor.carry_hands", "true or false");
    m.carry.near_robot_m = y.number_in(mon, "carry_near_robot", "monitor.carry_near_robot", m.carry.near_robot_m, kCarryNearRobotRange);
    m.stale_timeout_s = y.number_in(mon, "stale_timeout", "monitor.stale_timeout", m.stale_timeout_s, kStaleTimeoutRange);
    if (mon["stop_horizon"])
      throw InputError(file, Yaml::line(mon["stop_horizon"]), "monitor.stop_horizon",
                       "replaced by the graded reaction: the robot's stop (robot.stopping) and monitor.reaction decide "
                       "(README, \"Reaction\"); remove it");
    if (const YAML::Node re = y.section(mon["reaction"], "monitor.reaction")) {
      ReactionSettings& rs = m.reaction;
      rs.cycle_s = y.number_in(re, "cycle", "monitor.reaction.cycle", rs.cycle_s, kReactionCycleRange);
      rs.human_speed_mps = y.number_in(re, "human_speed", "monitor.reaction.human_speed", rs.human_speed_mps, kHumanSpeedRange);
      rs.resume_after_s = y.number_in(re, "resume_after", "monitor.reaction.resume_after", rs.resume_after_s, kResumeAfterRange);
      rs.speed_ramp_up_per_s =
          y.number_in(re, "speed_ramp_up", "monitor.reaction.speed_ramp_up", rs.speed_ramp_up_per_s, kSpeedRampUpRange);
    }
    m.collision.safety_margin_m = y.number_in(mon, "safety_margin", "monitor.safety_margin", 0.0, kSafetyMarginRange);
    m.collision.time_tolerance_s = y.number_in(mon, "time_tolerance", "monitor.time_tolerance", 0.0, kTimeToleranceRange);
    if (mon["caps"])
      throw InputError(file, Yaml::line(mon["caps"]), "monitor.caps",
                       "replaced by monitor.interior: the body's interior is swept as a solid moving with its curves "
                       "(docs/DESIGN.md 6.3), not as split caps");
    if (mon["interior"]) m.sweep.interior = y.as<bool>(mon["interior"], "monitor.interior", "true or false");
    if (mon["profile"]) m.profile = load_body_profile(y.relative_path(mon["profile"], "monitor.profile"));
    if (mon["plausibility"]) m.plausibility = read_plausibility_rule(y, mon["plausibility"], "monitor.plausibility");
    if (mon["unplaced_reach"])
      m.unplaced_reach = read_name<ReachRule>(y, mon["unplaced_reach"], "monitor.unplaced_reach", reach_rule_from_name, "off, arms or limbs");
  }
}

void read_people_section(const Yaml& y, const YAML::Node& root, PeopleSettings& people) {
  const YAML::Node mon = y.section(root["monitor"], "monitor");
  if (!mon) return;
  people.max_people = static_cast<std::size_t>(
      y.whole_number_in(mon, "max_people", "monitor.max_people", static_cast<double>(people.max_people), kMaxPeopleRange));
  people.leave_distance_m = y.number_in(mon, "leave_distance", "monitor.leave_distance", people.leave_distance_m, kLeaveDistanceRange);
}

void apply_camera_rate(const Yaml& y, const YAML::Node& root, double camera_rate_hz, MonitorSettings& m) {
  const std::string& file = y.file();
  m.reaction.camera_period_s = 1.0 / camera_rate_hz;
  if (!root["monitor"] || !root["monitor"]["stale_timeout"]) {
    m.stale_timeout_s = 3.0 / camera_rate_hz;
  } else if (m.stale_timeout_s > kMaxStaleTimeoutPeriods / camera_rate_hz + 1e-12) {
    throw InputError(file, Yaml::line(root["monitor"]["stale_timeout"]), "monitor.stale_timeout",
                     "must be at most " + std::to_string(static_cast<int>(kMaxStaleTimeoutPeriods)) + " camera periods (" +
                         std::to_string(kMaxStaleTimeoutPeriods / camera_rate_hz) + " s at " + std::to_string(camera_rate_hz) +
                         " Hz)");
  }
}

RobotSection read_robot_section(const Yaml& y, const YAML::Node& root, double t_begin, double t_end, MonitorSettings& m) {
  const std::string& file = y.file();
  RobotSection out;
  const YAML::Node r = y.section(y.require(root, "robot", "robot"), "robot");
  if (r["urdf"]) {
    out.model = load_urdf_robot(y.relative_path(r["urdf"], "robot.urdf"),
                                r["base_link"] ? y.as<std::string>(r["base_link"], "robot.base_link", "a link name") : "base_link",
                                r["tip_link"] ? y.as<std::string>(r["tip_link"], "robot.tip_link", "a link name") : "tool0");
  } else {
    const auto name = r["model"] ? y.as<std::string>(r["model"], "robot.model", "a model name") : std::string("ur5");
    try {
      out.model = builtin_robot(name);
    } catch (const std::invalid_argument& e) {
      throw InputError(file, Yaml::line(r["model"]), "robot.model", e.what());
    }
  }
  out.model.T_world_base = read_placement(y, r, "base", "robot.base");
  out.margin_m = y.number_in(r, "margin", "robot.margin", 0.0, kRobotMarginRange);
  m.reaction.intrusion_m = out.margin_m;
  // The robot's stop: all three figures from the file, or the built-in model's (with its source).
  if (const YAML::Node st = y.section(r["stopping"], "robot.stopping")) {
    StoppingProfile& p = m.reaction.stopping;
    p.stopping_time_s = y.number_in(st, "time", "robot.stopping.time", 0.0, kStoppingTimeRange);
    p.stopping_distance_m = y.number_in(st, "distance", "robot.stopping.distance", 0.0, kStoppingDistanceRange);
    p.reference_speed_mps = y.number_in(st, "reference_speed", "robot.stopping.reference_speed", 0.0, kStoppingReferenceSpeedRange);
    for (const char* key : {"time", "distance", "reference_speed"})
      if (!st[key]) throw InputError(file, Yaml::line(st), std::string("robot.stopping.") + key, "missing (give time, distance and reference_speed)");
    p.source = st["source"] ? y.as<std::string>(st["source"], "robot.stopping.source", "a string") : file;
  } else if (r["urdf"]) {
    throw InputError(file, Yaml::line(r), "robot.stopping",
                     "a URDF robot has no built-in stop: give robot.stopping (time, distance, reference_speed)");
  } else {
    m.reaction.stopping = builtin_stopping_profile(out.model.name);
  }
  const YAML::Node tasks = y.require(r, "tasks", "robot.tasks");
  if (!tasks.IsSequence() || tasks.size() == 0) throw InputError(file, Yaml::line(tasks), "robot.tasks", "expected a list of tasks");
  TaskSchedule planned;
  double cursor = t_begin;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string base = "robot.tasks[" + std::to_string(i) + "]";
    const YAML::Node t = y.section(tasks[i], base);
    RobotTask task;
    task.name = t["name"] ? y.as<std::string>(t["name"], base + ".name", "a string") : "task " + std::to_string(i + 1);
    task.start_time_s = y.number_in(t, "start_time", base + ".start_time", cursor, kScenarioTimeRange);
    if (t["hold"]) {
      const std::vector<double> q = y.numbers(t["hold"], base + ".hold", kRobotDof);
      const double duration = y.number_in(t, "duration", base + ".duration", 1.0, kHoldDurationRange);
      JointVector qv;
      for (std::size_t k = 0; k < kRobotDof; ++k) qv[static_cast<Eigen::Index>(k)] = q[k];
      task = hold(qv, task.start_time_s, task.start_time_s + duration, task.name);
    } else {
      const std::filesystem::path csv = y.relative_path(y.require(t, "trajectory", base + ".trajectory"), base + ".trajectory");
      JointTrajectory tr = read_joint_trajectory_csv(csv);
      if (t["clip"]) {
        const std::vector<double> c = y.numbers(t["clip"], base + ".clip", 2);
        if (!(c[1] > c[0])) throw InputError(file, Yaml::line(t["clip"]), base + ".clip", "end must be after start");
        tr = clip(tr, tr.start() + c[0], tr.start() + c[1]);
      }
      task.trajectory = std::move(tr);
    }
    if (!planned.empty() && task.start_time_s < planned.back().start_time_s + planned.back().trajectory.duration() - 1e-9)
      throw InputError(file, Yaml::line(t), base + ".start_time", "overlaps the previous task");
    cursor = task.start_time_s + task.trajectory.duration();
    if (!kScenarioTimeRange.contains(cursor))
      throw InputError(file, Yaml::line(t), base, "ends at " + std::to_string(cursor) + " s: the schedule's clock " + kScenarioTimeRange.describe());
    planned.push_back(std::move(task));
  }
  // Fill every gap with the robot holding its pose: before the first task, between tasks, after.
  if (planned.front().start_time_s > t_begin)
    out.schedule.push_back(hold(planned.front().trajectory.q.front(), t_begin, planned.front().start_time_s, "hold"));
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const double end = planned[i].start_time_s + planned[i].trajectory.duration();
    const JointVector last = planned[i].trajectory.q.back();
    out.schedule.push_back(planned[i]);
    const double next_start = i + 1 < planned.size() ? planned[i + 1].start_time_s : t_end;
    if (next_start > end + 1e-9) out.schedule.push_back(hold(last, end, next_start, "hold"));
  }
  return out;
}

}  // namespace detail

const char* zero_noise_key(const TrackerModel& camera) noexcept {
  if (!(camera.noise_torso_m > 0.0)) return "noise_torso";
  if (!(camera.noise_limb_m > 0.0)) return "noise_limb";
  if (!(camera.noise_extremity_m > 0.0)) return "noise_extremity";
  return nullptr;
}

Recording at_camera_rate(const Recording& human, double rate_hz) {
  Recording camera = human;
  camera.frames.clear();
  double next = human.frames.front().timestamp;
  for (const SkeletonFrame& f : human.frames) {
    if (f.timestamp + 1e-9 < next) continue;
    camera.frames.push_back(f);
    next += 1.0 / rate_hz;
  }
  camera.nominal_rate_hz = rate_hz;
  return camera;
}

void match_estimator_to_cameras(Scenario& s) {
  const auto noise = [](const TrackerModel& t) { return CameraNoise{{t.noise_torso_m, t.noise_limb_m, t.noise_extremity_m}}; };
  std::vector<CameraNoise>& cameras = s.monitor.estimator.cameras;
  cameras.assign(1, s.source_noise.value_or(CameraNoise{}));
  if (s.tracker) cameras.front() = noise(*s.tracker);
  if (!s.cameras.empty()) cameras.clear();
  for (const TrackerModel& t : s.cameras) {
    if (t.camera_id >= cameras.size()) cameras.resize(t.camera_id + 1);
    cameras[t.camera_id] = noise(t);
  }
}

void place_human(Scenario& s, const Eigen::Isometry3d& T_world_new_world) {
  match_estimator_to_cameras(s);
  for (SkeletonFrame& f : s.human.frames) f.transform(T_world_new_world);
  s.human_hierarchy.transform(T_world_new_world);
  for (ScenarioPerson& p : s.more_people) {
    for (SkeletonFrame& f : p.human.frames) f.transform(T_world_new_world);
    p.hierarchy.transform(T_world_new_world);
  }
  if (!s.more_people.empty()) {
    simulate_scenario_people(s);
    return;
  }
  if (!s.cameras.empty()) {
    simulate_scenario_cameras(s);
    return;
  }
  s.camera = s.tracker ? simulate_tracker(s.human, s.robot, s.schedule, *s.tracker, &s.tracker_stats)
                       : at_camera_rate(s.human, s.camera_rate_hz);
}

Scenario load_scenario(const std::filesystem::path& path) {
  const std::string file = path.string();
  const Yaml y{file};
  const YAML::Node root = y.load();
  detail::FileHeader header = detail::read_file_header(y, root, "sweepwatch_scenario", kFormatVersion, path.stem().string());
  Scenario s;
  s.file = path;
  s.name = std::move(header.name);
  s.description = std::move(header.description);

  // Monitor settings first: the prediction shift sets the scenario's end.
  MonitorSettings& m = s.monitor;
  detail::read_monitor_section(y, root, m);

  // Humans: `human:` (one person) or `humans:` (a list, issue 13), and what sees them: the
  // camera keys of `human:`, or the `tracking:` section of the list form.
  if (root["human"] && root["humans"])
    throw InputError(file, Yaml::line(root["humans"]), "humans", "give either human (one person) or humans (a list), not both");
  const bool listed = static_cast<bool>(root["humans"]);
  if (const YAML::Node list = y.list(root["humans"], "humans")) {
    if (list.size() == 0) throw InputError(file, Yaml::line(list), "humans", "expected at least one person");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string base = "humans[" + std::to_string(i) + "]";
      const YAML::Node h = y.section(list[i], base);
      if (!h) throw InputError(file, Yaml::line(list), base, "expected a mapping with id and source");
      for (const char* key : {"camera_rate", "tracker", "cameras"})
        if (h[key]) throw InputError(file, Yaml::line(h[key]), base + "." + key, "the cameras see every person: give it in tracking:");
      const std::string id = y.as<std::string>(y.require(h, "id", base + ".id"), base + ".id", "a string");
      if (id.empty()) throw InputError(file, Yaml::line(h["id"]), base + ".id", "must not be empty");
      for (std::size_t k = 0; k < i; ++k)
        if (y.as<std::string>(list[k]["id"], "humans[" + std::to_string(k) + "].id", "a string") == id)
          throw InputError(file, Yaml::line(h["id"]), base + ".id",
                           "'" + id + "' is the id of humans[" + std::to_string(k) + "] too: ids must be unique");
      ScenarioPerson person = read_person(y, h, base);
      person.id = id;
      if (i == 0) {
        s.human_id = id;
        s.human = std::move(person.human);
        s.human_hierarchy = std::move(person.hierarchy);
      } else {
        s.more_people.push_back(std::move(person));
      }
    }
  } else {
    if (root["tracking"])
      throw InputError(file, Yaml::line(root["tracking"]), "tracking", "belongs to the humans: form; with human: give the cameras there");
    const YAML::Node h = y.section(y.require(root, "human", "human"), "human");
    ScenarioPerson person = read_person(y, h, "human");
    s.human = std::move(person.human);
    s.human_hierarchy = std::move(person.hierarchy);
  }
  // The node with camera_rate, tracker and cameras (tracking: may be absent).
  const YAML::Node h = listed ? y.section(root["tracking"], "tracking") : y.section(root["human"], "human");
  const std::string at = listed ? "tracking." : "human.";
  const std::size_t h_line = h ? Yaml::line(h) : Yaml::line(root);
  const double recorded_rate = s.human.nominal_rate_hz > 0 ? s.human.nominal_rate_hz : 30.0;
  if ((!h || !h["camera_rate"]) && !kCameraRateRange.contains(recorded_rate))
    throw InputError(file, h_line, at + "camera_rate",
                     "the recording's " + std::to_string(recorded_rate) + " Hz is no camera rate (" + kCameraRateRange.describe() +
                         "): give camera_rate");
  s.camera_rate_hz = h ? y.number_in(h, "camera_rate", at + "camera_rate", recorded_rate, kCameraRateRange) : recorded_rate;
  if (const YAML::Node tr = h ? y.section(h["tracker"], at + "tracker") : YAML::Node(YAML::NodeType::Undefined)) {
    TrackerModel t;
    t.rate_hz = s.camera_rate_hz;
    s.tracker = read_tracker(y, tr, at + "tracker", t);
    if (m.prediction.mode == PredictionMode::Estimator) refuse_noiseless_camera_for_the_estimator(y, tr, at + "tracker", *s.tracker);
  }
  if (const YAML::Node cams = h ? y.list(h["cameras"], at + "cameras") : YAML::Node(YAML::NodeType::Undefined)) {
    if (s.tracker) throw InputError(file, Yaml::line(cams), at + "cameras", "give either tracker (one camera) or cameras, not both");
    if (cams.size() == 0) throw InputError(file, Yaml::line(cams), at + "cameras", "expected at least one camera");
    for (std::size_t i = 0; i < cams.size(); ++i) {
      const std::string base = at + "cameras[" + std::to_string(i) + "]";
      const YAML::Node c = y.section(cams[i], base);
      TrackerModel t;
      t.camera_id = static_cast<std::uint32_t>(i);
      t.rate_hz = y.number_in(c, "rate", base + ".rate", s.camera_rate_hz, kCameraRateRange);
      t.latency_s = y.number_in(c, "latency", base + ".latency", 0.0, kCameraLatencyRange);
      t.start_offset_s = y.number_in(c, "start_offset", base + ".start_offset", 0.0, kCameraStartOffsetRange);
      s.cameras.push_back(read_tracker(y, c, base, t));
      if (m.prediction.mode == PredictionMode::Estimator) refuse_noiseless_camera_for_the_estimator(y, c, base, s.cameras.back());
    }
  }
  if (h && h["noise"]) {
    if (s.tracker || !s.cameras.empty())
      throw InputError(file, Yaml::line(h["noise"]), at + "noise",
                       "is the recording's own noise; a simulated tracker's is its noise_torso, noise_limb, noise_extremity");
    s.source_noise = detail::read_camera_noise(y, h["noise"], at + "noise", CameraNoise{});
  }
  if (s.cameras.size() > 1 && m.prediction.mode != PredictionMode::Estimator)
    throw InputError(file, Yaml::line(h["cameras"]), at + "cameras",
                     "several cameras are fused by the joint estimator: set monitor.prediction: estimator");
  // How the monitor tells people apart.
  if (s.person_count() > kMaxPeople)
    throw InputError(file, Yaml::line(root["humans"]), "humans",
                     std::to_string(s.person_count()) + " people; the monitor watches at most " + std::to_string(kMaxPeople));
  s.people.max_people = root["humans"] ? std::max<std::size_t>(4, s.person_count()) : 1;
  detail::read_people_section(y, root, s.people);
  s.camera = at_camera_rate(s.human, s.camera_rate_hz);
  detail::apply_camera_rate(y, root, s.camera_rate_hz, m);
  s.t_begin = s.camera.frames.front().timestamp;
  double last_frame = s.camera.frames.back().timestamp;
  for (const ScenarioPerson& p : s.more_people) {  // the scenario spans every person's frames
    const Recording seen = at_camera_rate(p.human, s.camera_rate_hz);
    s.t_begin = std::min(s.t_begin, seen.frames.front().timestamp);
    last_frame = std::max(last_frame, seen.frames.back().timestamp);
  }
  if (const double span = last_frame - s.t_begin; !(span <= kMaxScenarioSpan_s))
    throw InputError(file, Yaml::line(root["humans"]), "humans",
                     "span " + std::to_string(span) + " s together; a scenario spans at most " + std::to_string(kMaxScenarioSpan_s) + " s");
  s.t_end = last_frame + (m.prediction.mode != PredictionMode::None ? m.prediction.shift_s : 0.0) + 0.1;

  // Robot.
  detail::RobotSection robot = detail::read_robot_section(y, root, s.t_begin, s.t_end, m);
  s.robot = std::move(robot.model);
  s.robot_margin_m = robot.margin_m;
  s.schedule = std::move(robot.schedule);
  match_estimator_to_cameras(s);
  if (!s.more_people.empty()) {  // every camera sees every person, and the robot
    simulate_scenario_people(s);
    if (s.camera.frames.empty()) throw InputError(file, Yaml::line(root["humans"]), "humans[0]", "no camera delivered a frame of this person");
    return s;
  }
  if (s.tracker) {  // the camera sees the robot too: simulate once the schedule is known
    s.camera = simulate_tracker(s.human, s.robot, s.schedule, *s.tracker, &s.tracker_stats);
    if (s.camera.frames.empty()) throw InputError(file, 0, "human.tracker", "the simulated tracker delivered no frame");
  }
  if (!s.cameras.empty()) {
    simulate_scenario_cameras(s);
    if (s.camera.frames.empty()) throw InputError(file, 0, "human.cameras[0]", "the simulated camera delivered no frame");
  }
  return s;
}

}  // namespace sweepwatch
