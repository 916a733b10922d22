#include "sweepwatch/sim/ground_truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sweepwatch/collision/segment_distance.hpp"
#include "sweepwatch/core/number_format.hpp"

namespace sweepwatch {
namespace {

struct HumanCapsule {
  Joint a;
  Joint b;
  double HumanCapsuleRadii::*radius;
  BodyPart part;
};

using J = Joint;
using B = BodyPart;
using R = HumanCapsuleRadii;

constexpr HumanCapsule kCapsules[] = {
    {J::Nose, J::Nose, &R::head, B::Head},
    {J::Neck, J::Nose, &R::neck, B::Head},
    {J::Neck, J::RShoulder, &R::shoulder_girdle, B::Torso},
    {J::Neck, J::LShoulder, &R::shoulder_girdle, B::Torso},
    {J::RShoulder, J::RElbow, &R::upper_arm, B::RUpperArm},
    {J::LShoulder, J::LElbow, &R::upper_arm, B::LUpperArm},
    {J::RElbow, J::RWrist, &R::forearm, B::RForearm},
    {J::LElbow, J::LWrist, &R::forearm, B::LForearm},
    {J::RWrist, J::RWrist, &R::hand, B::RHand},
    {J::LWrist, J::LWrist, &R::hand, B::LHand},
    {J::Neck, J::RHip, &R::torso, B::Torso},
    {J::Neck, J::LHip, &R::torso, B::Torso},
    {J::RHip, J::LHip, &R::hip_girdle, B::Torso},
    {J::RHip, J::RKnee, &R::thigh, B::RThigh},
    {J::LHip, J::LKnee, &R::thigh, B::LThigh},
    {J::RKnee, J::RAnkle, &R::shin, B::RShin},
    {J::LKnee, J::LAnkle, &R::shin, B::LShin},
    {J::RAnkle, J::RAnkle, &R::foot, B::RFoot},
    {J::LAnkle, J::LAnkle, &R::foot, B::LFoot},
};

// The COCO landmarks that classify a hierarchy's bones (bone_capsules).
enum class Landmark : std::uint8_t { None, Wrist, Elbow, Shoulder, Ankle, Knee, Hip, Neck, Head };

struct LandmarkRole {
  Landmark kind = Landmark::None;
  bool right = false;
};

struct BoneRule {
  BoneClass bone_class;
  double BoneCapsuleRadii::*radius;
  BodyPart right_part;
  BodyPart left_part;
};

BoneRule bone_rule(BoneClass c) {
  using C = BoneClass;
  using BR = BoneCapsuleRadii;
  switch (c) {
    case C::Head: return {c, &BR::head, B::Head, B::Head};
    case C::Neck: return {c, &BR::neck, B::Head, B::Head};
    case C::Trunk: return {c, &BR::trunk, B::Torso, B::Torso};
    case C::ShoulderGirdle: return {c, &BR::shoulder_girdle, B::Torso, B::Torso};
    case C::HipGirdle: return {c, &BR::hip_girdle, B::Torso, B::Torso};
    case C::UpperArm: return {c, &BR::upper_arm, B::RUpperArm, B::LUpperArm};
    case C::Forearm: return {c, &BR::forearm, B::RForearm, B::LForearm};
    case C::Palm: return {c, &BR::palm, B::RHand, B::LHand};
    case C::Finger: return {c, &BR::finger, B::RHand, B::LHand};
    case C::Thigh: return {c, &BR::thigh, B::RThigh, B::LThigh};
    case C::Shin: return {c, &BR::shin, B::RShin, B::LShin};
    case C::Foot: return {c, &BR::foot, B::RFoot, B::LFoot};
    case C::Toe: return {c, &BR::toe, B::RFoot, B::LFoot};
  }
  return {C::Trunk, &BR::trunk, B::Torso, B::Torso};
}

// The class of a bone that hangs below the landmark `above` (the nearest at or above its upper
// end) and ends a chain of the hierarchy or not.
BoneClass bone_class_below(Landmark above, bool ends_chain) {
  switch (above) {
    case Landmark::Wrist: return ends_chain ? BoneClass::Finger : BoneClass::Palm;
    case Landmark::Elbow: return BoneClass::Forearm;
    case Landmark::Shoulder: return BoneClass::UpperArm;
    case Landmark::Ankle: return ends_chain ? BoneClass::Toe : BoneClass::Foot;
    case Landmark::Knee: return BoneClass::Shin;
    case Landmark::Hip: return BoneClass::Thigh;
    case Landmark::Neck: return BoneClass::Neck;
    case Landmark::Head: return BoneClass::Head;
    case Landmark::None: break;
  }
  return BoneClass::Trunk;
}

// The robot's pose at wall time t: on its plan (schedule time t) or where it actually was.
void robot_pose_at(const RobotModel& robot, const TaskSchedule& schedule, const ScheduleTimeline* actual, double t, RobotPose& pose) {
  forward_kinematics(robot, joints_at(schedule, actual != nullptr ? actual->schedule_time_at(t) : t), pose);
}

// The step loop both models share: distance(t, pose, part, link, robot_point) at every step of
// [t_begin, t_end]; at a contact step the touching link's surface point's speed, by a forward
// difference over kSpeedStep_s of the robot's motion (actual or planned).
template <class DistanceAt>
GroundTruth sample_truth(const RobotModel& robot, const TaskSchedule& schedule, const ScheduleTimeline* actual, double t_begin,
                         double t_end, double step_s, const DistanceAt& distance_at) {
  if (!(step_s > 0.0) || step_s > 0.002 + 1e-12) throw std::invalid_argument("ground truth step must be in (0, 2 ms]");
  if (actual != nullptr && actual->empty()) throw std::invalid_argument("ground truth: the robot's actual timeline is empty");
  constexpr double kSpeedStep_s = 1e-3;
  GroundTruth gt;
  gt.step_s = step_s;
  gt.min_distance_m = std::numeric_limits<double>::infinity();
  RobotPose pose;
  RobotPose at;
  RobotPose later;
  // How fast link's surface point p (world, at time t) moves: where the link carries it 1 ms later.
  const auto surface_speed = [&](double t, std::size_t link, const Eigen::Vector3d& p) {
    robot_pose_at(robot, schedule, actual, t, at);
    robot_pose_at(robot, schedule, actual, t + kSpeedStep_s, later);
    const Eigen::Vector3d moved = later.body[link] * (at.body[link].inverse() * p);
    return (moved - p).norm() / kSpeedStep_s;
  };
  Eigen::Vector3d closest_point = Eigen::Vector3d::Zero();
  bool in_contact = false;
  const auto steps = static_cast<std::size_t>(std::floor((t_end - t_begin) / step_s + 1e-9));
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = t_begin + static_cast<double>(i) * step_s;
    robot_pose_at(robot, schedule, actual, t, pose);
    BodyPart best_part = B::Torso;
    std::size_t best_link = 0;
    Eigen::Vector3d robot_point = Eigen::Vector3d::Zero();
    const double best = distance_at(t, pose, best_part, best_link, robot_point);
    if (best < gt.min_distance_m) {
      gt.min_distance_m = best;
      gt.min_distance_time_s = t;
      gt.closest_part = best_part;
      gt.closest_link = best_link;
      closest_point = robot_point;
    }
    const bool contact = best <= 0.0;
    if (contact && !in_contact) gt.contacts.push_back({t, t, best_part, best_link});
    if (contact) {
      ContactInterval& c = gt.contacts.back();
      c.end_s = t;
      c.link_speed_mps = std::max(c.link_speed_mps, surface_speed(t, best_link, robot_point));
    }
    in_contact = contact;
  }
  if (std::isfinite(gt.min_distance_m))
    gt.closest_link_speed_mps = surface_speed(gt.min_distance_time_s, gt.closest_link, closest_point);
  return gt;
}

// Smallest distance over every link segment of the robot at `pose` and every human capsule
// `capsule(k, a, b, radius, part)` of `count`.
template <class Capsule>
double capsules_robot_distance(std::size_t count, Capsule&& capsule, const RobotModel& robot, const RobotPose& pose, BodyPart* part,
                               std::size_t* link, Eigen::Vector3d* robot_point) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_axis = Eigen::Vector3d::Zero();   // closest point on the link's axis
  Eigen::Vector3d best_human = Eigen::Vector3d::Zero();  // and on the human capsule's
  std::size_t best_l = 0;
  for (std::size_t l = 0; l < kRobotDof; ++l) {
    const auto& path = robot.link_paths[l];
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      const Eigen::Vector3d q0 = pose.body[l] * path[s];
      const Eigen::Vector3d q1 = pose.body[l] * path[s + 1];
      for (std::size_t k = 0; k < count; ++k) {
        const Eigen::Vector3d* a = nullptr;
        const Eigen::Vector3d* b = nullptr;
        double radius = 0.0;
        BodyPart p = B::Torso;
        capsule(k, a, b, radius, p);
        double s_h = 0.0;
        double s_r = 0.0;
        const double d = segment_distance(*a, *b, q0, q1, s_h, s_r) - radius - robot.link_radius_m[l];
        if (d < best) {
          best = d;
          if (part != nullptr) *part = p;
          if (link != nullptr) *link = l;
          best_l = l;
          best_axis = q0 + s_r * (q1 - q0);
          best_human = *a + s_h * (*b - *a);
        }
      }
    }
  }
  if (robot_point != nullptr) {  // the link's surface toward the person (its axis point when they meet on it)
    const Eigen::Vector3d toward = best_human - best_axis;
    const double n = toward.norm();
    *robot_point = n > 0.0 ? Eigen::Vector3d(best_axis + robot.link_radius_m[best_l] / n * toward) : best_axis;
  }
  return best;
}

}  // namespace

