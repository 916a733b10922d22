#pragma once
/// \file
/// The robot at one instant as the monitor sees it: joint angles and joint velocities, measured
/// by the controller in a live cell or read off the planned schedule in a replay, and what the
/// reaction needs from them: how fast the links' fastest point moves.

#include <Eigen/Core>

#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {

struct RobotState {
  double time_s = 0.0;                      ///< on the monitor's clock
  JointVector q = JointVector::Zero();      ///< rad
  JointVector qdot = JointVector::Zero();   ///< rad/s, as it actually moves (speed_scale × the plan's rate)
  /// τ: where on its schedule the robot is (s of the schedule's clock); time_s for a robot on its plan.
  double schedule_time_s = 0.0;
  /// k: the scale it actually advances along its schedule at (dτ/dt), in [0, 1]; 1 on its plan.
  double speed_scale = 1.0;
  /// False for a measured robot whose motion shows nothing of its scale (at rest where its plan
  /// holds still too): the closed loop then takes every scale in [0, 1] (ScheduleReach).
  bool speed_scale_known = true;
  /// A measured robot: how far k may be from speed_scale for what the measurement cannot resolve
  /// (its velocity's noise and lag); the closed loop takes every scale in k ± spread within [0, 1].
  double speed_scale_spread = 0.0;
};

/// The schedule's state at monitor time t: q = joints_at(schedule, t) and its rate of change, the
/// slope of the trajectory piece t lies on (zero in holds and outside every task); τ = t, k = 1.
RobotState planned_robot_state(const TaskSchedule& schedule, double t) noexcept;

/// A robot that follows a speed scale (closed loop, `robot/schedule_clock.hpp`): at monitor time t
/// it is at schedule time τ with scale k: q = joints_at(schedule, τ), q̇ = k × the plan's rate there.
RobotState following_robot_state(const TaskSchedule& schedule, double t, double schedule_time, double speed_scale) noexcept;

/// Speed (m/s) of the fastest point of the links' paths at `state`: the largest |J(q)·q̇| over
/// every path point, by a forward difference over 1 ms of joint motion. Allocation-free.
[[nodiscard]] double fastest_link_point_speed(const RobotModel& model, const RobotState& state) noexcept;

}  // namespace sweepwatch
