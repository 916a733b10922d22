#include "sweepwatch/sim/tracker_simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "sweepwatch/collision/segment_distance.hpp"

namespace sweepwatch {
namespace {

using J = Joint;

double noise_of(Joint j, const TrackerModel& m) {
  switch (j) {
    case J::Neck:
    case J::RHip:
    case J::LHip: return m.noise_torso_m;
    case J::RShoulder:
    case J::LShoulder:
    case J::RElbow:
    case J::LElbow:
    case J::RKnee:
    case J::LKnee: return m.noise_limb_m;
    default: return m.noise_extremity_m;
  }
}

// The person's own body as occluders: capsules between joints, radius m.
struct BodyCapsule {
  Joint a;
  Joint b;
  double radius;
};
constexpr std::array<BodyCapsule, 11> kBody = {{
    {J::Neck, J::RHip, 0.12},       {J::Neck, J::LHip, 0.12},       {J::RShoulder, J::RElbow, 0.045},
    {J::RElbow, J::RWrist, 0.04},   {J::LShoulder, J::LElbow, 0.045}, {J::LElbow, J::LWrist, 0.04},
    {J::RHip, J::RKnee, 0.07},      {J::RKnee, J::RAnkle, 0.05},    {J::LHip, J::LKnee, 0.07},
    {J::LKnee, J::LAnkle, 0.05},    {J::Neck, J::Nose, 0.09},
}};

bool touches(Joint j, const BodyCapsule& c) { return j == c.a || j == c.b || parent(j) == c.a || parent(j) == c.b; }

}  // namespace

Recording simulate_tracker(const Recording& clean, const RobotModel& robot, const TaskSchedule& schedule,
                           const TrackerModel& m, TrackerStats* stats) {
  if (clean.frames.size() < 2) throw std::invalid_argument("tracker simulation needs at least two clean frames");
  if (!(m.rate_hz > 0.0)) throw std::invalid_argument("tracker rate must be > 0 Hz");
  std::mt19937_64 rng(m.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Recording out;
  out.source = clean.source + " (simulated tracker)";
  out.format = clean.format;
  out.nominal_rate_hz = m.rate_hz;
  TrackerStats st;
  RobotPose pose;
  const Eigen::Vector3d& cam = m.camera_position;
  const double t0 = clean.frames.front().timestamp + m.start_offset_s;
  const double t1 = clean.frames.back().timestamp;
  std::size_t k = 0;
  for (double t = t0; t <= t1 + 1e-9; t = t0 + static_cast<double>(++k) / m.rate_hz) {
    std::array<Eigen::Vector3d, kJointCount> truth;
    joint_positions_at(clean, t, truth);
    if (!schedule.empty()) forward_kinematics(robot, joints_at(schedule, t), pose);

    SkeletonFrame f;
    f.timestamp = t;
    f.camera_id = m.camera_id;
    for (Joint j : kAllJoints) {
      const Eigen::Vector3d& p = truth[index(j)];
      // Line of sight, stopped short of the joint so that its own surface does not hide it.
      const Eigen::Vector3d to = p + 0.05 * (cam - p).normalized();
      double clearance = 1e9;
      if (m.occlusion) {
        for (std::size_t l = 0; l < kRobotDof && !schedule.empty(); ++l) {
          const auto& path = robot.link_paths[l];
          for (std::size_t s = 0; s + 1 < path.size(); ++s)
            clearance = std::min(clearance, segment_distance(cam, to, pose.body[l] * path[s], pose.body[l] * path[s + 1]) -
                                                robot.link_radius_m[l]);
        }
        for (const BodyCapsule& c : kBody)
          if (!touches(j, c))
            clearance = std::min(clearance, segment_distance(cam, to, truth[index(c.a)], truth[index(c.b)]) - c.radius);
      }
      // Draw every random number every time, so that one joint's fate does not shift another's.
      // In a fixed order: the order a constructor's arguments are evaluated in is unspecified (GCC
      // took z first, clang x), and the noise must be the same whatever compiled it. z, y, x keeps
      // the streams GCC gave before.
      const double nz = gauss(rng);
      const double ny = gauss(rng);
      const double nx = gauss(rng);
      const Eigen::Vector3d n(nx, ny, nz);
      const double drop = uniform(rng);
      const double wild = uniform(rng);
      const double wild_distance = m.wild_min_m + (m.wild_max_m - m.wild_min_m) * uniform(rng);
      if (clearance < 0.0) {
        ++st.joints_occluded;
        continue;  // missing
      }
      if (drop < m.dropout_probability) {
        ++st.joints_dropped;
        continue;
      }
      if (clearance < m.occlusion_edge_m && wild < m.wild_probability) {
        ++st.joints_wild;  // §3.1: a point leaving the line of sight is placed far from the body
        f.observe(j, p + wild_distance * (p - cam).normalized(), 0.3F);
        continue;
      }
      f.observe(j, p + noise_of(j, m) * n, clearance < m.occlusion_edge_m ? 0.5F : 0.9F);
    }
    ++st.frames;
    out.frames.push_back(f);
  }
  if (stats != nullptr) *stats = st;
  return out;
}

Eigen::Isometry3d T_world_camera(const TrackerModel& m) {
  const Eigen::Vector3d z = (m.look_at - m.camera_position).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());  // horizontal, to the right of the view
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = m.camera_position;
  return T;
}

std::vector<CameraDelivery> simulate_cameras(const Recording& clean, const RobotModel& robot, const TaskSchedule& schedule,
                                             std::span<const TrackerModel> cameras, std::vector<TrackerStats>* stats) {
  if (cameras.empty()) throw std::invalid_argument("camera simulation needs at least one camera");
  std::set<std::uint32_t> ids;
  for (const TrackerModel& m : cameras) {
    if (!ids.insert(m.camera_id).second) throw std::invalid_argument("two cameras with id " + std::to_string(m.camera_id));
    if (!(m.start_offset_s >= 0.0) || !std::isfinite(m.start_offset_s)) throw std::invalid_argument("camera start offset must be >= 0 s");
    if (!(m.latency_s >= 0.0) || !std::isfinite(m.latency_s)) throw std::invalid_argument("camera latency must be >= 0 s");
  }
  std::vector<CameraDelivery> out;
  if (stats != nullptr) stats->assign(cameras.size(), TrackerStats{});
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const Recording seen = simulate_tracker(clean, robot, schedule, cameras[c], stats != nullptr ? &(*stats)[c] : nullptr);
    for (const SkeletonFrame& f : seen.frames) out.push_back({f.timestamp + cameras[c].latency_s, f});
  }
  order_by_arrival(out);
  return out;
}

