#pragma once
/// \file
/// Human boundary curves of §3.3 for one repaired frame: the primary curve in the torso plane
/// (27 points; BP7–BP10 at the neck and head, BP22 at the crotch, as in Fig. 2) and five
/// side-profile curves offset along the chest normal u_z (right/left arm, right/left leg, and
/// torso–neck–head).
///
/// Primary curve, in order (docs/DESIGN.md): right arm (armpit → elbow → hand → back up the outer
/// side, BP1–BP6), right neck BP7, head BP8, BP9, left neck BP10, left arm (BP11–BP16), left leg
/// (outer side down, inner side up, BP17–BP21), crotch BP22, right leg (inner down, outer up,
/// BP23–BP27), closed back to BP1. A joint contributes its two points on the bisector b of the
/// torso-plane projections of the directions to its parent and child (eqs 18–21), offset by the
/// limb's half-width; a hand or foot its two points normal to the direction to its parent (a hand's
/// centred `hand_length_m` beyond the wrist: the tracker's wrist is not the fingertip).

#include <array>
#include <cstdint>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/human/head_frame.hpp"
#include "sweepwatch/skeleton/torso_frame.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"
#include "sweepwatch/sweep/curve_set.hpp"

namespace sweepwatch {

/// The curves of a human curve set, in storage order.
enum class HumanCurve : std::uint8_t { Primary = 0, RArmSide, LArmSide, RLegSide, LLegSide, TorsoSide };

inline constexpr std::size_t kHumanCurveCount = 6;
inline constexpr std::uint32_t kPrimaryCurvePoints = 27;
inline constexpr std::uint32_t kSideCurvePoints = 6;

/// An empty-positioned curve set with the human layout (points, labels, curves): allocate once,
/// then fill with build_human_curves() every frame.
CurveSet make_human_curve_set();

enum class [[nodiscard]] CurveStatus : std::uint8_t {
  Ok = 0,
  NotRepaired,  ///< a joint is missing: run repair() first
  NonFinite,    ///< a joint position is NaN or infinite
};

/// The frames the curves were built in, for display and tests.
struct HumanCurveFrames {
  TorsoFrame torso;
  HeadFrame head;
};

/// Extra half-width per joint (m, indexed by `index(Joint)`): a limb joint's boundary points lie this
/// much farther out than the profile's half-width, a wrist's hand is this much longer. The trunk's
/// and face's entries are not read (the torso and head grow through BodyDimensions).
using JointWidening = std::array<double, kJointCount>;

/// Fills `out` (which must have the human layout) from a repaired frame, in the frame's
/// coordinates; `widening`, when given, grows each limb joint (the predicted pose's uncertainty,
/// prediction/uncertainty_margin.hpp). Always finite for finite input, including degenerate poses
/// (collinear torso points, a straight limb whose bisector vanishes, a joint repaired onto its
/// parent). Allocation-free.
CurveStatus build_human_curves(const SkeletonFrame& frame, const BodyProfile& profile, CurveSet& out,
                               HumanCurveFrames* frames = nullptr, const JointWidening* widening = nullptr) noexcept;

/// 1-based paper index (BP1–BP27) of the primary curve point for an inner/outer side of a joint,
/// e.g. the right armpit is BP1; for tests and reports.
inline constexpr std::uint32_t kBP7RightNeck = 7;
inline constexpr std::uint32_t kBP8HeadRight = 8;
inline constexpr std::uint32_t kBP9HeadLeft = 9;
inline constexpr std::uint32_t kBP10LeftNeck = 10;
inline constexpr std::uint32_t kBP22Crotch = 22;

}  // namespace sweepwatch
