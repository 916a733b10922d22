#pragma once
/// \file
/// The prediction's uncertainty as a margin on the predicted pose (issue 13, beyond the paper:
/// docs/DESIGN.md 6.9, "Uncertainty margin"). Per joint j, with σ_j² the per-axis variance of its
/// predicted position (JointEstimator::predict: the prediction filter's covariance propagated over
/// the shift), d_j its predicted displacement over the shift s, k = uncertainty_sigmas, m_max =
/// max_uncertainty_margin_m and v = max_speed_mps (ISO 13855's approach speed, the prediction's cap):
///
///     m_j = min(k·σ_j, m_max, max(0, v·s − |d_j|))
///
/// — no joint's envelope reaches past where an approach at v could bring it. A joint the estimator
/// does not have (carried or repaired) is as unsure as the bound lets it be: k·σ_j = ∞. A body part
/// and side grows by the largest m_j of its joints: the half-widths of each arm, hand, leg and foot
/// and each hand's length by its side's margin, the torso's and head's depths and the neck and head
/// points by theirs.

#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sweepwatch/prediction/prediction_settings.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// Extra radius per body part and side, m: one hand's uncertainty says nothing of the other's
/// (a hidden left wrist grew the approaching right hand by the whole cap: docs/DESIGN.md 6.9).
struct PartMargins {
  double r_arm = 0.0;   ///< right shoulder, elbow
  double l_arm = 0.0;   ///< left shoulder, elbow
  double r_hand = 0.0;  ///< right wrist
  double l_hand = 0.0;  ///< left wrist
  double r_leg = 0.0;   ///< right hip, knee
  double l_leg = 0.0;   ///< left hip, knee
  double r_foot = 0.0;  ///< right ankle
  double l_foot = 0.0;  ///< left ankle
  double torso = 0.0;   ///< neck, hips
  double head = 0.0;    ///< nose, eyes, ears
};

/// The margins of the law above: `present` is the pose at the cycle's time, `to` the pose the sweep
/// runs to (every joint present), `predicted` the estimator's prediction (its variances, and which
/// joints it has). Allocation-free.
[[nodiscard]] PartMargins uncertainty_margins(const SkeletonFrame& present, const SkeletonFrame& to, const PoseEstimate& predicted,
                                              const PredictionSettings& settings) noexcept;

/// The largest per-axis σ of a joint's estimate that the margin can cover, m_max / k (k·σ ≤ m_max);
/// infinite with the margin off (m_max or k 0: nothing grows, so nothing is judged uncovered). The
/// monitor takes a joint less sure than this at the cycle's time not from the estimate but from
/// where it was last seen (the carry): a track restarted from two measurements, its velocity their
/// difference, extrapolated 9–20 cm between them while the cap grew it by 10 (docs/DESIGN.md 6.9).
[[nodiscard]] double largest_covered_sigma(const PredictionSettings& settings) noexcept;

/// `base` with the torso and the head grown by their margins (the torso's and head's depths, the
/// neck and head points of §3.3 placed that much farther out); the limbs grow per side through
/// limb_widening(). Allocation-free.
[[nodiscard]] BodyDimensions grown_dimensions(const BodyDimensions& base, const PartMargins& margins) noexcept;

/// Each limb joint's extra half-width: its side's arm, hand, leg or foot margin (the hand's length
/// grows by it too; build_human_curves()).
[[nodiscard]] JointWidening limb_widening(const PartMargins& margins) noexcept;

}  // namespace sweepwatch
