#include "sweepwatch/robot/schedule_position.hpp"

#include <algorithm>
#include <cmath>

#include "sweepwatch/robot/robot_state.hpp"

namespace sweepwatch {
namespace {

constexpr double kMaxSamples = 100000.0;
constexpr int kRefinements = 16;
constexpr int kProjections = 4;

double distance(const TaskSchedule& schedule, const JointVector& q, double t) noexcept {
  return (joints_at(schedule, t) - q).cwiseAbs().maxCoeff();
}

// Nearer, or as near and nearer the expected time (in a hold every time is as near).
bool better(const ScheduleMatch& candidate, const ScheduleMatch& best, double expected_s) noexcept {
  return candidate.distance_rad < best.distance_rad ||
         (candidate.distance_rad == best.distance_rad && std::abs(candidate.time_s - expected_s) < std::abs(best.time_s - expected_s));
}

}  // namespace

ScheduleMatch nearest_on_schedule(const TaskSchedule& schedule, const JointVector& q, double expected_s, double window_s,
                                  double step_s) noexcept {
  ScheduleMatch best{expected_s, distance(schedule, q, expected_s)};
  if (!(window_s > 0.0) || !(step_s > 0.0) || !std::isfinite(window_s) || !std::isfinite(expected_s)) return best;
  step_s = std::max(step_s, 2.0 * window_s / kMaxSamples);  // bounded work
  const double begin = expected_s - window_s;
  const double end = expected_s + window_s;
  const auto samples = static_cast<long>(std::floor(2.0 * window_s / step_s));
  const auto consider = [&](double t) {
    if (const ScheduleMatch m{t, distance(schedule, q, t)}; better(m, best, expected_s)) best = m;
  };
  for (long i = 0; i <= samples; ++i) consider(begin + static_cast<double>(i) * step_s);
  // Between the best sample's neighbours, finer.
  const double around = best.time_s;
  for (int k = -kRefinements; k <= kRefinements; ++k) consider(std::clamp(around + step_s * static_cast<double>(k) / kRefinements, begin, end));
  // The trajectory is linear between waypoints: q's least-squares projection onto the piece at
  // the best time, τ + v·(q − q(τ))/|v|² (v the piece's rate), lands on q itself when q lies on
  // the path; a projection that leaves the piece starts the next step from the next piece.
  for (int k = 0; k < kProjections; ++k) {
    const double t = best.time_s;
    const JointVector v = planned_robot_state(schedule, t).qdot;
    const double vv = v.squaredNorm();
    if (!(vv > 0.0)) break;
    const double projected = std::clamp(t + v.dot(q - joints_at(schedule, t)) / vv, begin, end);
    if (projected == t) break;
    const ScheduleMatch before = best;
    consider(projected);
    if (best.time_s == before.time_s) break;
  }
  return best;
}

}  // namespace sweepwatch
