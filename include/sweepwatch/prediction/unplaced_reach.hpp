#pragma once
/// \file
/// The reach of a limb the monitor cannot place (beyond the paper; docs/DESIGN.md 6.6, "Reach of
/// an unplaced limb"). §3.4 repairs a missing joint onto its nearest present ancestor. When no
/// camera, no carry (HiddenJointCarry: it needs one earlier sighting) and no estimate supplies a
/// wrist, the arm then ends at the elbow and the hand is nowhere, although it may be anywhere
/// within forearm + hand of the elbow. Such a limb is given its reach: the solid ball of that radius
/// around the joint it was repaired onto, swept with that joint from the present to the predicted
/// pose (sweep/ball_sweep.hpp), so the check finds a contact wherever the hidden hand could be.
///
/// Radii from the body profile (nominal segment lengths, BodyDimensions):
/// - wrist unplaced, elbow placed: around the elbow, forearm + hand_length_m + hand_half_width_m
///   (the curves' hand reaches hand_length_m beyond the wrist, hand_half_width_m wide);
/// - wrist and elbow unplaced: around the shoulder, upper arm + forearm + the hand;
/// - with ReachRule::Limbs also the legs: ankle unplaced around the knee, shin +
///   foot_half_width_m; ankle and knee around the hip, thigh + shin + foot_half_width_m.
/// A shoulder (or hip) repaired onto the neck is not widened further: the profile has no
/// neck–shoulder length; that ball is short by the shoulder's offset (documented limit).

#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"
#include "sweepwatch/sweep/ball_sweep.hpp"

namespace sweepwatch {

/// Which limbs an unplaced end joint gives its reach to.
enum class ReachRule : std::uint8_t {
  Off = 0,  ///< §3.4 alone: the limb ends where it was repaired
  Arms,     ///< a hidden wrist (and elbow) reach around the elbow (shoulder)
  Limbs,    ///< arms and legs (ankle, knee)
};

/// One unplaced limb: its end joint (wrist or ankle), the joint the reach is centred on (the
/// nearest placed one up the limb: elbow, shoulder, knee or hip) and the reach's radius, m.
struct LimbReach {
  Joint end = Joint::RWrist;
  Joint anchor = Joint::RElbow;
  double radius_m = 0.0;
};

/// The limbs of one repaired frame that are given their reach.
struct UnplacedReach {
  std::array<LimbReach, 4> limbs{};
  std::uint8_t count = 0;
  /// Bit index(j) for every joint given its reach (the unplaced wrist, elbow, ankle, knee).
  std::uint32_t joints = 0;
};

/// The unplaced limbs of `repaired` (after §3.4; a joint is unplaced when it is Repaired onto
/// another joint, mapped_to ≠ itself; a carried joint is mapped onto itself and is placed) under
/// `rule`, with their radii from `profile`. Allocation-free.
[[nodiscard]] UnplacedReach unplaced_reach(const SkeletonFrame& repaired, const BodyProfile& profile, ReachRule rule) noexcept;

/// The window's balls (sweep/ball_sweep.hpp): each limb's anchor where `from` has it (the window's
/// first pose) and where `to` has it (its last pose, the prediction). Allocation-free.
[[nodiscard]] ReachBalls reach_balls(const UnplacedReach& reach, const SkeletonFrame& from, const SkeletonFrame& to) noexcept;

/// "off", "arms", "limbs".
const char* to_string(ReachRule r) noexcept;
/// Inverse of to_string(); false when the name is unknown.
[[nodiscard]] bool reach_rule_from_name(std::string_view name, ReachRule& out) noexcept;

}  // namespace sweepwatch
