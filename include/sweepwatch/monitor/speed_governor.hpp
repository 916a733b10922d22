#pragma once
/// \file
/// The hysteresis between what each cycle asks for and what the robot is told (docs/DESIGN.md
/// 6.6): the commanded speed scale falls at once to any lower demand, rises by at most
/// `speed_ramp_up_per_s` per second, and leaves 0 (stop) only after `resume_after_s` without a
/// hazard (a predicted contact, or anything else that asked for a stop). Fixed size, noexcept.

#include <limits>

#include "sweepwatch/monitor/reaction.hpp"

namespace sweepwatch {

class SpeedGovernor {
 public:
  explicit SpeedGovernor(const ReactionSettings& settings) noexcept;

  /// One cycle at time t (increasing): `demand` in [0, 1] (0: stop), `hazard` whether the cycle
  /// saw a predicted contact or asked for a stop. Returns the commanded scale in [0, 1].
  double update(double t, double demand, bool hazard) noexcept;

  [[nodiscard]] double commanded() const noexcept { return commanded_; }
  /// The highest commands update() can return at t or later (a robot that obeys them can be told
  /// no more; the closed loop's reach, docs/DESIGN.md 6.6): 0 until a held stop may end, otherwise
  /// the present command plus the ramp since the last update, rising at the ramp after.
  [[nodiscard]] CommandCeiling ceiling(double t) const noexcept;
  /// Whether the last update held a stop although its demand was higher (resume_after_s).
  [[nodiscard]] bool holding_stop() const noexcept { return holding_; }
  /// Whether that hold is the last stop demand's own: less than resume_after_s since the last
  /// update whose demand was a stop, so that stop alone keeps the robot stopped (the hazards since
  /// may only have held it longer). False once only later hazards, which asked for no stop, hold it.
  [[nodiscard]] bool holding_last_stop() const noexcept { return holding_ && last_t_ - last_stop_t_ < resume_after_s_; }
  /// Whether the last update limited a rise (speed_ramp_up_per_s).
  [[nodiscard]] bool ramping() const noexcept { return ramping_; }

 private:
  double resume_after_s_;
  double ramp_per_s_;
  double commanded_ = 0.0;  // the robot starts stopped: nothing has been seen yet
  double last_t_ = -std::numeric_limits<double>::infinity();
  double last_hazard_t_ = -std::numeric_limits<double>::infinity();
  double last_stop_t_ = -std::numeric_limits<double>::infinity();  // the last update demanding 0
  bool holding_ = false;
  bool ramping_ = false;
};

}  // namespace sweepwatch
