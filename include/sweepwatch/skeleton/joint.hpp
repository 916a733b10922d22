#pragma once
/// \file
/// The 18 joints of the COCO-18 skeleton (OpenPose, cubemos / RealSense ST SDK, ZED BODY_18),
/// and the one place where the skeleton's structure is defined: the kinematic hierarchy of §3.4
/// (parent, child), the bones drawn between joints, and the segments the plausibility filter
/// of §3.2 judges.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace sweepwatch {

/// COCO-18 joint index. The numeric value is the index in every 18-joint array.
enum class Joint : std::uint8_t {
  Nose = 0,
  Neck = 1,  ///< "torso" P1 of the paper
  RShoulder = 2,
  RElbow = 3,
  RWrist = 4,
  LShoulder = 5,
  LElbow = 6,
  LWrist = 7,
  RHip = 8,
  RKnee = 9,
  RAnkle = 10,
  LHip = 11,
  LKnee = 12,
  LAnkle = 13,
  REye = 14,
  LEye = 15,
  REar = 16,
  LEar = 17,
};

inline constexpr std::size_t kJointCount = 18;

/// All joints in index order, for range-for loops.
inline constexpr std::array<Joint, kJointCount> kAllJoints = {
    Joint::Nose,   Joint::Neck,  Joint::RShoulder, Joint::RElbow, Joint::RWrist, Joint::LShoulder,
    Joint::LElbow, Joint::LWrist, Joint::RHip,     Joint::RKnee,  Joint::RAnkle, Joint::LHip,
    Joint::LKnee,  Joint::LAnkle, Joint::REye,     Joint::LEye,   Joint::REar,   Joint::LEar};

constexpr std::size_t index(Joint j) noexcept { return static_cast<std::size_t>(j); }

/// snake_case name used in files and reports, e.g. "r_wrist".
std::string_view joint_name(Joint j) noexcept;

/// Inverse of joint_name(); empty when the name is unknown.
std::optional<Joint> joint_from_name(std::string_view name) noexcept;

/// Parent in the kinematic hierarchy of §3.4 (Fig. 5): wrist → elbow → shoulder → neck,
/// ankle → knee → hip → neck, ear → eye → nose → neck. The neck is the root (no parent).
std::optional<Joint> parent(Joint j) noexcept;

/// Child used for boundary-point directions (§3.4, "child joint structure"): the next joint
/// along the limb chain (shoulder → elbow → wrist, hip → knee → ankle, nose → neck has none).
/// Joints at the end of a chain (wrists, ankles, ears) and the neck have no child.
std::optional<Joint> child(Joint j) noexcept;

/// Number of ancestors between j and the root (neck = 0, shoulder = 1, wrist = 3).
int depth(Joint j) noexcept;

/// A bone: a straight connection between two joints, drawn and judged as a unit.
struct Bone {
  Joint from;  ///< end nearer to the root
  Joint to;
};

/// Every parent→child connection of the hierarchy (17 bones), in joint order.
const std::array<Bone, kJointCount - 1>& bones() noexcept;

/// The body segments judged by the plausibility filter of §3.2: "neck, arms, forearms, torso,
/// thighs and shins". The torso is judged on each side (neck→hip).
enum class Segment : std::uint8_t {
  Neck = 0,   ///< nose ↔ neck
  RUpperArm,  ///< r_shoulder ↔ r_elbow
  LUpperArm,
  RForearm,  ///< r_elbow ↔ r_wrist
  LForearm,
  RTorso,  ///< neck ↔ r_hip
  LTorso,
  RThigh,  ///< r_hip ↔ r_knee
  LThigh,
  RShin,  ///< r_knee ↔ r_ankle
  LShin,
};

inline constexpr std::size_t kSegmentCount = 11;

inline constexpr std::array<Segment, kSegmentCount> kAllSegments = {
    Segment::Neck,   Segment::RUpperArm, Segment::LUpperArm, Segment::RForearm,
    Segment::LForearm, Segment::RTorso,  Segment::LTorso,    Segment::RThigh,
    Segment::LThigh, Segment::RShin,     Segment::LShin};

constexpr std::size_t index(Segment s) noexcept { return static_cast<std::size_t>(s); }

/// The two joints a segment measures.
Bone segment_ends(Segment s) noexcept;

/// snake_case name used in body profiles and reports, e.g. "r_forearm".
std::string_view segment_name(Segment s) noexcept;

/// Inverse of segment_name(); empty when the name is unknown.
std::optional<Segment> segment_from_name(std::string_view name) noexcept;

/// True for segments that end in a hand, a foot or the head (neck, forearms, shins): Fig. 3 shows
/// these measured with much more variability, so they get wider default tolerances.
bool is_extremity(Segment s) noexcept;

}  // namespace sweepwatch
