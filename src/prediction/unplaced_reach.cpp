#include "sweepwatch/prediction/unplaced_reach.hpp"

#include "sweepwatch/human/boundary_curves.hpp"

namespace sweepwatch {
namespace {

struct LimbChain {
  Joint root, middle, end;
  Segment upper, lower;
  HumanCurve side;
  BodyPart extremity;
  bool arm;
};

constexpr std::array<LimbChain, 4> kChains = {{
    {Joint::RShoulder, Joint::RElbow, Joint::RWrist, Segment::RUpperArm, Segment::RForearm, HumanCurve::RArmSide, BodyPart::RHand, true},
    {Joint::LShoulder, Joint::LElbow, Joint::LWrist, Segment::LUpperArm, Segment::LForearm, HumanCurve::LArmSide, BodyPart::LHand, true},
    {Joint::RHip, Joint::RKnee, Joint::RAnkle, Segment::RThigh, Segment::RShin, HumanCurve::RLegSide, BodyPart::RFoot, false},
    {Joint::LHip, Joint::LKnee, Joint::LAnkle, Segment::LThigh, Segment::LShin, HumanCurve::LLegSide, BodyPart::LFoot, false},
}};

// Repaired onto another joint (§3.4), not carried onto itself.
bool unplaced(const SkeletonFrame& f, Joint j) noexcept { return f[j].repaired() && f[j].mapped_to != j; }

}  // namespace

UnplacedReach unplaced_reach(const SkeletonFrame& f, const BodyProfile& profile, ReachRule rule) noexcept {
  UnplacedReach out;
  if (rule == ReachRule::Off) return out;
  const BodyDimensions& d = profile.dimensions;
  for (const LimbChain& c : kChains) {
    if (!c.arm && rule != ReachRule::Limbs) continue;
    if (!unplaced(f, c.end)) continue;
    // The extremity beyond the end joint as the curves draw it: a hand hand_length_m beyond the
    // wrist and hand_half_width_m wide; a foot's points at the ankle, foot_half_width_m out.
    const double extremity = c.arm ? d.hand_length_m + d.hand_half_width_m : d.foot_half_width_m;
    LimbReach r{c.end, c.middle, profile[c.lower].nominal_m + extremity};
    out.joints |= 1U << index(c.end);
    if (unplaced(f, c.middle)) {
      r.anchor = c.root;
      r.radius_m += profile[c.upper].nominal_m;
      out.joints |= 1U << index(c.middle);
    }
    out.limbs[out.count++] = r;
  }
  return out;
}

ReachBalls reach_balls(const UnplacedReach& reach, const SkeletonFrame& from, const SkeletonFrame& to) noexcept {
  ReachBalls out;
  for (std::uint8_t k = 0; k < reach.count; ++k) {
    const LimbReach& r = reach.limbs[k];
    const LimbChain* chain = &kChains[0];
    for (const LimbChain& c : kChains)
      if (c.end == r.end) chain = &c;
    // The label of the curves' extremity point on the limb's side profile (its segment 2).
    const std::uint32_t label = human_label(static_cast<std::uint32_t>(chain->side), 2, chain->extremity);
    out.balls[out.count++] = {from[r.anchor].position, to[r.anchor].position, r.radius_m, label};
  }
  return out;
}

const char* to_string(ReachRule r) noexcept {
  switch (r) {
    case ReachRule::Off: return "off";
    case ReachRule::Arms: return "arms";
    case ReachRule::Limbs: return "limbs";
  }
  return "off";
}

bool reach_rule_from_name(std::string_view name, ReachRule& out) noexcept {
  for (ReachRule r : {ReachRule::Off, ReachRule::Arms, ReachRule::Limbs})
    if (name == to_string(r)) {
      out = r;
      return true;
    }
  return false;
}

}  // namespace sweepwatch
