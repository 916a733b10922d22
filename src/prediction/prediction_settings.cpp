#include "sweepwatch/prediction/prediction_settings.hpp"

namespace sweepwatch {

const char* to_string(PredictionMode m) noexcept {
  switch (m) {
    case PredictionMode::Paper: return "paper";
    case PredictionMode::None: return "none";
    case PredictionMode::ConstantVelocity: return "constant-velocity";
    case PredictionMode::Estimator: return "estimator";
  }
  return "unknown";
}

bool prediction_mode_from_name(std::string_view name, PredictionMode& mode) noexcept {
  for (PredictionMode m : {PredictionMode::Paper, PredictionMode::None, PredictionMode::ConstantVelocity, PredictionMode::Estimator}) {
    if (name == to_string(m)) {
      mode = m;
      return true;
    }
  }
  return false;
}

}  // namespace sweepwatch
