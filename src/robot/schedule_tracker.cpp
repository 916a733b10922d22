#include "sweepwatch/robot/schedule_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace sweepwatch {
namespace {

// Below this plan rate (rad/s, the fastest joint) the measured motion shows nothing of the scale.
constexpr double kStillPlan_radps = 1e-6;

}  // namespace

ScheduleTracker::ScheduleTracker(const TaskSchedule& schedule, double schedule_end_s, const ScheduleTrackerSettings& settings) noexcept
    : schedule_(schedule), end_s_(schedule_end_s), settings_(settings) {}

double ScheduleTracker::expected(double t) const noexcept {
  if (!have_fix_) return std::clamp(t, 0.0, end_s_);
  const double k = fix_.speed_scale_known ? fix_.speed_scale : 1.0;
  return std::clamp(fix_.schedule_time_s + k * std::max(0.0, t - fix_.time_s), 0.0, end_s_);
}

ScheduleFix ScheduleTracker::locate(double t, const JointVector& q, const JointVector& qdot, RobotState& state) noexcept {
  const double e = expected(t);
  // The window inside the schedule: centred where it can be, shortened at the ends.
  const double begin = std::max(0.0, e - settings_.window_s);
  const double end = std::min(end_s_, e + settings_.window_s);
  const double centre = 0.5 * (begin + end);
  match_ = nearest_on_schedule(schedule_, q, centre, 0.5 * (end - begin), settings_.step_s);
  // The centre is only the window's: of equally near times (a hold) the expected one.
  if (const double at_expected = (joints_at(schedule_, e) - q).cwiseAbs().maxCoeff(); at_expected <= match_.distance_rad)
    match_ = {e, at_expected};
  if (!(match_.distance_rad <= settings_.tolerance_rad)) return ScheduleFix::OffSchedule;
  const JointVector v = planned_robot_state(schedule_, match_.time_s).qdot;
  RobotState s{t, q, qdot, match_.time_s, 1.0, false};
  if (v.cwiseAbs().maxCoeff() > kStillPlan_radps) {
    const double k = qdot.dot(v) / v.squaredNorm();
    // |e·v|/|v|² ≤ |e|/|v|, |e| ≤ √6·n for an error of at most n on each joint.
    const double spread = std::sqrt(6.0) * settings_.velocity_noise_radps / v.norm();
    // Faster than its plan or backwards along it: the robot does not follow its schedule, and
    // no scale in [0, 1] would say where it goes next.
    if (!(k >= -spread && k <= 1.0 + spread)) return ScheduleFix::OffSchedule;
    s.speed_scale = std::clamp(k, 0.0, 1.0);
    s.speed_scale_known = true;
    s.speed_scale_spread = spread;
  }
  fix_ = s;
  have_fix_ = true;
  state = s;
  return ScheduleFix::OnSchedule;
}

}  // namespace sweepwatch