std::string_view bone_class_name(BoneClass c) noexcept {
  switch (c) {
    case BoneClass::Head: return "head";
    case BoneClass::Neck: return "neck";
    case BoneClass::Trunk: return "trunk";
    case BoneClass::ShoulderGirdle: return "shoulder_girdle";
    case BoneClass::HipGirdle: return "hip_girdle";
    case BoneClass::UpperArm: return "upper_arm";
    case BoneClass::Forearm: return "forearm";
    case BoneClass::Palm: return "palm";
    case BoneClass::Finger: return "finger";
    case BoneClass::Thigh: return "thigh";
    case BoneClass::Shin: return "shin";
    case BoneClass::Foot: return "foot";
    case BoneClass::Toe: return "toe";
  }
  return "?";
}

std::string_view to_string(TruthBodyModel m) noexcept { return m == TruthBodyModel::WholeBody ? "whole body" : "18 points"; }

std::vector<BoneCapsule> bone_capsules(const HierarchyMotion& h, const BoneCapsuleRadii& radii) {
  const std::size_t n = h.point_count();
  std::vector<LandmarkRole> role(n);
  const auto mark = [&](Joint j, Landmark kind, bool right) {
    const int p = h.coco_points[index(j)];
    if (p >= 0 && static_cast<std::size_t>(p) < n) role[static_cast<std::size_t>(p)] = {kind, right};
  };
  mark(J::RWrist, Landmark::Wrist, true);
  mark(J::LWrist, Landmark::Wrist, false);
  mark(J::RElbow, Landmark::Elbow, true);
  mark(J::LElbow, Landmark::Elbow, false);
  mark(J::RShoulder, Landmark::Shoulder, true);
  mark(J::LShoulder, Landmark::Shoulder, false);
  mark(J::RAnkle, Landmark::Ankle, true);
  mark(J::LAnkle, Landmark::Ankle, false);
  mark(J::RKnee, Landmark::Knee, true);
  mark(J::LKnee, Landmark::Knee, false);
  mark(J::RHip, Landmark::Hip, true);
  mark(J::LHip, Landmark::Hip, false);
  mark(J::Neck, Landmark::Neck, false);
  mark(J::Nose, Landmark::Head, false);  // the face is placed from the head point
  std::vector<bool> has_child(n, false);
  for (std::size_t c = 0; c < n; ++c)
    if (h.parents[c] >= 0) has_child[static_cast<std::size_t>(h.parents[c])] = true;

  std::vector<BoneCapsule> out;
  for (std::size_t c = 0; c < n; ++c) {
    if (h.parents[c] < 0) continue;
    const auto from = static_cast<std::size_t>(h.parents[c]);
    LandmarkRole decides = role[c];
    BoneClass cls = BoneClass::Trunk;
    if (decides.kind == Landmark::Shoulder) {
      cls = BoneClass::ShoulderGirdle;
    } else if (decides.kind == Landmark::Hip) {
      cls = BoneClass::HipGirdle;
    } else {
      decides = {};
      for (int p = static_cast<int>(from); p >= 0 && decides.kind == Landmark::None; p = h.parents[static_cast<std::size_t>(p)])
        decides = role[static_cast<std::size_t>(p)];
      cls = bone_class_below(decides.kind, !has_child[c]);
    }
    const BoneRule r = bone_rule(cls);
    out.push_back({from, c, cls, decides.right ? r.right_part : r.left_part, radii.*r.radius});
  }
  return out;
}

