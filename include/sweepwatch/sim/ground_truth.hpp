#pragma once
/// \file
/// Ground truth independent of the pipeline: the clean human as a capsule per bone and the
/// robot's links as capsules, their distance over time at fixed steps, and the intervals in
/// which they touch. Shares no code with boundary curves, sweeps or the voxel check.

#include <array>
#include <string>
#include <vector>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/io/recording.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {

/// Capsule radii of the clean human, metres (adult, generous): head sphere around the nose
/// 0.11, neck 0.06, shoulder girdle (neck–shoulders) 0.07, upper arms 0.05, forearms 0.045, hands
/// (sphere at the wrist) 0.06, torso (neck–hips) 0.13, hip girdle 0.09, thighs 0.075, shins 0.055,
/// feet (sphere at the ankle) 0.06.
struct HumanCapsuleRadii {
  double head = 0.11, neck = 0.06, shoulder_girdle = 0.07, upper_arm = 0.05, forearm = 0.045, hand = 0.06;
  double torso = 0.13, hip_girdle = 0.09, thigh = 0.075, shin = 0.055, foot = 0.06;
};

/// A time span of contact, with where it starts.
struct ContactInterval {
  double begin_s = 0.0;
  double end_s = 0.0;
  BodyPart body_part = BodyPart::Torso;  ///< the part touching first
  std::size_t link = 0;                  ///< 0-based robot body touching first
};

struct GroundTruth {
  std::vector<ContactInterval> contacts;
  double min_distance_m = 0.0;   ///< smallest surface-to-surface distance (negative: penetration)
  double min_distance_time_s = 0.0;
  double step_s = 0.0;
  [[nodiscard]] bool collides() const noexcept { return !contacts.empty(); }
  [[nodiscard]] double first_contact() const noexcept { return contacts.empty() ? 0.0 : contacts.front().begin_s; }
};

/// Smallest surface-to-surface distance (m, negative when they interpenetrate) between the human
/// capsules of joint positions `p` and the robot's link capsules at `pose`; names the closest
/// body part and 0-based link.
double human_robot_distance(const std::array<Eigen::Vector3d, kJointCount>& p, const RobotModel& robot, const RobotPose& pose,
                            const HumanCapsuleRadii& radii, BodyPart* part = nullptr, std::size_t* link = nullptr);

/// Evaluates distance every `step_s` (≤ 0.002 s) over [t_begin, t_end] on the monitor's clock.
/// `human` holds clean frames (all joints observed, world frame) interpolated linearly in time;
/// the robot follows `schedule` (its pose held before the first and after the last task).
GroundTruth ground_truth(const Recording& human, const RobotModel& robot, const TaskSchedule& schedule, double t_begin,
                         double t_end, double step_s = 0.002, const HumanCapsuleRadii& radii = {});

/// The ground truth in one line: "contact at 6.364 s (r_hand, link 6)" (its first contact, link
/// 1-based) or "no contact (closest 0.344 m at 4.592 s)".
std::string describe_truth(const GroundTruth& truth);

/// One contact: "6.364 - 6.512 s: r_hand, link 6".
std::string describe_contact(const ContactInterval& contact);

}  // namespace sweepwatch
