#pragma once
/// \file
/// The robot's schedule clock in the closed loop (docs/DESIGN.md 6.6, "Closed loop"): a robot that
/// follows the monitor's speed scale k advances along its planned schedule at dτ/dt = k, so its
/// schedule time τ(t) lags the wall clock t. The scale the robot actually runs at falls toward a
/// lower command at a constant `deceleration_per_s` (the stopping profile's: full speed to rest in
/// its stopping time) and rises toward a higher one at `ramp_up_per_s` (the governor's), never
/// above 1. This file simulates that clock (`ScheduleClock`), records it (`ScheduleTimeline`) and
/// bounds it (`ScheduleReach`: every schedule time the robot can reach from its present state,
/// whatever it is told). All noexcept and allocation-free except the timeline's recording.

#include <limits>
#include <vector>

namespace sweepwatch {

/// How fast the robot's actual speed scale may change (both > 0, scale per second).
struct ScheduleClockLimits {
  double deceleration_per_s = 1.0;  ///< d: a stop from scale k takes k / d
  double ramp_up_per_s = 1.0;       ///< r: the scale rises at most this fast
};

/// The schedule clock of a robot that follows a commanded scale: state (t, τ, k).
class ScheduleClock {
 public:
  ScheduleClock(const ScheduleClockLimits& limits, double t, double schedule_time, double speed_scale) noexcept;

  /// Advances to wall time `t` (≥ time(); an earlier t changes nothing) with `commanded` (clamped
  /// to [0, 1]) held meanwhile: k moves toward it at −d or +r and then stays; τ integrates k
  /// exactly (piecewise linear k, piecewise quadratic τ).
  void advance_to(double t, double commanded) noexcept;

  [[nodiscard]] double time() const noexcept { return t_; }
  [[nodiscard]] double schedule_time() const noexcept { return tau_; }
  [[nodiscard]] double speed_scale() const noexcept { return k_; }
  [[nodiscard]] const ScheduleClockLimits& limits() const noexcept { return limits_; }

 private:
  ScheduleClockLimits limits_;
  double t_;
  double tau_;
  double k_;
};

/// The clock recorded at each command: from sample i on, `commanded` holds until sample i + 1.
struct ScheduleClockSample {
  double t = 0.0;
  double schedule_time = 0.0;
  double speed_scale = 0.0;
  double commanded = 0.0;
};

/// The actual robot's schedule time over a run, exactly as ScheduleClock ran it.
class ScheduleTimeline {
 public:
  explicit ScheduleTimeline(const ScheduleClockLimits& limits = {}) noexcept : limits_(limits) {}

  /// Appends the clock's state and the command it is given from now on (times increasing).
  void record(const ScheduleClock& clock, double commanded);

  [[nodiscard]] bool empty() const noexcept { return samples_.empty(); }
  [[nodiscard]] const std::vector<ScheduleClockSample>& samples() const noexcept { return samples_; }
  /// τ at wall time t: the first sample's τ before it, else the clock replayed from the last
  /// sample at or before t. Requires !empty().
  [[nodiscard]] double schedule_time_at(double t) const noexcept;
  /// Planned schedule seconds completed per wall second over [first sample, t_end] (1 when that
  /// span is empty).
  [[nodiscard]] double productivity(double t_end) const noexcept;
 private:
  ScheduleClockLimits limits_;
  std::vector<ScheduleClockSample> samples_;
};

/// The highest commands a robot that obeys its monitor can still be given (the speed governor's
/// promise, monitor/speed_governor.hpp; docs/DESIGN.md 6.6, "What the robot can be told"): none
/// above 0 before `held_until_s` (a stop the governor holds); otherwise at most `scale` at
/// `time_s`, and from then on at most `scale` + ramp_up_per_s × the time since.
struct CommandCeiling {
  double time_s = 0.0;
  double scale = 1.0;
  double held_until_s = -std::numeric_limits<double>::infinity();
};

/// Every schedule time the robot can reach from (t0, τ0, k) at wall time t: from τ_min(t) (it
/// decelerates at d from k_slowest and stays at rest) to τ_max(t). Whatever it is told, τ_max
/// speeds up at r from k_fastest to 1 and stays there. A robot that obeys its monitor can be told
/// no more than the governor's CommandCeiling: its fastest scale then falls at d from k_fastest
/// while above the ceiling (or the hold), and rises at r from where it meets it (from the hold's
/// end). Normally k_slowest = k_fastest = k, the present scale; a robot whose scale is not known
/// takes [0, 1]. Before t0, τ(t) ∈ [τ0 − (t0 − t), τ0] (the robot never ran faster than its
/// plan). docs/DESIGN.md 6.6 gives the equations.
class ScheduleReach {
 public:
  ScheduleReach(const ScheduleClockLimits& limits, double t0, double schedule_time0, double k_slowest, double k_fastest) noexcept;
  /// A robot that obeys its monitor, whose next commands are at most `ceiling`.
  ScheduleReach(const ScheduleClockLimits& limits, double t0, double schedule_time0, double k_slowest, double k_fastest,
                const CommandCeiling& ceiling) noexcept;

  /// τ_min(t).
  [[nodiscard]] double earliest(double t) const noexcept;
  /// τ_max(t).
  [[nodiscard]] double latest(double t) const noexcept;
  /// The first wall time at which the robot can have reached schedule time τ: τ_max⁻¹(τ), at most
  /// t0 for τ ≤ τ0 (then it is already there or past it).
  [[nodiscard]] double first_time_reaching(double schedule_time) const noexcept;
  /// The first wall time t with τ_min(t) ≥ τ: the smallest preimage under τ_min, so never later
  /// than any t it maps to (after the slowest robot came to rest, t0 + k_slowest / d).
  [[nodiscard]] double first_time_earliest_reaches(double schedule_time) const noexcept;
  /// [a, b] on the wall clock → [τ_min(a), τ_max(b)], every schedule time the robot can be at
  /// while a person is there.
  void to_schedule_time(double& t_begin, double& t_end) const noexcept {
    t_begin = earliest(t_begin);
    t_end = latest(t_end);
  }

 private:
  double d_, r_, t0_, tau0_, k_slow_, k_fast_;
  double stop_after_s_;   // k_slow / d: when the slowest robot is at rest
  double stop_tau_;       // τ0 + k_slow² / (2d): where it rests
  // The fastest robot: falls at d from k_fast until fall_end_s_ (to k_low_), holds k_low_ until
  // rise_from_s_, rises at r until full_after_s_, then keeps scale 1 (times after t0).
  double fall_end_s_ = 0.0;
  double rise_from_s_ = 0.0;
  double k_low_;
  double fall_tau_;       // τ_max at fall_end_s_
  double rise_tau_;       // τ_max at rise_from_s_
  double full_after_s_;
  double full_tau_;       // τ_max at full_after_s_
};

}  // namespace sweepwatch
