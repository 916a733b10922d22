#include "sweepwatch/monitor/setting_ranges.hpp"

#include <initializer_list>

#include "sweepwatch/core/number_format.hpp"

namespace sweepwatch {

std::string monitor_settings_problem(const MonitorSettings& s) {
  struct Bounded {
    const char* field;
    double value;
    ValueRange range;
  };
  const std::initializer_list<Bounded> settings = {
      {"monitor.grid", s.grid_spacing_m, kGridSpacingRange},
      {"monitor.stale_timeout", s.stale_timeout_s, kStaleTimeoutRange},
      {"monitor.reaction.camera_period", s.reaction.camera_period_s, kReactionCameraPeriodRange},
      {"monitor.reaction.cycle", s.reaction.cycle_s, kReactionCycleRange},
      {"monitor.reaction.intrusion", s.reaction.intrusion_m, kIntrusionRange},
      {"monitor.reaction.human_speed", s.reaction.human_speed_mps, kHumanSpeedRange},
      {"monitor.reaction.resume_after", s.reaction.resume_after_s, kResumeAfterRange},
      {"monitor.reaction.speed_ramp_up", s.reaction.speed_ramp_up_per_s, kSpeedRampUpRange},
      {"robot.stopping.time", s.reaction.stopping.stopping_time_s, kStoppingTimeRange},
      {"robot.stopping.distance", s.reaction.stopping.stopping_distance_m, kStoppingDistanceRange},
      {"robot.stopping.reference_speed", s.reaction.stopping.reference_speed_mps, kStoppingReferenceSpeedRange},
      {"monitor.safety_margin", s.collision.safety_margin_m, kSafetyMarginRange},
      {"monitor.time_tolerance", s.collision.time_tolerance_s, kTimeToleranceRange},
      {"monitor.prediction_shift", s.prediction.shift_s, kPredictionShiftRange},
      {"monitor.max_prediction_speed", s.prediction.max_speed_mps, kMaxPredictionSpeedRange},
      {"monitor.limb_horizon", s.prediction.limb_horizon_s, kLimbHorizonRange},
      {"monitor.velocity_time_constant", s.prediction.velocity_time_constant_s, kVelocityTimeConstantRange},
      {"monitor.uncertainty_sigmas", s.prediction.uncertainty_sigmas, kUncertaintySigmasRange},
      {"monitor.max_uncertainty_margin", s.prediction.max_uncertainty_margin_m, kMaxUncertaintyMarginRange},
      {"monitor.carry_hidden", s.carry.hidden_s, kCarryHiddenRange},
      {"monitor.carry_near_robot", s.carry.near_robot_m, kCarryNearRobotRange},
  };
  for (const Bounded& b : settings) {
    if (b.range.contains(b.value)) continue;
    return std::string(b.field) + ": " + b.range.describe() + " (got " + format_shortest(b.value) + ")";
  }
  return {};
}

}  // namespace sweepwatch