double human_robot_distance(const std::array<Eigen::Vector3d, kJointCount>& p, const RobotModel& robot, const RobotPose& pose,
                            const HumanCapsuleRadii& radii, BodyPart* part, std::size_t* link, Eigen::Vector3d* robot_point) {
  return capsules_robot_distance(
      std::size(kCapsules),
      [&](std::size_t k, const Eigen::Vector3d*& a, const Eigen::Vector3d*& b, double& radius, BodyPart& bp) {
        const HumanCapsule& c = kCapsules[k];
        a = &p[index(c.a)];
        b = &p[index(c.b)];
        radius = radii.*c.radius;
        bp = c.part;
      },
      robot, pose, part, link, robot_point);
}

double bones_robot_distance(std::span<const BoneCapsule> capsules, std::span<const Eigen::Vector3d> points, const RobotModel& robot,
                            const RobotPose& pose, BodyPart* part, std::size_t* link, Eigen::Vector3d* robot_point) {
  return capsules_robot_distance(
      capsules.size(),
      [&](std::size_t k, const Eigen::Vector3d*& a, const Eigen::Vector3d*& b, double& radius, BodyPart& bp) {
        const BoneCapsule& c = capsules[k];
        a = &points[c.from];
        b = &points[c.to];
        radius = c.radius_m;
        bp = c.body_part;
      },
      robot, pose, part, link, robot_point);
}

