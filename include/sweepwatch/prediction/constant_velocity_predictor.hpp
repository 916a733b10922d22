#pragma once
/// \file
/// The constant-velocity prediction (beyond the paper, which emulates prediction by a time shift:
/// docs/DESIGN.md, "Prediction"). The body — the mean of neck and hips — continues at its
/// velocity for the whole shift; each limb and head joint moves with the body and continues its
/// own velocity relative to it for at most limb_horizon_s (hands and feet swing and turn; they
/// rarely keep a direction for half a second). Displacements are capped at max_speed_mps · shift.
/// Velocities are the frame-to-frame differences of the accepted frames, smoothed exponentially
/// with time constant velocity_time_constant_s (a tracker's 1–2 cm noise over 37 ms is ~0.5 m/s
/// of false velocity): v ← α·raw + (1 − α)·v, α = 1 − exp(−Δt / τ). A joint repaired in either
/// frame has no velocity of its own: it moves with the body.

#include <array>

#include <Eigen/Core>

#include "sweepwatch/prediction/prediction_settings.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// State of the prediction: the previous accepted frame and the smoothed joint velocities. Fixed
/// size; predict() allocates nothing and throws nothing.
class ConstantVelocityPredictor {
 public:
  /// Throws std::invalid_argument for a shift, speed, horizon or time constant that is not > 0.
  explicit ConstantVelocityPredictor(const PredictionSettings& settings);

  /// Takes the accepted, repaired frame `now` at time t: updates the velocities from the
  /// previous frame (when t is after it) and writes the pose predicted shift_s ahead into
  /// `predicted`. Without a previous frame the pose is held (zero velocity).
  void predict(const SkeletonFrame& now, double t, SkeletonFrame& predicted) noexcept;
  /// Forgets the previous frame and the velocities.
  void reset() noexcept;

  /// The smoothed velocity of joint j (m/s) after the last predict(); zero before any.
  [[nodiscard]] const Eigen::Vector3d& velocity(Joint j) const noexcept { return velocity_[index(j)]; }
  [[nodiscard]] const PredictionSettings& settings() const noexcept { return settings_; }

 private:
  PredictionSettings settings_;
  SkeletonFrame previous_{};
  double previous_time_ = 0.0;
  bool have_previous_ = false;
  bool have_velocity_ = false;
  std::array<Eigen::Vector3d, kJointCount> velocity_{};
};

}  // namespace sweepwatch
