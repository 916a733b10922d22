#include "sweepwatch/human/boundary_curves.hpp"

#include <array>

namespace sweepwatch {
namespace {

constexpr double kTiny = 1e-9;

enum class Rule : std::uint8_t { Inner, Outer, Neck7, Head8, Head9, Neck10, Crotch22 };

struct PointSpec {
  Rule rule;
  Joint joint;    // for Inner / Outer
  BodyPart part;  // of the segment from this point to the next
};

using J = Joint;
using B = BodyPart;

// Fig. 2 as read in docs/DESIGN.md; entry k is BP(k+1).
constexpr std::array<PointSpec, kPrimaryCurvePoints> kPrimary = {{
    {Rule::Inner, J::RShoulder, B::RUpperArm},  // BP1 right armpit
    {Rule::Inner, J::RElbow, B::RForearm},
    {Rule::Inner, J::RWrist, B::RHand},
    {Rule::Outer, J::RWrist, B::RForearm},
    {Rule::Outer, J::RElbow, B::RUpperArm},
    {Rule::Outer, J::RShoulder, B::Torso},  // BP6 top of the right shoulder
    {Rule::Neck7, J::Neck, B::Head},        // BP7
    {Rule::Head8, J::Nose, B::Head},        // BP8
    {Rule::Head9, J::Nose, B::Head},        // BP9
    {Rule::Neck10, J::Neck, B::Torso},      // BP10
    {Rule::Outer, J::LShoulder, B::LUpperArm},
    {Rule::Outer, J::LElbow, B::LForearm},
    {Rule::Outer, J::LWrist, B::LHand},
    {Rule::Inner, J::LWrist, B::LForearm},
    {Rule::Inner, J::LElbow, B::LUpperArm},
    {Rule::Inner, J::LShoulder, B::Torso},  // BP16 left armpit
    {Rule::Outer, J::LHip, B::LThigh},
    {Rule::Outer, J::LKnee, B::LShin},
    {Rule::Outer, J::LAnkle, B::LFoot},
    {Rule::Inner, J::LAnkle, B::LShin},
    {Rule::Inner, J::LKnee, B::LThigh},
    {Rule::Crotch22, J::Neck, B::RThigh},  // BP22
    {Rule::Inner, J::RKnee, B::RShin},
    {Rule::Inner, J::RAnkle, B::RFoot},
    {Rule::Outer, J::RAnkle, B::RShin},
    {Rule::Outer, J::RKnee, B::RThigh},
    {Rule::Outer, J::RHip, B::Torso},  // BP27, closing to BP1
}};

struct LimbSpec {
  Joint root;
  Joint middle;
  Joint end;
  BodyPart upper;
  BodyPart lower;
  BodyPart extremity;
};

constexpr std::array<LimbSpec, 4> kLimbs = {{
    {J::RShoulder, J::RElbow, J::RWrist, B::RUpperArm, B::RForearm, B::RHand},
    {J::LShoulder, J::LElbow, J::LWrist, B::LUpperArm, B::LForearm, B::LHand},
    {J::RHip, J::RKnee, J::RAnkle, B::RThigh, B::RShin, B::RFoot},
    {J::LHip, J::LKnee, J::LAnkle, B::LThigh, B::LShin, B::LFoot},
}};

bool is_right(Joint j) noexcept {
  switch (j) {
    case J::RShoulder:
    case J::RElbow:
    case J::RWrist:
    case J::RHip:
    case J::RKnee:
    case J::RAnkle: return true;
    default: return false;
  }
}

double half_width(Joint j, const BodyDimensions& d) noexcept {
  switch (j) {
    case J::RWrist:
    case J::LWrist: return d.hand_half_width_m;
    case J::RAnkle:
    case J::LAnkle: return d.foot_half_width_m;
    case J::RHip:
    case J::LHip:
    case J::RKnee:
    case J::LKnee: return d.leg_half_width_m;
    default: return d.arm_half_width_m;
  }
}

class Builder {
 public:
  Builder(const SkeletonFrame& f, const TorsoFrame& torso, const BodyDimensions& d, const JointWidening* widening)
      : f_(f), uz_(torso.u_z()), ux_(torso.u_x()), d_(d), widening_(widening) {}

  // The joint's half-width: the profile's, grown by its widening.
  [[nodiscard]] double width(Joint j) const noexcept { return half_width(j, d_) + grown(j); }

