#pragma once
/// \file
/// Where a measured robot is on its task schedule (issue 14, "The robot's clock and place"): the
/// schedule time, within a search window around the expected one, whose planned configuration is
/// nearest to the measured joints, and how near it is. `ScheduleTracker` (schedule_tracker.hpp)
/// follows a live cell's robot with it. Allocation-free.

#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {

struct ScheduleMatch {
  double time_s = 0.0;        ///< the schedule time found
  double distance_rad = 0.0;  ///< max over the joints of |measured − planned| there
};

/// The planned configuration nearest to `q` (max-joint distance) over schedule times in
/// [expected_s − window_s, expected_s + window_s]: sampled every `step_s`, refined around the
/// best sample to step_s / 16, then projected onto the trajectory's linear piece there (exact for
/// joints that lie on the path). Of equally near times (a hold) the one nearest expected_s.
/// `window_s` ≥ 0 and `step_s` > 0 (else the expected time alone); at most 100,001 samples.
/// Callers compare distance_rad with a tolerance ("robot off schedule").
[[nodiscard]] ScheduleMatch nearest_on_schedule(const TaskSchedule& schedule, const JointVector& q, double expected_s, double window_s,
                                                double step_s) noexcept;

}  // namespace sweepwatch
