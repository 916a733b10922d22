#include "sweepwatch/sweep/ball_sweep.hpp"

#include <algorithm>
#include <cmath>

namespace sweepwatch {

SweepStatus sweep_ball(const ReachBall& b, double t0, double t1, const SweepOptions& options, SweptVolume& out,
                       const SweepFilter* filter) noexcept {
  if (!b.c0.allFinite() || !b.c1.allFinite() || !std::isfinite(b.radius_m) || !(b.radius_m >= 0.0) || !std::isfinite(t0) || !std::isfinite(t1))
    return SweepStatus::NonFinite;
  if (t1 < t0) return SweepStatus::TimeNotIncreasing;
  const double h = out.spacing();
  // Lattice points within rho of the centre, m a side of it, step rho / m < h.
  const double rho = b.radius_m + std::sqrt(3.0) * h;
  if (rho / h > 4096.0 || (b.c1 - b.c0).norm() / h > 1e6) return SweepStatus::PatchTooLarge;
  const int m = static_cast<int>(std::floor(rho / h)) + 1;
  const double step = rho / m;
  const Eigen::Vector3d lo_c = b.c0.cwiseMin(b.c1);
  const Eigen::Vector3d hi_c = b.c0.cwiseMax(b.c1);
  if (filter != nullptr && !filter->keep({lo_c.array() - rho, hi_c.array() + rho, t0, t1})) return SweepStatus::Ok;
  const StayFilter* stays = filter != nullptr ? filter->stay_filter() : nullptr;
  const int block = filter != nullptr && filter->tile_samples() > 0 ? static_cast<int>(filter->tile_samples()) : 2 * m + 1;
  const double rho2 = rho * rho;
  // Squared distance from 0 of the nearest lattice index in [a, z] (per axis).
  const auto nearest = [](int a, int z) { return a > 0 ? a : z < 0 ? -z : 0; };
  for (int i0 = -m; i0 <= m; i0 += block) {
    const int i1 = std::min(m, i0 + block - 1);
    for (int j0 = -m; j0 <= m; j0 += block) {
      const int j1 = std::min(m, j0 + block - 1);
      for (int k0 = -m; k0 <= m; k0 += block) {
        const int k1 = std::min(m, k0 + block - 1);
        const Eigen::Vector3d n(nearest(i0, i1), nearest(j0, j1), nearest(k0, k1));
        if ((step * n).squaredNorm() > rho2) continue;  // no lattice point of the block is in the ball
        PathSpans spans;
        if (filter != nullptr) {  // the block's lattice points lie in its box around the centre
          const Eigen::Vector3d lo = step * Eigen::Vector3d(i0, j0, k0);
          const Eigen::Vector3d hi = step * Eigen::Vector3d(i1, j1, k1);
          spans = block_spans(*filter, {b.c0 + lo, b.c0 + hi, b.c0 + lo, b.c0 + hi}, {b.c1 + lo, b.c1 + hi, b.c1 + lo, b.c1 + hi}, t0, t1,
                              std::max(step, (hi - lo).maxCoeff()), out.contact_bound());
          if (spans.kept == 0) continue;
        }
        for (int i = i0; i <= i1; ++i)
          for (int j = j0; j <= j1; ++j)
            for (int k = k0; k <= k1; ++k) {
              const Eigen::Vector3d u = step * Eigen::Vector3d(i, j, k);
              if (u.squaredNorm() > rho2) continue;
              out.add_path(b.c0 + u, b.c1 + u, t0, t1, b.label, options.max_stretch_s, spans, stays);
            }
      }
    }
  }
  return SweepStatus::Ok;
}

SweepStatus sweep_balls(const ReachBalls& balls, double t0, double t1, const SweepOptions& options, SweptVolume& out,
                        const SweepFilter* filter) noexcept {
  for (std::uint8_t k = 0; k < balls.count; ++k)
    if (const SweepStatus s = sweep_ball(balls.balls[k], t0, t1, options, out, filter); s != SweepStatus::Ok) return s;
  return SweepStatus::Ok;
}

}  // namespace sweepwatch
