#include "sweepwatch/skeleton/repair.hpp"

#include "sweepwatch/skeleton/torso_frame.hpp"

namespace sweepwatch {
namespace {

// Every joint but the neck, the hips (required) and the nose (approximated first), ordered so
// that each parent comes before its children.
constexpr std::array<Joint, kJointCount - 4> kRepairOrder = {
    Joint::REye,      Joint::LEye,   Joint::REar,   Joint::LEar,   Joint::RShoulder,
    Joint::LShoulder, Joint::RElbow, Joint::LElbow, Joint::RWrist, Joint::LWrist,
    Joint::RKnee,     Joint::LKnee,  Joint::RAnkle, Joint::LAnkle};

void mark_repaired(JointState& s, const Eigen::Vector3d& p, Joint mapped_to) noexcept {
  s.position = p;
  s.confidence = 0.0F;
  s.status = JointStatus::Repaired;
  s.mapped_to = mapped_to;
}

// Mean of the observed joints among a and b; returns the first observed one through `first`.
bool mean_of_observed(const SkeletonFrame& f, Joint a, Joint b, Eigen::Vector3d& mean, Joint& first) noexcept {
  const bool oa = f[a].observed();
  const bool ob = f[b].observed();
  if (oa && ob) {
    mean = 0.5 * (f[a].position + f[b].position);
  } else if (oa) {
    mean = f[a].position;
  } else if (ob) {
    mean = f[b].position;
  } else {
    return false;
  }
  first = oa ? a : b;
  return true;
}

}  // namespace

RepairResult repair(SkeletonFrame& frame, const BodyProfile& profile) noexcept {
  RepairResult r;
  if (frame[Joint::Neck].missing()) {
    r.status = RepairStatus::NeckMissing;
    return r;
  }
  if (frame[Joint::RHip].missing()) {
    r.status = RepairStatus::RHipMissing;
    return r;
  }
  if (frame[Joint::LHip].missing()) {
    r.status = RepairStatus::LHipMissing;
    return r;
  }
  JointState& nose = frame[Joint::Nose];
  if (nose.missing()) {
    const BodyDimensions& d = profile.dimensions;
    const TorsoFrame torso = torso_frame(frame[Joint::Neck].position, frame[Joint::RHip].position,
                                         frame[Joint::LHip].position);
    Eigen::Vector3d p;
    Joint source = Joint::Neck;
    if (mean_of_observed(frame, Joint::REye, Joint::LEye, p, source)) {
      mark_repaired(nose, p, source);
    } else if (mean_of_observed(frame, Joint::REar, Joint::LEar, p, source)) {
      mark_repaired(nose, p + d.nose_ahead_of_ears_m * torso.u_z(), source);
    } else {
      mark_repaired(nose,
                    frame[Joint::Neck].position - d.nose_above_neck_m * torso.u_x() + d.nose_ahead_of_neck_m * torso.u_z(),
                    Joint::Neck);
    }
    ++r.joints_repaired;
  }
  for (Joint j : kRepairOrder) {
    JointState& s = frame[j];
    if (!s.missing()) continue;
    const Joint p = *parent(j);
    const JointState& ps = frame[p];
    // A repaired nose is an approximation, not a copy: joints mapped onto it name the nose.
    const Joint ancestor = (ps.repaired() && p != Joint::Nose) ? ps.mapped_to : p;
    mark_repaired(s, ps.position, ancestor);
    ++r.joints_repaired;
  }
  return r;
}

const char* to_string(RepairStatus s) noexcept {
  switch (s) {
    case RepairStatus::Repaired: return "repaired";
    case RepairStatus::NeckMissing: return "neck missing";
    case RepairStatus::RHipMissing: return "r_hip missing";
    case RepairStatus::LHipMissing: return "l_hip missing";
  }
  return "unknown";
}

}  // namespace sweepwatch
