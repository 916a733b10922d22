#include "sweepwatch/monitor/speed_governor.hpp"

#include <algorithm>
#include <cmath>

namespace sweepwatch {

SpeedGovernor::SpeedGovernor(const ReactionSettings& settings) noexcept
    : resume_after_s_(settings.resume_after_s), ramp_per_s_(settings.speed_ramp_up_per_s) {}

double SpeedGovernor::update(double t, double demand, bool hazard) noexcept {
  if (!(demand >= 0.0)) demand = 0.0;  // NaN and negatives ask for a stop
  demand = std::min(demand, 1.0);
  if (std::isfinite(last_t_)) t = std::max(t, last_t_);  // a dropped frame's stale time moves no clock back
  if (hazard || demand == 0.0) last_hazard_t_ = t;
  if (demand == 0.0) last_stop_t_ = t;
  const double dt = std::isfinite(last_t_) ? std::max(0.0, t - last_t_) : 0.0;
  last_t_ = t;
  holding_ = false;
  ramping_ = false;
  if (demand <= commanded_) {
    commanded_ = demand;
    return commanded_;
  }
  if (commanded_ == 0.0 && t - last_hazard_t_ < resume_after_s_) {
    holding_ = true;
    return commanded_;
  }
  const double limit = commanded_ + ramp_per_s_ * dt;
  ramping_ = demand > limit;
  commanded_ = std::min(demand, limit);
  return commanded_;
}

// Every update rises by at most ramp × (its time − the last update's), so from t on the commands
// stay under commanded + ramp·(t − last_t) + ramp·(t' − t); a stop is held (0) while an update
// finds commanded == 0 within resume_after_s of the last hazard, and a later hazard only holds longer.
CommandCeiling SpeedGovernor::ceiling(double t) const noexcept {
  CommandCeiling c;
  if (std::isfinite(last_t_)) t = std::max(t, last_t_);
  c.time_s = t;
  c.scale = std::min(1.0, commanded_ + ramp_per_s_ * (std::isfinite(last_t_) ? t - last_t_ : 0.0));
  if (commanded_ == 0.0) c.held_until_s = last_hazard_t_ + resume_after_s_;
  return c;
}

}  // namespace sweepwatch