void order_by_arrival(std::vector<CameraDelivery>& deliveries) {
  std::stable_sort(deliveries.begin(), deliveries.end(), [](const CameraDelivery& a, const CameraDelivery& b) {
    if (a.arrival_s != b.arrival_s) return a.arrival_s < b.arrival_s;
    if (a.frame.camera_id != b.frame.camera_id) return a.frame.camera_id < b.frame.camera_id;
    if (a.frame.timestamp != b.frame.timestamp) return a.frame.timestamp < b.frame.timestamp;
    return a.frame.person_id < b.frame.person_id;
  });
}

std::uint32_t simulated_track_id(std::size_t person, std::size_t people, std::uint32_t camera_id) noexcept {
  return static_cast<std::uint32_t>(people - 1 - person) + 100U * camera_id;
}

std::vector<CameraDelivery> simulate_cameras_for_people(std::span<const Recording> people, const RobotModel& robot,
                                                        const TaskSchedule& schedule, std::span<const TrackerModel> cameras,
                                                        std::vector<TrackerStats>* stats) {
  if (people.empty()) throw std::invalid_argument("camera simulation needs at least one person");
  std::vector<CameraDelivery> out;
  if (stats != nullptr) stats->assign(cameras.size(), TrackerStats{});
  std::vector<TrackerModel> models(cameras.begin(), cameras.end());
  std::vector<TrackerStats> person_stats;
  for (std::size_t p = 0; p < people.size(); ++p) {
    for (std::size_t c = 0; c < models.size(); ++c) models[c].seed = cameras[c].seed + kPersonSeedStride * p;
    std::vector<CameraDelivery> seen = simulate_cameras(people[p], robot, schedule, models, &person_stats);
    for (CameraDelivery& d : seen) d.frame.person_id = simulated_track_id(p, people.size(), d.frame.camera_id);
    out.insert(out.end(), seen.begin(), seen.end());
    if (stats != nullptr)
      for (std::size_t c = 0; c < models.size(); ++c) {
        (*stats)[c].frames += person_stats[c].frames;
        (*stats)[c].joints_occluded += person_stats[c].joints_occluded;
        (*stats)[c].joints_dropped += person_stats[c].joints_dropped;
        (*stats)[c].joints_wild += person_stats[c].joints_wild;
      }
  }
  order_by_arrival(out);
  return out;
}

}  // namespace sweepwatch