  // Where a joint's boundary points are centred: the joint itself, except for the hands, whose
  // points sit the hand's length (grown by the wrist's widening) beyond the wrist along the forearm
  // (3-D, not projected).
  [[nodiscard]] Eigen::Vector3d centre(Joint j) const noexcept {
    if (j != Joint::RWrist && j != Joint::LWrist) return p(j);
    const Eigen::Vector3d forearm = p(j) - p(*parent(j));
    const double n = forearm.norm();
    return n > kTiny ? Eigen::Vector3d(p(j) + ((d_.hand_length_m + grown(j)) / n) * forearm) : p(j);
  }

  // eq. 20: projection into the torso plane (u_z is unit).
  [[nodiscard]] Eigen::Vector3d project(const Eigen::Vector3d& u) const noexcept { return u - u.dot(uz_) * uz_; }

  [[nodiscard]] const Eigen::Vector3d& p(Joint j) const noexcept { return f_[j].position; }

  // In-plane direction of the limb at j: towards its child, else from its parent, else up the
  // chain; the torso's down axis when every candidate vanishes (all joints repaired together).
  [[nodiscard]] Eigen::Vector3d limb_direction(Joint j) const noexcept {
    if (const auto c = child(j)) {
      const Eigen::Vector3d d = project(p(*c) - p(j));
      if (d.norm() > kTiny) return d.normalized();
    }
    for (Joint a = j; a != Joint::Neck;) {
      const Joint up = *parent(a);
      const Eigen::Vector3d d = project(p(a) - p(up));
      if (d.norm() > kTiny) return d.normalized();
      a = up;
    }
    return ux_;
  }

  // Unit in-plane normal of the limb pointing to its inner side (towards the body when the limb
  // hangs down): u_z × d for right limbs, its opposite for left limbs.
  [[nodiscard]] Eigen::Vector3d inner_normal(Joint j) const noexcept {
    const Eigen::Vector3d n = uz_.cross(limb_direction(j));
    return is_right(j) ? n : Eigen::Vector3d(-n);
  }

  // Direction of the joint's boundary points (eqs 18–21), unit, pointing to the inner side.
  // Hands and feet, straight limbs (b → 0) and joints whose neighbour coincides with them use
  // the limb normal.
  [[nodiscard]] Eigen::Vector3d boundary_direction(Joint j) const noexcept {
    const Eigen::Vector3d n = inner_normal(j);
    const auto par = parent(j);
    const auto chi = child(j);
    if (!par || !chi) return n;
    const Eigen::Vector3d u_minus = project(p(*par) - p(j));  // eqs 18, 20
    const Eigen::Vector3d u_plus = project(p(*chi) - p(j));   // eqs 19, 20
    if (u_minus.norm() < kTiny || u_plus.norm() < kTiny) return n;
    const Eigen::Vector3d b = u_minus.normalized() + u_plus.normalized();  // eq. 21
    if (b.norm() < 1e-3) return n;
    const Eigen::Vector3d bn = b.normalized();
    return bn.dot(n) >= 0.0 ? bn : Eigen::Vector3d(-bn);
  }

 private:
  [[nodiscard]] double grown(Joint j) const noexcept { return widening_ != nullptr ? (*widening_)[index(j)] : 0.0; }

