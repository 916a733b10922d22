#include "sweepwatch/sim/ground_truth.hpp"

#include <algorithm>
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

}  // namespace

double human_robot_distance(const std::array<Eigen::Vector3d, kJointCount>& p, const RobotModel& robot, const RobotPose& pose,
                            const HumanCapsuleRadii& radii, BodyPart* part, std::size_t* link) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < kRobotDof; ++l) {
    const auto& path = robot.link_paths[l];
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      const Eigen::Vector3d q0 = pose.body[l] * path[s];
      const Eigen::Vector3d q1 = pose.body[l] * path[s + 1];
      for (const HumanCapsule& c : kCapsules) {
        const double d = segment_distance(p[index(c.a)], p[index(c.b)], q0, q1) - radii.*c.radius - robot.link_radius_m[l];
        if (d < best) {
          best = d;
          if (part != nullptr) *part = c.part;
          if (link != nullptr) *link = l;
        }
      }
    }
  }
  return best;
}

GroundTruth ground_truth(const Recording& human, const RobotModel& robot, const TaskSchedule& schedule, double t_begin,
                         double t_end, double step_s, const HumanCapsuleRadii& radii) {
  if (human.frames.empty() || schedule.empty()) throw std::invalid_argument("ground truth needs a human recording and a robot task");
  if (!(step_s > 0.0) || step_s > 0.002 + 1e-12) throw std::invalid_argument("ground truth step must be in (0, 2 ms]");
  for (const SkeletonFrame& f : human.frames)
    if (f.count(JointStatus::Observed) != kJointCount) throw std::invalid_argument("ground truth needs clean frames (all joints observed)");
  GroundTruth gt;
  gt.step_s = step_s;
  gt.min_distance_m = std::numeric_limits<double>::infinity();
  std::array<Eigen::Vector3d, kJointCount> p;
  RobotPose pose;
  bool in_contact = false;
  const auto steps = static_cast<std::size_t>(std::floor((t_end - t_begin) / step_s + 1e-9));
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = t_begin + static_cast<double>(i) * step_s;
    joint_positions_at(human, t, p);
    forward_kinematics(robot, joints_at(schedule, t), pose);
    BodyPart best_part = B::Torso;
    std::size_t best_link = 0;
    const double best = human_robot_distance(p, robot, pose, radii, &best_part, &best_link);
    if (best < gt.min_distance_m) {
      gt.min_distance_m = best;
      gt.min_distance_time_s = t;
    }
    const bool contact = best <= 0.0;
    if (contact && !in_contact) gt.contacts.push_back({t, t, best_part, best_link});
    if (contact) gt.contacts.back().end_s = t;
    in_contact = contact;
  }
  return gt;
}

std::string describe_truth(const GroundTruth& gt) {
  if (!gt.collides())
    return "no contact (closest " + format_fixed(gt.min_distance_m, 3) + " m at " + format_fixed(gt.min_distance_time_s, 3) + " s)";
  const ContactInterval& c = gt.contacts.front();
  return "contact at " + format_fixed(c.begin_s, 3) + " s (" + std::string(body_part_name(c.body_part)) + ", link " +
         std::to_string(c.link + 1) + ")";
}

std::string describe_contact(const ContactInterval& c) {
  return format_fixed(c.begin_s, 3) + " - " + format_fixed(c.end_s, 3) + " s: " + std::string(body_part_name(c.body_part)) + ", link " +
         std::to_string(c.link + 1);
}

}  // namespace sweepwatch
