#include "sweepwatch/prediction/hidden_joint_carry.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sweepwatch {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();

// Every joint but the trunk, each after its parent.
constexpr std::array<Joint, kJointCount - 3> kCarryOrder = {
    Joint::Nose,   Joint::REye,   Joint::LEye,   Joint::REar,   Joint::LEar,  Joint::RShoulder, Joint::LShoulder, Joint::RElbow,
    Joint::LElbow, Joint::RWrist, Joint::LWrist, Joint::RKnee,  Joint::LKnee, Joint::RAnkle,    Joint::LAnkle};

}  // namespace

HiddenJointCarry::HiddenJointCarry(const CarrySettings& settings) : settings_(settings) {
  if (!(settings.hidden_s >= 0.0) || !std::isfinite(settings.hidden_s)) throw std::invalid_argument("carry time must be >= 0 s");
  if (!(settings.near_robot_m >= 0.0) || !std::isfinite(settings.near_robot_m))
    throw std::invalid_argument("carry distance near the robot must be >= 0 m");
  reset();
}

void HiddenJointCarry::reset() noexcept {
  last_offset_.fill(Eigen::Vector3d::Zero());
  last_seen_.fill(kNever);
  last_position_.fill(Eigen::Vector3d::Zero());
  vanished_near_robot_.fill(false);
  near_checked_at_.fill(std::numeric_limits<double>::quiet_NaN());
}

bool HiddenJointCarry::seen_recently(Joint j, double t, const CollisionChecker& robot) noexcept {
  const std::size_t i = index(j);
  if (t - last_seen_[i] <= settings_.hidden_s) return true;
  if (settings_.hands_while_hidden && (j == Joint::RWrist || j == Joint::LWrist) && last_seen_[i] > kNever) return true;
  if (!(settings_.near_robot_m > 0.0) || last_seen_[i] == kNever) return false;
  if (near_checked_at_[i] != last_seen_[i]) {  // once per disappearance
    vanished_near_robot_[i] = robot.robot_within(last_position_[i], settings_.near_robot_m);
    near_checked_at_[i] = last_seen_[i];
  }
  return vanished_near_robot_[i];
}

std::uint8_t HiddenJointCarry::carry(SkeletonFrame& f, double t, const CollisionChecker& robot) noexcept {
  if (!(settings_.hidden_s > 0.0)) return 0;
  std::uint8_t carried = 0;
  const auto carry_from = [&](Joint j, const Eigen::Vector3d& anchor) {
    JointState& s = f[j];
    s.position = anchor + last_offset_[index(j)];
    s.confidence = 0.0F;
    s.status = JointStatus::Repaired;
    s.mapped_to = j;
    ++carried;
  };
  // The trunk first: a hidden hip from the neck, a hidden neck from the hips' midpoint.
  if (f[Joint::Neck].observed()) {
    for (Joint hip : {Joint::RHip, Joint::LHip})
      if (f[hip].missing() && seen_recently(hip, t, robot)) carry_from(hip, f[Joint::Neck].position);
  } else if (f[Joint::Neck].missing() && f[Joint::RHip].observed() && f[Joint::LHip].observed() && seen_recently(Joint::Neck, t, robot)) {
    carry_from(Joint::Neck, 0.5 * (f[Joint::RHip].position + f[Joint::LHip].position));
  }
  if (f[Joint::Neck].missing() || f[Joint::RHip].missing() || f[Joint::LHip].missing()) return carried;
  for (Joint j : kCarryOrder) {
    const Joint p = *parent(j);
    if (!f[j].missing() || !f[p].present() || !seen_recently(j, t, robot)) continue;
    carry_from(j, f[p].position);
  }
  return carried;
}

void HiddenJointCarry::remember(const SkeletonFrame& f, double t, std::uint32_t sighted) noexcept {
  // A joint's offset is remembered where it was seen; its parent need only be where it is now.
  const auto seen = [&](Joint j) { return f[j].observed() && (sighted >> index(j) & 1U) != 0; };
  for (Joint j : kAllJoints)
    if (seen(j)) last_position_[index(j)] = f[j].position;
  if (f[Joint::Neck].observed()) {
    for (Joint hip : {Joint::RHip, Joint::LHip})
      if (seen(hip)) {
        last_offset_[index(hip)] = f[hip].position - f[Joint::Neck].position;
        last_seen_[index(hip)] = t;
      }
    if (seen(Joint::Neck) && f[Joint::RHip].observed() && f[Joint::LHip].observed()) {
      last_offset_[index(Joint::Neck)] = f[Joint::Neck].position - 0.5 * (f[Joint::RHip].position + f[Joint::LHip].position);
      last_seen_[index(Joint::Neck)] = t;
    }
  }
  for (Joint j : kCarryOrder) {
    const Joint p = *parent(j);
    if (seen(j) && f[p].present()) {
      last_offset_[index(j)] = f[j].position - f[p].position;
      last_seen_[index(j)] = t;
    }
  }
}

}  // namespace sweepwatch
