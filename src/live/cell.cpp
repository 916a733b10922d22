#include "sweepwatch/live/cell.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "core/yaml_reader.hpp"
#include "scenario/scenario_sections.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch {
namespace {

constexpr int kFormatVersion = 1;

using Yaml = detail::YamlReader;

LiveEndpoint endpoint(const Yaml& y, const YAML::Node& n, const std::string& path) {
  const auto text = y.as<std::string>(n, path, "udp://ADDR:PORT, dds or dds:DOMAIN");
  LiveEndpoint e;
  std::string problem;
  if (!parse_live_endpoint(text, e, problem)) throw InputError(y.file(), Yaml::line(n), path, problem);
  return e;
}

std::uint32_t ipv4(const Yaml& y, const YAML::Node& n, const std::string& path) {
  std::uint32_t address = 0;
  if (!parse_ipv4(y.as<std::string>(n, path, "an IPv4 address"), address)) throw InputError(y.file(), Yaml::line(n), path, "expected an IPv4 address");
  return address;
}

// `viewer:` — the options of `run --viewer` under the same ranges; the address 127.0.0.1 unless
// the file names another (an IPv4 address, as the sockets').
viewer::ViewerOptions viewer_section(const Yaml& y, const YAML::Node& node) {
  const YAML::Node n = y.section(node, "viewer");
  viewer::ViewerOptions v;
  if (n["host"]) {
    (void)ipv4(y, n["host"], "viewer.host");
    v.host = n["host"].Scalar();
  }
  v.port = static_cast<int>(y.whole_number_in(n, "port", "viewer.port", v.port, viewer::kViewerPortRange));
  v.read_timeout_s = y.number_in(n, "read_timeout", "viewer.read_timeout", v.read_timeout_s, viewer::kViewerTimeoutRange);
  v.write_timeout_s = y.number_in(n, "write_timeout", "viewer.write_timeout", v.write_timeout_s, viewer::kViewerTimeoutRange);
  v.idle_timeout_s = y.number_in(n, "idle_timeout", "viewer.idle_timeout", v.idle_timeout_s, viewer::kViewerTimeoutRange);
  v.max_connections_per_client = static_cast<int>(y.whole_number_in(n, "max_per_client", "viewer.max_per_client",
                                                                    v.max_connections_per_client, viewer::kViewerConnectionsPerClientRange));
  v.threads = static_cast<int>(y.whole_number_in(n, "threads", "viewer.threads", v.threads, viewer::kViewerThreadsRange));
  return v;
}

// One participant serves a cell: its DDS input and outputs share one domain.
void check_one_dds_domain(const Yaml& y, const YAML::Node& root, const Cell& c) {
  std::optional<std::uint32_t> domain;
  const auto check = [&](const LiveEndpoint& e, const YAML::Node& n, const std::string& path) {
    if (e.transport != LiveTransport::Dds) return;
    if (domain && *domain != e.dds_domain)
      throw InputError(y.file(), Yaml::line(n), path, "a cell uses one DDS domain (dds:" + std::to_string(*domain) + " already)");
    domain = e.dds_domain;
  };
  if (root["input"]) check(c.input, root["input"], "input");
  for (std::size_t i = 0; i < c.outputs.size(); ++i) check(c.outputs[i], root["outputs"][i], "outputs[" + std::to_string(i) + "]");
}

// {xyz, yaw_deg} as a scenario's placements, or {xyz, rpy_deg: [roll, pitch, yaw]} (fixed axes
// x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll)) for a camera that looks down.
Eigen::Isometry3d camera_pose(const Yaml& y, const YAML::Node& cam, const std::string& path) {
  const YAML::Node n = y.section(cam["T_world_camera"], path);
  if (!n || !n["rpy_deg"]) return detail::read_placement(y, cam, "T_world_camera", path);
  if (n["yaw_deg"]) throw InputError(y.file(), Yaml::line(n["yaw_deg"]), path + ".yaw_deg", "give yaw_deg or rpy_deg, not both");
  const std::vector<double> xyz = n["xyz"] ? y.numbers(n["xyz"], path + ".xyz", 3) : std::vector<double>{0, 0, 0};
  const std::vector<double> rpy = y.numbers(n["rpy_deg"], path + ".rpy_deg", 3);
  const double k = M_PI / 180.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T = Eigen::Translation3d(xyz[0], xyz[1], xyz[2]) * Eigen::AngleAxisd(rpy[2] * k, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(rpy[1] * k, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy[0] * k, Eigen::Vector3d::UnitX());
  return T;
}

// The joint estimator's entry k is camera id k (JointEstimator): each listed camera's noise there;
// an id not listed has no entry that a frame could reach (CellWatch drops its frames first).
void match_estimator_to_cameras(const Yaml& y, const YAML::Node& cams, Cell& c) {
  std::vector<CameraNoise>& noise = c.monitor.estimator.cameras;
  noise.clear();
  for (std::size_t i = 0; i < c.cameras.size(); ++i) {
    const CellCamera& cam = c.cameras[i];
    if (cam.id >= kMaxCellCameras)
      throw InputError(y.file(), Yaml::line(cams[i]["id"]), "cameras[" + std::to_string(i) + "].id",
                       "the joint estimator takes camera ids 0 to " + std::to_string(kMaxCellCameras - 1));
    if (cam.id >= noise.size()) noise.resize(cam.id + 1);
    noise[cam.id] = cam.noise;
  }
}

}  // namespace

std::optional<std::uint32_t> Cell::dds_domain() const noexcept {
  if (input.transport == LiveTransport::Dds) return input.dds_domain;
  for (const LiveEndpoint& o : outputs)
    if (o.transport == LiveTransport::Dds) return o.dds_domain;
  return std::nullopt;
}

const CellCamera* Cell::camera(std::uint32_t id) const noexcept {
  for (const CellCamera& c : cameras)
    if (c.id == id) return &c;
  return nullptr;
}

Cell load_cell(const std::filesystem::path& path) {
  const std::string file = path.string();
  const Yaml y{file};
  const YAML::Node root = y.load();
  detail::FileHeader header = detail::read_file_header(y, root, "sweepwatch_cell", kFormatVersion, path.stem().string());
  Cell c;
  c.file = path;
  c.name = std::move(header.name);
  c.description = std::move(header.description);
  detail::read_monitor_section(y, root, c.monitor);
  detail::read_people_section(y, root, c.people);

  // Cameras: the slowest sets the stale timeout's default (three of its periods), the fastest the heartbeat.
  const YAML::Node cams = y.list(y.require(root, "cameras", "cameras"), "cameras");
  if (cams.size() == 0 || cams.size() > kMaxCellCameras)
    throw InputError(file, Yaml::line(cams), "cameras", "expected 1 to " + std::to_string(kMaxCellCameras) + " cameras");
  double slowest = kCameraRateRange.max;
  double fastest = kCameraRateRange.min;
  for (std::size_t i = 0; i < cams.size(); ++i) {
    const std::string base = "cameras[" + std::to_string(i) + "]";
    const YAML::Node n = y.section(cams[i], base);
    CellCamera cam;
    cam.id = y.as<std::uint32_t>(y.require(n, "id", base + ".id"), base + ".id", "a non-negative integer");
    if (c.camera(cam.id) != nullptr) throw InputError(file, Yaml::line(n["id"]), base + ".id", "camera " + std::to_string(cam.id) + " listed twice");
    cam.T_world_camera = camera_pose(y, n, base + ".T_world_camera");
    cam.rate_hz = y.number_in(n, "rate", base + ".rate", 0.0, kCameraRateRange);
    if (!n["rate"]) throw InputError(file, Yaml::line(n), base + ".rate", "missing (the camera's expected rate, Hz)");
    if (n["noise"]) cam.noise = detail::read_camera_noise(y, n["noise"], base + ".noise", cam.noise);
    slowest = std::min(slowest, cam.rate_hz);
    fastest = std::max(fastest, cam.rate_hz);
    c.cameras.push_back(cam);
  }
  if (c.cameras.size() > 1 && c.monitor.prediction.mode != PredictionMode::Estimator)
    throw InputError(file, Yaml::line(cams), "cameras", "several cameras are fused by the joint estimator: set monitor.prediction: estimator");
  if (c.monitor.prediction.mode == PredictionMode::Estimator) match_estimator_to_cameras(y, cams, c);
  detail::apply_camera_rate(y, root, slowest, c.monitor);
  c.heartbeat_period_s = 1.0 / fastest;
  c.frame_gather_s = y.number_in(root, "frame_gather", "frame_gather", std::min(c.frame_gather_s, 0.5 * c.heartbeat_period_s), kFrameGatherRange);
  if (!(c.frame_gather_s <= 0.5 * c.heartbeat_period_s))
    throw InputError(file, Yaml::line(root["frame_gather"]), "frame_gather",
                     "must be at most half the fastest camera's period (" + std::to_string(0.5 * c.heartbeat_period_s) + " s)");

  // The robot, on the schedule clock from 0; a hold to robot.schedule_end after the last task.
  const YAML::Node r = y.section(y.require(root, "robot", "robot"), "robot");
  const double end = y.number_in(r, "schedule_end", "robot.schedule_end", 0.0, kCellScheduleRange);
  detail::RobotSection robot = detail::read_robot_section(y, root, 0.0, end, c.monitor);
  c.robot = std::move(robot.model);
  c.robot_margin_m = robot.margin_m;
  c.tolerance_line = Yaml::line(r);
  c.schedule = std::move(robot.schedule);
  const RobotTask& last = c.schedule.back();
  c.schedule_end_s = std::max(end, last.start_time_s + last.trajectory.duration());
  if (!kCellScheduleRange.contains(c.schedule_end_s))
    throw InputError(file, Yaml::line(r), "robot.tasks", "the schedule ends at " + std::to_string(c.schedule_end_s) + " s: " +
                                                            kCellScheduleRange.describe());

  // Network.
  if (root["input"]) c.input = endpoint(y, root["input"], "input");
  if (const YAML::Node allow = y.list(root["allow"], "allow")) {
    for (std::size_t i = 0; i < allow.size(); ++i) {
      const std::string field = "allow[" + std::to_string(i) + "]";
      c.allowed_senders.push_back(ipv4(y, allow[i], field));
    }
  }
  const YAML::Node outs = y.list(y.require(root, "outputs", "outputs"), "outputs");
  for (std::size_t i = 0; i < outs.size(); ++i) c.outputs.push_back(endpoint(y, outs[i], "outputs[" + std::to_string(i) + "]"));
  if (c.outputs.empty()) throw InputError(file, Yaml::line(outs), "outputs", "expected at least one udp://ADDR:PORT, dds or dds:DOMAIN");
  check_one_dds_domain(y, root, c);
  if (const YAML::Node dds = y.section(root["dds"], "dds")) {
    if (dds["interface"]) c.dds.interface_address = ipv4(y, dds["interface"], "dds.interface");
    if (const YAML::Node peers = y.list(dds["peers"], "dds.peers"))
      for (std::size_t i = 0; i < peers.size(); ++i) c.dds.peers.push_back(ipv4(y, peers[i], "dds.peers[" + std::to_string(i) + "]"));
  }

  // Clock and timeouts.
  if (const YAML::Node clock = y.section(root["clock"], "clock"); clock && clock["epoch"]) {
    const YAML::Node e = clock["epoch"];
    if (e.IsScalar() && e.Scalar() == "first-robot-state") {
      c.epoch_s.reset();
    } else {
      c.epoch_s = y.number(e, "clock.epoch");
    }
  }
  c.robot_state_timeout_s =
      y.number_in(root, "robot_state_timeout", "robot_state_timeout", c.robot_state_timeout_s, kRobotStateTimeoutRange);
  if (const YAML::Node place = y.section(root["robot_place"], "robot_place")) {
    c.robot_place.window_s = y.number_in(place, "window", "robot_place.window", c.robot_place.window_s, kScheduleWindowRange);
    c.robot_place.tolerance_rad =
        y.number_in(place, "tolerance", "robot_place.tolerance", c.robot_place.tolerance_rad, kScheduleToleranceRange);
    if (place["tolerance"]) c.tolerance_line = Yaml::line(place["tolerance"]);
    c.robot_place.velocity_noise_radps = y.number_in(place, "velocity_noise", "robot_place.velocity_noise",
                                                     c.robot_place.velocity_noise_radps, kVelocityNoiseRange);
  }
  // The live viewer: none without the section; `viewer: {}` serves it with the defaults.
  if (root["viewer"]) c.viewer = viewer_section(y, root["viewer"]);
  return c;
}

Scenario cell_as_scenario(const Cell& cell) {
  Scenario s;
  s.name = cell.name;
  s.description = cell.description;
  s.file = cell.file;
  s.camera_rate_hz = 1.0 / cell.heartbeat_period_s;
  s.robot = cell.robot;
  s.robot_margin_m = cell.robot_margin_m;
  s.schedule = cell.schedule;
  s.monitor = cell.monitor;
  s.people = cell.people;  // the viewer draws as many people as watch tells apart
  s.t_begin = 0.0;
  s.t_end = cell.schedule_end_s;
  return s;
}

SweptVolume sweep_cell_schedule(const Cell& cell, const std::filesystem::path& cache) {
  // The scenario's robot half: the one schedule sweep (and its cache key) serves both.
  const Scenario robot_part = cell_as_scenario(cell);
  return cache.empty() ? sweep_schedule(robot_part) : cached_schedule_sweep(robot_part, cache);
}

}  // namespace sweepwatch
