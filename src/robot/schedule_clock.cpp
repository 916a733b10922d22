#include "sweepwatch/robot/schedule_clock.hpp"

#include <algorithm>
#include <cmath>

namespace sweepwatch {

ScheduleClock::ScheduleClock(const ScheduleClockLimits& limits, double t, double schedule_time, double speed_scale) noexcept
    : limits_(limits), t_(t), tau_(schedule_time), k_(std::clamp(speed_scale, 0.0, 1.0)) {}

void ScheduleClock::advance_to(double t, double commanded) noexcept {
  const double dt = t - t_;
  if (!(dt > 0.0)) return;
  const double c = std::clamp(commanded, 0.0, 1.0);
  // The scale moves toward c at rate ∓a for `ramp` seconds, then holds c.
  const double a = c < k_ ? -limits_.deceleration_per_s : limits_.ramp_up_per_s;
  const double ramp = std::min(dt, std::abs(c - k_) / std::abs(a));
  tau_ += k_ * ramp + 0.5 * a * ramp * ramp;
  k_ = ramp < dt ? c : std::clamp(k_ + a * ramp, 0.0, 1.0);
  tau_ += k_ * (dt - ramp);
  t_ = t;
}

void ScheduleTimeline::record(const ScheduleClock& clock, double commanded) {
  samples_.push_back({clock.time(), clock.schedule_time(), clock.speed_scale(), commanded});
}

double ScheduleTimeline::schedule_time_at(double t) const noexcept {
  if (t <= samples_.front().t) return samples_.front().schedule_time;
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t, [](double x, const ScheduleClockSample& s) { return x < s.t; });
  const ScheduleClockSample& s = *(after - 1);
  ScheduleClock clock(limits_, s.t, s.schedule_time, s.speed_scale);
  clock.advance_to(t, s.commanded);
  return clock.schedule_time();
}

double ScheduleTimeline::productivity(double t_end) const noexcept {
  if (samples_.empty() || !(t_end > samples_.front().t)) return 1.0;
  return (schedule_time_at(t_end) - samples_.front().schedule_time) / (t_end - samples_.front().t);
}

ScheduleReach::ScheduleReach(const ScheduleClockLimits& limits, double t0, double schedule_time0, double k_slowest,
                             double k_fastest) noexcept
    : ScheduleReach(limits, t0, schedule_time0, k_slowest, k_fastest, CommandCeiling{t0, 1.0}) {}

ScheduleReach::ScheduleReach(const ScheduleClockLimits& limits, double t0, double schedule_time0, double k_slowest,
                             double k_fastest, const CommandCeiling& ceiling) noexcept
    : d_(limits.deceleration_per_s),
      r_(limits.ramp_up_per_s),
      t0_(t0),
      tau0_(schedule_time0),
      k_slow_(std::clamp(k_slowest, 0.0, 1.0)),
      k_fast_(std::clamp(k_fastest, 0.0, 1.0)) {
  stop_after_s_ = k_slow_ / d_;
  stop_tau_ = tau0_ + 0.5 * k_slow_ * k_slow_ / d_;
  // The fastest robot is the one told the ceiling (a robot's scale is monotone in its commands):
  // 0 while held (it decelerates toward rest), then the line L(t) = scale + r·(t − time), which
  // never binds before the ceiling's time (the command in force is below scale). Faster than L
  // where the hold ends (or now), it decelerates on until the two meet, (k − L(t0)) / (d + r)
  // after t0, and rises with L from there; otherwise it rises at r from the hold's end.
  const double line_t0 = ceiling.scale + r_ * (t0_ - std::min(t0_, ceiling.time_s));
  const double hold = std::max(0.0, ceiling.held_until_s - t0_);
  const double k_at_hold_end = std::max(0.0, k_fast_ - d_ * hold);
  if (k_at_hold_end > line_t0 + r_ * hold) {
    fall_end_s_ = rise_from_s_ = (k_fast_ - line_t0) / (d_ + r_);
    k_low_ = k_fast_ - d_ * fall_end_s_;
  } else {
    fall_end_s_ = std::min(hold, k_fast_ / d_);
    rise_from_s_ = hold;
    k_low_ = k_at_hold_end;
  }
  fall_tau_ = fall_end_s_ > 0.0 ? tau0_ + k_fast_ * fall_end_s_ - 0.5 * d_ * fall_end_s_ * fall_end_s_ : tau0_;
  rise_tau_ = rise_from_s_ > fall_end_s_ ? fall_tau_ + k_low_ * (rise_from_s_ - fall_end_s_) : fall_tau_;
  const double s1 = (1.0 - k_low_) / r_;
  full_after_s_ = rise_from_s_ + s1;
  full_tau_ = rise_tau_ + k_low_ * s1 + 0.5 * r_ * s1 * s1;
}

// τ_min(t0 + s) = τ0 + k·s − d·s²/2 for s ≤ k/d, then τ0 + k²/(2d); before t0, τ0 + s.
double ScheduleReach::earliest(double t) const noexcept {
  const double s = t - t0_;
  if (s <= 0.0) return tau0_ + s;
  if (s >= stop_after_s_) return stop_tau_;
  return tau0_ + k_slow_ * s - 0.5 * d_ * s * s;
}

// τ_max(t0 + s): falling at d to fall_end, holding k_low to rise_from, then k_low·u + r·u²/2 until
// scale 1 and the plan's pace after; before t0, τ0.
double ScheduleReach::latest(double t) const noexcept {
  const double s = t - t0_;
  if (s <= 0.0) return tau0_;
  if (s <= fall_end_s_) return tau0_ + k_fast_ * s - 0.5 * d_ * s * s;
  if (s <= rise_from_s_) return fall_tau_ + k_low_ * (s - fall_end_s_);
  if (s >= full_after_s_) return full_tau_ + (s - full_after_s_);
  const double u = s - rise_from_s_;
  return rise_tau_ + k_low_ * u + 0.5 * r_ * u * u;
}

double ScheduleReach::first_time_reaching(double tau) const noexcept {
  const double x = tau - tau0_;
  if (x <= 0.0) return t0_;
  // d/2·s² − k·s + x = 0 while it falls, the smaller root written without cancellation.
  if (tau <= fall_tau_) return t0_ + 2.0 * x / (k_fast_ + std::sqrt(std::max(0.0, k_fast_ * k_fast_ - 2.0 * d_ * x)));
  if (tau <= rise_tau_) return t0_ + fall_end_s_ + (tau - fall_tau_) / k_low_;  // rise_tau_ > fall_tau_: k_low_ > 0
  if (tau >= full_tau_) return t0_ + full_after_s_ + (tau - full_tau_);
  // r/2·u² + k_low·u − y = 0, the positive root written without cancellation.
  const double y = tau - rise_tau_;
  return t0_ + rise_from_s_ + 2.0 * y / (k_low_ + std::sqrt(k_low_ * k_low_ + 2.0 * r_ * y));
}

double ScheduleReach::first_time_earliest_reaches(double tau) const noexcept {
  const double x = tau - tau0_;
  if (x <= 0.0) return t0_ + x;
  if (tau >= stop_tau_) return t0_ + stop_after_s_;
  // d/2·s² − k·s + x = 0, the smaller root: s = 2x / (k + sqrt(k² − 2dx)).
  return t0_ + 2.0 * x / (k_slow_ + std::sqrt(std::max(0.0, k_slow_ * k_slow_ - 2.0 * d_ * x)));
}

}  // namespace sweepwatch
