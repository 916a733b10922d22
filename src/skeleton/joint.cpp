#include "sweepwatch/skeleton/joint.hpp"

namespace sweepwatch {
namespace {

constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "nose",   "neck",   "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow", "l_wrist", "r_hip",
    "r_knee", "r_ankle", "l_hip",     "l_knee",  "l_ankle", "r_eye",      "l_eye",   "r_ear",   "l_ear"};

// kParent[j] = parent of j; the neck's own entry is unused (it is the root).
constexpr std::array<Joint, kJointCount> kParent = {
    Joint::Neck,      // nose
    Joint::Neck,      // neck (root)
    Joint::Neck,      // r_shoulder
    Joint::RShoulder, // r_elbow
    Joint::RElbow,    // r_wrist
    Joint::Neck,      // l_shoulder
    Joint::LShoulder, // l_elbow
    Joint::LElbow,    // l_wrist
    Joint::Neck,      // r_hip
    Joint::RHip,      // r_knee
    Joint::RKnee,     // r_ankle
    Joint::Neck,      // l_hip
    Joint::LHip,      // l_knee
    Joint::LKnee,     // l_ankle
    Joint::Nose,      // r_eye
    Joint::Nose,      // l_eye
    Joint::REye,      // r_ear
    Joint::LEye,      // l_ear
};

constexpr std::array<Bone, kJointCount - 1> kBones = {{
    {Joint::Neck, Joint::Nose},
    {Joint::Neck, Joint::RShoulder},
    {Joint::RShoulder, Joint::RElbow},
    {Joint::RElbow, Joint::RWrist},
    {Joint::Neck, Joint::LShoulder},
    {Joint::LShoulder, Joint::LElbow},
    {Joint::LElbow, Joint::LWrist},
    {Joint::Neck, Joint::RHip},
    {Joint::RHip, Joint::RKnee},
    {Joint::RKnee, Joint::RAnkle},
    {Joint::Neck, Joint::LHip},
    {Joint::LHip, Joint::LKnee},
    {Joint::LKnee, Joint::LAnkle},
    {Joint::Nose, Joint::REye},
    {Joint::Nose, Joint::LEye},
    {Joint::REye, Joint::REar},
    {Joint::LEye, Joint::LEar},
}};

constexpr std::array<std::string_view, kSegmentCount> kSegmentNames = {
    "neck",    "r_upper_arm", "l_upper_arm", "r_forearm", "l_forearm", "r_torso",
    "l_torso", "r_thigh",     "l_thigh",     "r_shin",    "l_shin"};

constexpr std::array<Bone, kSegmentCount> kSegmentEnds = {{
    {Joint::Neck, Joint::Nose},
    {Joint::RShoulder, Joint::RElbow},
    {Joint::LShoulder, Joint::LElbow},
    {Joint::RElbow, Joint::RWrist},
    {Joint::LElbow, Joint::LWrist},
    {Joint::Neck, Joint::RHip},
    {Joint::Neck, Joint::LHip},
    {Joint::RHip, Joint::RKnee},
    {Joint::LHip, Joint::LKnee},
    {Joint::RKnee, Joint::RAnkle},
    {Joint::LKnee, Joint::LAnkle},
}};

}  // namespace

std::string_view joint_name(Joint j) noexcept { return kJointNames[index(j)]; }

std::optional<Joint> joint_from_name(std::string_view name) noexcept {
  for (Joint j : kAllJoints) {
    if (kJointNames[index(j)] == name) return j;
  }
  return std::nullopt;
}

std::optional<Joint> parent(Joint j) noexcept {
  if (j == Joint::Neck) return std::nullopt;
  return kParent[index(j)];
}

std::optional<Joint> child(Joint j) noexcept {
  switch (j) {
    case Joint::RShoulder: return Joint::RElbow;
    case Joint::RElbow: return Joint::RWrist;
    case Joint::LShoulder: return Joint::LElbow;
    case Joint::LElbow: return Joint::LWrist;
    case Joint::RHip: return Joint::RKnee;
    case Joint::RKnee: return Joint::RAnkle;
    case Joint::LHip: return Joint::LKnee;
    case Joint::LKnee: return Joint::LAnkle;
    case Joint::REye: return Joint::REar;
    case Joint::LEye: return Joint::LEar;
    default: return std::nullopt;
  }
}

int depth(Joint j) noexcept {
  int d = 0;
  for (auto p = parent(j); p; p = parent(*p)) ++d;
  return d;
}

const std::array<Bone, kJointCount - 1>& bones() noexcept { return kBones; }

Bone segment_ends(Segment s) noexcept { return kSegmentEnds[index(s)]; }

std::string_view segment_name(Segment s) noexcept { return kSegmentNames[index(s)]; }

std::optional<Segment> segment_from_name(std::string_view name) noexcept {
  for (Segment s : kAllSegments) {
    if (kSegmentNames[index(s)] == name) return s;
  }
  return std::nullopt;
}

bool is_extremity(Segment s) noexcept {
  switch (s) {
    case Segment::Neck:
    case Segment::RForearm:
    case Segment::LForearm:
    case Segment::RShin:
    case Segment::LShin: return true;
    default: return false;
  }
}

}  // namespace sweepwatch