  const SkeletonFrame& f_;
  Eigen::Vector3d uz_;
  Eigen::Vector3d ux_;
  const BodyDimensions& d_;
  const JointWidening* widening_;
};

void set_layout(CurveSet& c) {
  std::uint32_t first = 0;
  c.curves.clear();
  c.curves.push_back({first, kPrimaryCurvePoints, true});
  first += kPrimaryCurvePoints;
  for (std::size_t k = 1; k < kHumanCurveCount; ++k) {
    c.curves.push_back({first, kSideCurvePoints, true});
    first += kSideCurvePoints;
  }
  c.points.assign(first, Eigen::Vector3d::Zero());
  c.labels.assign(first, 0);
  for (std::uint32_t k = 0; k < kPrimaryCurvePoints; ++k) c.labels[k] = human_label(0, k, kPrimary[k].part);
  for (std::uint32_t l = 0; l < kLimbs.size(); ++l) {
    const LimbSpec& s = kLimbs[l];
    const BodyPart parts[kSideCurvePoints] = {s.upper, s.lower, s.extremity, s.lower, s.upper, s.upper};
    const std::uint32_t curve = l + 1;
    for (std::uint32_t k = 0; k < kSideCurvePoints; ++k) c.labels[c.curves[curve].first + k] = human_label(curve, k, parts[k]);
  }
  const BodyPart torso_parts[kSideCurvePoints] = {B::Torso, B::Head, B::Head, B::Head, B::Torso, B::Torso};
  const std::uint32_t torso_curve = static_cast<std::uint32_t>(HumanCurve::TorsoSide);
  for (std::uint32_t k = 0; k < kSideCurvePoints; ++k)
    c.labels[c.curves[torso_curve].first + k] = human_label(torso_curve, k, torso_parts[k]);
}

}  // namespace

std::string_view body_part_name(BodyPart p) noexcept {
  static constexpr std::array<std::string_view, kBodyPartCount> kNames = {
      "head", "torso", "r_upper_arm", "r_forearm", "r_hand", "l_upper_arm", "l_forearm",
      "l_hand", "r_thigh", "r_shin", "r_foot", "l_thigh", "l_shin", "l_foot"};
  return kNames[static_cast<std::size_t>(p)];
}

CurveSet make_human_curve_set() {
  CurveSet c;
  set_layout(c);
  return c;
}

CurveStatus build_human_curves(const SkeletonFrame& f, const BodyProfile& profile, CurveSet& out, HumanCurveFrames* frames,
                               const JointWidening* widening) noexcept {
  for (const JointState& s : f.joints) {
    if (s.missing()) return CurveStatus::NotRepaired;
    if (!s.position.allFinite()) return CurveStatus::NonFinite;
  }
  const BodyDimensions& d = profile.dimensions;
  const TorsoFrame torso = torso_frame(f[J::Neck].position, f[J::RHip].position, f[J::LHip].position);
  const HeadFrame head = head_frame(f, torso, d);
  const Builder b(f, torso, d, widening);

  for (std::uint32_t k = 0; k < kPrimaryCurvePoints; ++k) {
    const PointSpec& s = kPrimary[k];
    Eigen::Vector3d& q = out.points[k];
    switch (s.rule) {
      case Rule::Inner: q = b.centre(s.joint) + b.width(s.joint) * b.boundary_direction(s.joint); break;
      case Rule::Outer: q = b.centre(s.joint) - b.width(s.joint) * b.boundary_direction(s.joint); break;
      case Rule::Neck7: q = torso.T * d.neck_right_torso; break;  // eq. 8
      case Rule::Head8: q = head.T * d.head_right_head; break;    // eq. 16
      case Rule::Head9: q = head.T * d.head_left_head; break;     // eq. 17
      case Rule::Neck10: q = torso.T * d.neck_left_torso; break;  // eq. 9
      case Rule::Crotch22: q = torso.T * d.crotch_torso; break;   // eq. 10
    }
  }

  // Side profiles: the same joints offset along the torso normal u_z instead of in its plane.
  const Eigen::Vector3d uz = torso.u_z();
  for (std::uint32_t l = 0; l < kLimbs.size(); ++l) {
    const LimbSpec& s = kLimbs[l];
    Eigen::Vector3d* q = &out.points[out.curves[l + 1].first];
    const Joint chain[3] = {s.root, s.middle, s.end};
    for (int k = 0; k < 3; ++k) {
      const double w = b.width(chain[k]);
      q[k] = b.centre(chain[k]) + w * uz;
      q[5 - k] = b.centre(chain[k]) - w * uz;
    }
  }
  Eigen::Vector3d* t = &out.points[out.curves[static_cast<std::size_t>(HumanCurve::TorsoSide)].first];
  const Eigen::Vector3d crotch = torso.T * d.crotch_torso;
  const Eigen::Vector3d neck = f[J::Neck].position;
  const Eigen::Vector3d head_top = head.T * (0.5 * (d.head_right_head + d.head_left_head));
  const Eigen::Vector3d hz = head.T.linear().col(2);
  t[0] = crotch + d.torso_half_depth_m * uz;
  t[1] = neck + d.torso_half_depth_m * uz;
  t[2] = head_top + d.head_half_depth_m * hz;
  t[3] = head_top - d.head_half_depth_m * hz;
  t[4] = neck - d.torso_half_depth_m * uz;
  t[5] = crotch - d.torso_half_depth_m * uz;

  if (frames != nullptr) *frames = {torso, head};
  return CurveStatus::Ok;
}

}  // namespace sweepwatch