GroundTruth ground_truth(const Recording& human, const RobotModel& robot, const TaskSchedule& schedule, double t_begin,
                         double t_end, double step_s, const HumanCapsuleRadii& radii, const ScheduleTimeline* actual) {
  if (human.frames.empty() || schedule.empty()) throw std::invalid_argument("ground truth needs a human recording and a robot task");
  for (const SkeletonFrame& f : human.frames)
    if (f.count(JointStatus::Observed) != kJointCount) throw std::invalid_argument("ground truth needs clean frames (all joints observed)");
  std::array<Eigen::Vector3d, kJointCount> p;
  const auto distance_at = [&](double t, const RobotPose& pose, BodyPart& part, std::size_t& link, Eigen::Vector3d& point) {
    joint_positions_at(human, t, p);
    return human_robot_distance(p, robot, pose, radii, &part, &link, &point);
  };
  GroundTruth gt = sample_truth(robot, schedule, actual, t_begin, t_end, step_s, distance_at);
  gt.body_model = TruthBodyModel::Points18;
  gt.capsules = std::size(kCapsules);
  return gt;
}

GroundTruth whole_body_ground_truth(const HierarchyMotion& body, const RobotModel& robot, const TaskSchedule& schedule,
                                    double t_begin, double t_end, double step_s, const BoneCapsuleRadii& radii,
                                    const Recording* points18, const ScheduleTimeline* actual) {
  if (body.frame_count() == 0 || schedule.empty())
    throw std::invalid_argument("ground truth needs a human recording and a robot task");
  const std::vector<BoneCapsule> capsules = bone_capsules(body, radii);
  if (capsules.empty()) throw std::invalid_argument("whole-body ground truth needs a hierarchy with bones");
  if (points18 != nullptr)
    for (const SkeletonFrame& f : points18->frames)
      if (f.count(JointStatus::Observed) != kJointCount) throw std::invalid_argument("ground truth needs clean frames (all joints observed)");
  std::vector<Eigen::Vector3d> p;
  std::array<Eigen::Vector3d, kJointCount> p18;
  const auto distance_at = [&](double t, const RobotPose& pose, BodyPart& part, std::size_t& link, Eigen::Vector3d& point) {
    hierarchy_positions_at(body, t, p);
    double d = bones_robot_distance(capsules, p, robot, pose, &part, &link, &point);
    if (points18 != nullptr && !points18->frames.empty()) {
      joint_positions_at(*points18, t, p18);
      BodyPart part18 = part;
      std::size_t link18 = link;
      Eigen::Vector3d point18 = point;
      const double d18 = human_robot_distance(p18, robot, pose, HumanCapsuleRadii{}, &part18, &link18, &point18);
      if (d18 < d) {
        d = d18;
        part = part18;
        link = link18;
        point = point18;
      }
    }
    return d;
  };
  GroundTruth gt = sample_truth(robot, schedule, actual, t_begin, t_end, step_s, distance_at);
  gt.body_model = TruthBodyModel::WholeBody;
  gt.capsules = capsules.size() + (points18 != nullptr ? std::size(kCapsules) : 0);
  return gt;
}

