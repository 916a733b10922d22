#pragma once
/// \file
/// How the monitor obtains the future it sweeps to (§3, §4 of the reference paper, and beyond it:
/// docs/DESIGN.md, "Prediction").

#include <cstdint>
#include <string_view>

namespace sweepwatch {

/// Where the pose the human sweep runs to comes from.
enum class PredictionMode : std::uint8_t {
  /// The paper's emulation: the previous accepted frame is the present (at the newest frame's
  /// time t), the newest frame is the prediction, at t + shift_s.
  Paper = 0,
  /// No prediction: the sweep between the last two accepted frames at their own times.
  None,
  /// Beyond the paper: ConstantVelocityPredictor (prediction/constant_velocity_predictor.hpp).
  /// The sweep runs from the newest frame at its time t to the predicted pose at t + shift_s.
  ConstantVelocity,
  /// Beyond the paper (issue 13): the JointEstimator (prediction/joint_estimator.hpp) fuses every
  /// accepted camera frame; once per cycle its estimate is the present pose and its prediction the
  /// pose at t + shift_s, the prediction's uncertainty growing the predicted pose's envelope
  /// (prediction/uncertainty_margin.hpp, docs/DESIGN.md 6.9).
  Estimator,
};

struct PredictionSettings {
  PredictionMode mode = PredictionMode::Paper;
  double shift_s = 0.5;  ///< Paper / ConstantVelocity: how far ahead the prediction reaches
  /// ConstantVelocity: displacements are capped at this speed × shift_s (ISO 13855's approach
  /// speed of the body, 1.6 m/s).
  double max_speed_mps = 1.6;
  double limb_horizon_s = 0.2;            ///< ConstantVelocity: how long a limb keeps its own velocity
  double velocity_time_constant_s = 0.1;  ///< ConstantVelocity: smoothing of the velocity estimate
  /// Estimator: the predicted pose's parts grow by this many standard deviations of the predicted
  /// position (uncertainty_margin.hpp) ...
  double uncertainty_sigmas = 2.0;
  /// ... by at most this much (m); 0 turns the margin off. 0.10: below it the margin follows σ
  /// (docs/DESIGN.md 6.9 measures 0, 0.02, 0.05 and 0.10 in the dither test).
  double max_uncertainty_margin_m = 0.10;
};

const char* to_string(PredictionMode m) noexcept;
/// "paper", "none", "constant-velocity" or "estimator"; false when the name is unknown.
[[nodiscard]] bool prediction_mode_from_name(std::string_view name, PredictionMode& mode) noexcept;

}  // namespace sweepwatch
