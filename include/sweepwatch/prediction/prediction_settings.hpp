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
};

struct PredictionSettings {
  PredictionMode mode = PredictionMode::Paper;
  double shift_s = 0.5;  ///< Paper / ConstantVelocity: how far ahead the prediction reaches
  /// ConstantVelocity: displacements are capped at this speed × shift_s (ISO 13855's approach
  /// speed of the body, 1.6 m/s).
  double max_speed_mps = 1.6;
  double limb_horizon_s = 0.2;            ///< ConstantVelocity: how long a limb keeps its own velocity
  double velocity_time_constant_s = 0.1;  ///< ConstantVelocity: smoothing of the velocity estimate
};

const char* to_string(PredictionMode m) noexcept;
/// "paper", "none" or "constant-velocity"; false when the name is unknown.
[[nodiscard]] bool prediction_mode_from_name(std::string_view name, PredictionMode& mode) noexcept;

}  // namespace sweepwatch
