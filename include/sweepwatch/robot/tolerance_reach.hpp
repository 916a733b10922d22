#pragma once
/// \file
/// How far a robot accepted on its schedule may stand from its plan (issue 14, "The robot's clock
/// and place"): the schedule tracker accepts measured joints within `tolerance_rad` of a planned
/// configuration on every joint (max-joint distance), and the live robot sweep is the plan's, so
/// only the margin covers the difference. This is a proven upper bound of that difference, for the
/// refusal of a cell whose tolerance the margin does not cover (docs/DESIGN.md, "The robot's clock
/// and place").

#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {

/// An upper bound of the displacement of any point of the links' centre lines (the capsules follow
/// them rigidly, so a capsule moves no farther) between a planned configuration q of the schedule
/// and any configuration within `tolerance_rad` of it on every joint.
///
/// Apply the joint offsets δ one at a time, base first. Joint k's step turns everything beyond it
/// about its axis by δ_k, moving a point p by the chord 2·r·sin(|δ_k|/2) ≤ |δ_k|·r, with r the
/// point's distance from the axis. That distance depends only on the joints after k, still at the
/// plan, so over the whole offset
///     |p' − p| ≤ tolerance · Σ_{k ≤ link(p)} dist_q(axis_k, p).
/// The bound is convex in p, so the vertices of each link's path suffice. Between two trajectory
/// samples the plan moves linearly, within ε = half the largest joint step of the nearer sample;
/// the same argument bounds how much a distance can grow over that ε:
///     dist_{q+e}(axis_k, p) ≤ dist_q(axis_k, p) + ε · Σ_{k < m ≤ link(p)} dist_q(axis_m, p),
/// which is added, so every configuration of the plan is covered, not only its samples.
/// Requires tolerance_rad ≥ 0; an empty schedule gives 0.
[[nodiscard]] double tolerance_displacement_bound_m(const RobotModel& robot, const TaskSchedule& schedule, double tolerance_rad);

}  // namespace sweepwatch