std::size_t GroundTruth::contacts_moving() const noexcept {
  return static_cast<std::size_t>(std::count_if(contacts.begin(), contacts.end(), [](const ContactInterval& c) { return c.robot_moving(); }));
}

std::string describe_truth(const GroundTruth& gt) {
  if (!gt.collides())
    return "no contact (closest " + format_fixed(gt.min_distance_m, 3) + " m at " + format_fixed(gt.min_distance_time_s, 3) + " s)";
  const ContactInterval& c = gt.contacts.front();
  return "contact at " + format_fixed(c.begin_s, 3) + " s (" + std::string(body_part_name(c.body_part)) + ", link " +
         std::to_string(c.link + 1) + ")";
}

std::string describe_truth_model(const GroundTruth& gt) {
  return std::string(to_string(gt.body_model)) + ", " + std::to_string(gt.capsules) +
         (gt.body_model == TruthBodyModel::WholeBody ? " bone capsules" : " capsules");
}

std::string describe_closest_approach(const GroundTruth& gt) {
  return format_fixed(gt.min_distance_m, 3) + " m at " + format_fixed(gt.min_distance_time_s, 3) + " s, " +
         std::string(body_part_name(gt.closest_part)) + " to link " + std::to_string(gt.closest_link + 1) + " (its surface point at " +
         format_fixed(gt.closest_link_speed_mps, 3) + " m/s)";
}

std::string describe_contact(const ContactInterval& c) {
  return format_fixed(c.begin_s, 3) + " - " + format_fixed(c.end_s, 3) + " s: " + std::string(body_part_name(c.body_part)) + ", link " +
         std::to_string(c.link + 1);
}

GroundTruth combined_ground_truth(std::span<const GroundTruth> each) {
  GroundTruth out;
  if (each.empty()) return out;
  out.step_s = each.front().step_s;
  out.body_model = each.front().body_model;
  out.min_distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < each.size(); ++p) {
    const GroundTruth& g = each[p];
    for (ContactInterval c : g.contacts) {
      c.person = p;
      out.contacts.push_back(c);
    }
    out.capsules += g.capsules;
    if (g.min_distance_m < out.min_distance_m) {
      out.min_distance_m = g.min_distance_m;
      out.min_distance_time_s = g.min_distance_time_s;
      out.closest_part = g.closest_part;
      out.closest_link = g.closest_link;
      out.closest_link_speed_mps = g.closest_link_speed_mps;
      out.closest_person = p;
    }
  }
  std::stable_sort(out.contacts.begin(), out.contacts.end(),
                   [](const ContactInterval& a, const ContactInterval& b) { return a.begin_s < b.begin_s; });
  return out;
}

}  // namespace sweepwatch
