#include "sweepwatch/robot/robot_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sweepwatch {

RobotCurveBuilder::RobotCurveBuilder(const RobotModel& model, double spacing_m) : model_(model) {
  if (!(spacing_m > 0.0)) throw std::invalid_argument("grid spacing must be > 0");
  for (std::size_t b = 0; b < kRobotDof; ++b) {
    const double r = model.link_radius_m[b];
    if (!(r > 0.0)) throw std::invalid_argument("link " + std::to_string(b + 1) + " radius must be > 0");
    const auto& path = model.link_paths[b];
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      const Eigen::Vector3d a = path[s];
      const Eigen::Vector3d c = path[s + 1];
      const double len = (c - a).norm();
      if (len < 1e-9) continue;
      const Eigen::Vector3d e = (c - a) / len;
      // Ring basis fixed in the body's frame, so ring point k moves rigidly with the link.
      Eigen::Index axis = 0;
      e.cwiseAbs().minCoeff(&axis);
      const Eigen::Vector3d e1 = (Eigen::Vector3d::Unit(axis) - e[axis] * e).normalized();
      const Eigen::Vector3d e2 = e.cross(e1);
      // A ring of radius rr around `centre`, points at most one spacing apart (a lone point for 0).
      const auto ring = [&](const Eigen::Vector3d& centre, double rr) {
        const auto n = rr > 0.0 ? static_cast<std::uint32_t>(std::max(8.0, std::ceil(2.0 * M_PI * rr / spacing_m))) : 1U;
        layout_.curves.push_back({static_cast<std::uint32_t>(local_.size()), n, n > 1});
        for (std::uint32_t j = 0; j < n; ++j) {
          const double phi = 2.0 * M_PI * j / n;
          local_.push_back(centre + rr * (std::cos(phi) * e1 + std::sin(phi) * e2));
          body_.push_back(static_cast<std::uint8_t>(b));
          layout_.labels.push_back(robot_label(b));
        }
      };
      const auto rings = static_cast<std::uint32_t>(std::ceil(len / spacing_m - 1e-9)) + 1;
      for (std::uint32_t k = 0; k < rings; ++k) ring(a + (len * k / (rings - 1)) * e, r);
      // Both ends closed by concentric rings down to the axis: a hand coming at a link end-on
      // (the tool flange, say) must meet a surface, not an open tube.
      const auto steps = static_cast<std::uint32_t>(std::ceil(r / spacing_m - 1e-9));
      for (const Eigen::Vector3d& end : {a, c})
        for (std::uint32_t k = 0; k < steps; ++k) ring(end, r * k / steps);
    }
  }
  layout_.points.assign(local_.size(), Eigen::Vector3d::Zero());
}

void RobotCurveBuilder::build(const JointVector& q, CurveSet& out) const noexcept {
  RobotPose pose;
  forward_kinematics(model_, q, pose);
  for (std::size_t i = 0; i < local_.size(); ++i) out.points[i] = pose.body[body_[i]] * local_[i];
}

namespace {
double max_displacement(const CurveSet& a, const CurveSet& b) noexcept {
  double m = 0.0;
  for (std::size_t i = 0; i < a.points.size(); ++i) m = std::max(m, (a.points[i] - b.points[i]).squaredNorm());
  return std::sqrt(m);
}
}  // namespace

SweepStatus sweep_robot_task(const RobotCurveBuilder& builder, const RobotTask& task, const RobotSweepOptions& options,
                             SweptVolume& out, RobotSweepStats* stats) {
  const JointTrajectory& tr = task.trajectory;
  if (tr.empty()) return SweepStatus::LayoutMismatch;
  const double step = options.max_step_m > 0.0 ? options.max_step_m : out.spacing();
  const auto clock = [&](std::size_t i) { return task.start_time_s + (tr.t[i] - tr.start()); };
  const SweepOptions sweep_options{.caps = false};
  CurveSet last = builder.make_curve_set();  // last pose swept to
  CurveSet held = builder.make_curve_set();  // the waypoint before the current one
  CurveSet current = builder.make_curve_set();
  std::size_t last_i = 0;
  builder.build(tr.q[0], last);
  std::size_t swept = 0;
  const auto sweep_to = [&](const CurveSet& to, std::size_t i) {
    const SweepStatus s = sweep_between(last, clock(last_i), to, clock(i), sweep_options, out);
    last.points = to.points;
    last_i = i;
    ++swept;
    return s;
  };
  for (std::size_t i = 1; i < tr.t.size(); ++i) {
    builder.build(tr.q[i], current);
    if (max_displacement(current, last) > step) {
      if (i - 1 > last_i) {
        if (const SweepStatus s = sweep_to(held, i - 1); s != SweepStatus::Ok) return s;
      }
      if (max_displacement(current, last) > step) {
        if (const SweepStatus s = sweep_to(current, i); s != SweepStatus::Ok) return s;
      }
    }
    std::swap(held.points, current.points);
  }
  if (last_i + 1 < tr.t.size() || tr.t.size() == 1) {
    builder.build(tr.q.back(), current);
    if (tr.t.size() == 1) {
      const CurveSet pose = current;
      const double t = clock(0);
      const SweepStatus s = sweep_sequence(std::span<const CurveSet>(&pose, 1), std::span<const double>(&t, 1), sweep_options, out);
      if (s != SweepStatus::Ok) return s;
      ++swept;
    } else if (const SweepStatus s = sweep_to(current, tr.t.size() - 1); s != SweepStatus::Ok) {
      return s;
    }
  }
  out.shrink_to_fit();
  if (stats != nullptr) *stats = {tr.t.size(), swept};
  return SweepStatus::Ok;
}

}  // namespace sweepwatch
