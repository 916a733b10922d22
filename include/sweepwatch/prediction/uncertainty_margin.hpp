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
/// grows by the largest m_j of its joints: the half-widths of arms, hands, legs and feet, the hand's
/// length, the torso's and head's depths and the neck and head points, each by its part's margin.

#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sweepwatch/prediction/prediction_settings.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// Extra radius per body part, m.
struct PartMargins {
  double arm = 0.0;    ///< shoulders, elbows
  double hand = 0.0;   ///< wrists
  double leg = 0.0;    ///< hips, knees
  double foot = 0.0;   ///< ankles
  double torso = 0.0;  ///< neck, hips
  double head = 0.0;   ///< nose, eyes, ears
};

/// The margins of the law above: `present` is the pose at the cycle's time, `to` the pose the sweep
/// runs to (every joint present), `predicted` the estimator's prediction (its variances, and which
/// joints it has). Allocation-free.
[[nodiscard]] PartMargins uncertainty_margins(const SkeletonFrame& present, const SkeletonFrame& to, const PoseEstimate& predicted,
                                              const PredictionSettings& settings) noexcept;

/// `base` with every part grown by its margin (the boundary points of §3.3 placed that much farther
/// out). Allocation-free.
[[nodiscard]] BodyDimensions grown_dimensions(const BodyDimensions& base, const PartMargins& margins) noexcept;

}  // namespace sweepwatch
