#pragma once
/// \file
/// Follows a measured robot along its task schedule (issue 14, "The robot's clock and place"):
/// from each joint state (monitor time t, measured q and q̇) where the robot is on its schedule,
/// τ (the nearest planned configuration within a search window around the expected time,
/// nearest_on_schedule), and at what scale it advances there, k (q̇ against the plan's rate at
/// τ) — the RobotState the closed loop's check needs (monitor.hpp, MonitorSettings::closed_loop;
/// docs/DESIGN.md, "The live path"). Joints farther than a tolerance from every planned
/// configuration in the window: off schedule. Allocation-free.

#include <cstdint>

#include "sweepwatch/core/value_range.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/robot/schedule_position.hpp"

namespace sweepwatch {

inline constexpr ValueRange kScheduleWindowRange{0.0, 10.0, "s", true};
inline constexpr ValueRange kScheduleToleranceRange{0.0, 0.5, "rad", true};
inline constexpr ValueRange kVelocityNoiseRange{0.0, 1.0, "rad/s", false};

struct ScheduleTrackerSettings {
  /// Half-width of the search around the expected schedule time, s. It must exceed how far the
  /// robot can get from the expected time between two states (the expected time advances at the
  /// last scale; 0.5 s is 60 states of a 125 Hz controller) and stay below the time after which
  /// the plan comes back to the same configuration (a cyclic task would be found a cycle off).
  double window_s = 0.5;
  /// Max-joint distance (rad) from the nearest planned configuration beyond which the robot is off
  /// its schedule. 0.015 rad on every joint moves no point of the bundled cells' UR5 by more than
  /// 3.8 cm off its plan (tolerance_reach.hpp's proven bound), inside their 5 cm margin
  /// (docs/DESIGN.md, "The robot's clock and place").
  double tolerance_rad = 0.015;
  /// Sampling step of the search (then refined and projected onto the path, nearest_on_schedule).
  double step_s = 0.004;
  /// Bound on each joint's measured-velocity error (noise, filtering lag), rad/s. An assumption:
  /// a controller's reported joint velocity (a UR's `actual_qd` over RTDE, a ROS 2 driver's
  /// JointState.velocity) is a filtered encoder derivative, far steadier than this; measure it on
  /// the cell and set it. The error e of q̇ moves k = q̇·v/|v|² by at most |e|/|v| ≤ √6·n/|v|.
  double velocity_noise_radps = 0.01;
};

enum class ScheduleFix : std::uint8_t {
  OnSchedule,   ///< the state's schedule time and scale are found
  OffSchedule,  ///< farther than the tolerance from every planned configuration in the window,
                ///< or moving along it faster than its plan or backwards (k beyond [0, 1] ± spread)
};

class ScheduleTracker {
 public:
  /// `schedule` must outlive the tracker; schedule times are searched in [0, schedule_end_s].
  ScheduleTracker(const TaskSchedule& schedule, double schedule_end_s, const ScheduleTrackerSettings& settings) noexcept;

  /// The measured robot at monitor time t. The expected schedule time: t for the first state
  /// (a cell whose clock starts at the first state: 0), else the last found τ advanced at its k
  /// (at 1 when k was unknown) to t. On schedule: `state` = {t, q, q̇, τ, k}, k = q̇·v/|v|² clamped
  /// to [0, 1] with v the plan's rate at τ, known to ±√6·velocity_noise/|v| (speed_scale_spread),
  /// unknown (speed_scale_known false, speed_scale 1) where the plan does not move. Off schedule
  /// (too far, or k beyond [−spread, 1 + spread]): `state` untouched, the last fix kept.
  [[nodiscard]] ScheduleFix locate(double t, const JointVector& q, const JointVector& qdot, RobotState& state) noexcept;

  /// The last search's answer (time and distance), on or off schedule.
  [[nodiscard]] const ScheduleMatch& last_match() const noexcept { return match_; }
  [[nodiscard]] const ScheduleTrackerSettings& settings() const noexcept { return settings_; }

 private:
  [[nodiscard]] double expected(double t) const noexcept;

  const TaskSchedule& schedule_;
  double end_s_;
  ScheduleTrackerSettings settings_;
  ScheduleMatch match_{};
  bool have_fix_ = false;
  RobotState fix_{};
};

}  // namespace sweepwatch
