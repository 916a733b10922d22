#pragma once
/// \file
/// Ground truth independent of the pipeline: the clean human as capsules and the robot's links as
/// capsules, their distance over time at fixed steps, and the intervals in which they touch. Two
/// body models: every bone of a recorded hierarchy (BVH joints and End Sites: fingers, head top,
/// toes) where the source has one, else the 18 COCO points. Shares no code with boundary curves,
/// sweeps or the voxel check.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/io/hierarchy_motion.hpp"
#include "sweepwatch/io/recording.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/robot/schedule_clock.hpp"

namespace sweepwatch {

/// Capsule radii of the clean human from its 18 COCO points, metres (adult, generous): head
/// sphere around the nose 0.11, neck 0.06, shoulder girdle (neck–shoulders) 0.07, upper arms 0.05,
/// forearms 0.045, hands (sphere at the wrist) 0.06, torso (neck–hips) 0.13, hip girdle 0.09,
/// thighs 0.075, shins 0.055, feet (sphere at the ankle) 0.06.
struct HumanCapsuleRadii {
  double head = 0.11, neck = 0.06, shoulder_girdle = 0.07, upper_arm = 0.05, forearm = 0.045, hand = 0.06;
  double torso = 0.13, hip_girdle = 0.09, thigh = 0.075, shin = 0.055, foot = 0.06;
};

/// What a bone of a recorded hierarchy is, from where it hangs in the tree (`bone_capsules`).
enum class BoneClass : std::uint8_t {
  Head,            ///< below the head joint: head joint to head top
  Neck,            ///< below the neck joint, up to the head joint
  Trunk,           ///< every bone of the spine and pelvis not below a limb, neck or head joint
  ShoulderGirdle,  ///< a bone ending at a shoulder joint (clavicle)
  HipGirdle,       ///< a bone ending at a hip joint
  UpperArm,
  Forearm,
  Palm,            ///< below the wrist, not the last bone of its chain (wrist to knuckles)
  Finger,          ///< below the wrist, the last bone of its chain (fingers, thumb)
  Thigh,
  Shin,
  Foot,            ///< below the ankle, not the last bone (ankle to ball of the foot)
  Toe,             ///< below the ankle, the last bone
};

/// snake_case name, e.g. "finger".
std::string_view bone_class_name(BoneClass c) noexcept;

/// Capsule radii of the whole body, one per bone class, metres. Assumptions, not measurements of
/// the recorded people: each is about half a breadth, or a circumference / 2π, of an adult body
/// segment, from approximate adult (men's mean) values of anthropometric tables such as ANSUR II
/// (Gordon et al. 2014, NATICK/TR-15/007) and DIN 33402-2, rounded. The
/// classes the 18-point model has too keep its radius (neck, girdles, upper arm, forearm, thigh,
/// shin), so the two models differ only where the 18 points know nothing: hand, fingers, head,
/// trunk, feet, toes.
struct BoneCapsuleRadii {
  double head = 0.10;             ///< half the head length (≈ 0.20 m); reaches the nose (BvhFaceOffsets: 0.10 m ahead)
  double neck = 0.06;             ///< as the 18-point model (neck circumference ≈ 0.38 m)
  double trunk = 0.15;            ///< half the chest breadth (≈ 0.30 m; chest depth ≈ 0.25 m)
  double shoulder_girdle = 0.07;  ///< as the 18-point model
  double hip_girdle = 0.09;       ///< as the 18-point model (hip breadth ≈ 0.36 m, hip joints ≈ 0.2 m apart)
  double upper_arm = 0.05;        ///< as the 18-point model (upper-arm circumference ≈ 0.32 m)
  double forearm = 0.045;         ///< as the 18-point model (forearm circumference ≈ 0.29 m, wrist ≈ 0.175 m)
  double palm = 0.045;            ///< half the hand breadth at the knuckles (≈ 0.09 m)
  double finger = 0.012;          ///< half a finger breadth at its base (≈ 0.02 m), rounded up; the thumb too
  double thigh = 0.075;           ///< as the 18-point model (mid-thigh circumference ≈ 0.50 m)
  double shin = 0.055;            ///< as the 18-point model (calf ≈ 0.39 m, ankle ≈ 0.23 m)
  double foot = 0.05;             ///< half the foot breadth (≈ 0.10 m)
  double toe = 0.04;              ///< half the foot's breadth across the toes (≈ 0.08 m)
};

/// One bone of a hierarchy (point `from` → its child `to`) as a capsule.
struct BoneCapsule {
  std::size_t from = 0;
  std::size_t to = 0;
  BoneClass bone_class = BoneClass::Trunk;
  BodyPart body_part = BodyPart::Torso;
  double radius_m = 0.0;
};

/// Every bone of `hierarchy` (each point with a parent) as a capsule, its class found from the
/// COCO landmarks of `hierarchy.coco_points`: a bone ending at a shoulder or hip joint is a girdle;
/// otherwise the nearest landmark at or above its upper end decides (wrist: palm, or finger when
/// the bone ends a chain; elbow: forearm; shoulder: upper arm; hip, knee, ankle: thigh, shin, foot
/// or toe; neck: neck; head: head), none makes it trunk. Zero-length bones are spheres.
std::vector<BoneCapsule> bone_capsules(const HierarchyMotion& hierarchy, const BoneCapsuleRadii& radii = {});

/// Which body the ground truth measured.
enum class TruthBodyModel : std::uint8_t {
  Points18,   ///< the 18 COCO points as 19 capsules (HumanCapsuleRadii): hand and head are spheres
  WholeBody,  ///< every bone of the recording's hierarchy (BoneCapsuleRadii)
};

/// "18 points" or "whole body".
std::string_view to_string(TruthBodyModel m) noexcept;

/// A robot touching a person is moving when the touching link's surface point is faster than this
/// (m/s); slower it counts as stopped (speed and separation monitoring allows that contact).
inline constexpr double kMovingContactSpeed_mps = 0.05;

/// A time span of contact, with where it starts.
struct ContactInterval {
  double begin_s = 0.0;
  double end_s = 0.0;
  BodyPart body_part = BodyPart::Torso;  ///< the part touching first
  std::size_t link = 0;                  ///< 0-based robot body touching first
  /// The fastest the touching link's surface point (at the closest point to the person) moved at
  /// any step of the contact (m/s, a 1 ms forward difference of the robot's actual motion).
  double link_speed_mps = 0.0;
  std::size_t person = 0;  ///< which person touches (0-based; combined_ground_truth)
  [[nodiscard]] bool robot_moving() const noexcept { return link_speed_mps > kMovingContactSpeed_mps; }
};

struct GroundTruth {
  std::vector<ContactInterval> contacts;
  double min_distance_m = 0.0;   ///< smallest surface-to-surface distance (negative: penetration)
  double min_distance_time_s = 0.0;
  /// At the closest approach (min_distance_time_s): the body part and 0-based robot body nearest
  /// each other, and how fast that link's surface point closest to the person moved (m/s, the
  /// same 1 ms forward difference as ContactInterval::link_speed_mps): a near miss of a moving
  /// link or of one at rest.
  BodyPart closest_part = BodyPart::Torso;
  std::size_t closest_link = 0;
  double closest_link_speed_mps = 0.0;
  std::size_t closest_person = 0;  ///< combined_ground_truth: whose the closest approach is
  double step_s = 0.0;
  TruthBodyModel body_model = TruthBodyModel::Points18;
  std::size_t capsules = 0;      ///< human capsules measured
  [[nodiscard]] bool collides() const noexcept { return !contacts.empty(); }
  [[nodiscard]] double first_contact() const noexcept { return contacts.empty() ? 0.0 : contacts.front().begin_s; }
  /// Contacts while the robot moved (ContactInterval::robot_moving) and with a robot at rest.
  [[nodiscard]] std::size_t contacts_moving() const noexcept;
  [[nodiscard]] std::size_t contacts_stopped() const noexcept { return contacts.size() - contacts_moving(); }
};

/// Smallest surface-to-surface distance (m, negative when they interpenetrate) between the human
/// capsules of joint positions `p` and the robot's link capsules at `pose`; names the closest
/// body part and 0-based link, and the point of that link's surface closest to the person (world).
double human_robot_distance(const std::array<Eigen::Vector3d, kJointCount>& p, const RobotModel& robot, const RobotPose& pose,
                            const HumanCapsuleRadii& radii, BodyPart* part = nullptr, std::size_t* link = nullptr,
                            Eigen::Vector3d* robot_point = nullptr);

/// The same for bone capsules over the hierarchy's point positions `points`.
double bones_robot_distance(std::span<const BoneCapsule> capsules, std::span<const Eigen::Vector3d> points, const RobotModel& robot,
                            const RobotPose& pose, BodyPart* part = nullptr, std::size_t* link = nullptr,
                            Eigen::Vector3d* robot_point = nullptr);

/// Evaluates distance every `step_s` (≤ 0.002 s) over [t_begin, t_end] on the monitor's clock.
/// `human` holds clean frames (all joints observed, world frame) interpolated linearly in time;
/// the robot follows `schedule` (its pose held before the first and after the last task): at
/// schedule time t (its plan), or, given `actual`, at the schedule time it actually reached,
/// actual->schedule_time_at(t) (the closed loop: slowed or stopped by the monitor).
GroundTruth ground_truth(const Recording& human, const RobotModel& robot, const TaskSchedule& schedule, double t_begin,
                         double t_end, double step_s = 0.002, const HumanCapsuleRadii& radii = {},
                         const ScheduleTimeline* actual = nullptr);

/// The same over every bone of `body` (`bone_capsules`), its points interpolated linearly in time.
/// With `points18` (the same motion's 18 points, clean), the body is the union of both models: a
/// distance is the smaller of the two. Recorded hands and heads are often shorter than real ones
/// (the CMU clips' fingers carry no data: their hands end 8 cm past the wrist, where the 18-point
/// model's hand sphere reaches as far and wider), so the union keeps the truth from ever being
/// thinner than the 18-point model while every bone the recording has still counts.
GroundTruth whole_body_ground_truth(const HierarchyMotion& body, const RobotModel& robot, const TaskSchedule& schedule,
                                    double t_begin, double t_end, double step_s = 0.002, const BoneCapsuleRadii& radii = {},
                                    const Recording* points18 = nullptr, const ScheduleTimeline* actual = nullptr);

/// Several people's truths as one (issue 13): every contact, each tagged with its person's index
/// in `each`, in order of beginning; the closest approach the closest of all (with its person in
/// closest_person). The body model and step are the first's, the capsules the sum.
GroundTruth combined_ground_truth(std::span<const GroundTruth> each);

/// The ground truth in one line: "contact at 6.364 s (r_hand, link 6)" (its first contact, link
/// 1-based) or "no contact (closest 0.344 m at 4.592 s)".
std::string describe_truth(const GroundTruth& truth);

/// The body model in a few words: "whole body, 37 bone capsules" or "18 points, 19 capsules".
std::string describe_truth_model(const GroundTruth& truth);

/// One contact: "6.364 - 6.512 s: r_hand, link 6".
std::string describe_contact(const ContactInterval& contact);

/// The closest approach (negative: the deepest penetration) and its parts: "0.150 m at 1.516 s,
/// r_hand to link 6 (its surface point at 0.420 m/s)".
std::string describe_closest_approach(const GroundTruth& truth);

}  // namespace sweepwatch
