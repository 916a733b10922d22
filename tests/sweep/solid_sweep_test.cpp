// The body swept as a solid (issue 12, part 1): every voxel's interval holds every instant the
// body (surface and interior) is there, and no more than those instants.
// Oracles: the solid sampled densely in space and time, independently of the sweep's grids, and a
// closed-form slab.
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/sweep/sweep.hpp"
#include "sanitized_scale.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// Calls f(point) for points of the body `c` spaced at most `step` apart: every closed curve filled
// as the fan from its centroid, every open curve's segments, every lone point — the solid the
// sweep stands for, sampled on its own grid (barycentric rows), not the sweep's.
template <typename F>
void sample_solid(const CurveSet& c, double step, F&& f) {
  for (const Curve& curve : c.curves) {
    if (curve.closed && curve.count >= 3) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (std::uint32_t k = 0; k < curve.count; ++k) centre += c.points[curve.first + k];
      centre /= curve.count;
      for (std::uint32_t k = 0; k < curve.count; ++k) {
        const Eigen::Vector3d& a = c.points[curve.first + k];
        const Eigen::Vector3d& b = c.points[curve.first + (k + 1) % curve.count];
        const double longest = std::max({(a - centre).norm(), (b - centre).norm(), (b - a).norm()});
        const int n = std::max(1, static_cast<int>(std::ceil(longest / step)));
        for (int i = 0; i <= n; ++i)
          for (int j = 0; i + j <= n; ++j) f(centre + (a - centre) * (double(i) / n) + (b - centre) * (double(j) / n));
      }
      continue;
    }
    for (std::uint32_t k = 0; k < std::max<std::uint32_t>(curve.segments(), 1); ++k) {
      const Eigen::Vector3d& a = c.points[curve.first + k];
      const Eigen::Vector3d& b = c.points[curve.first + std::min(k + 1, curve.count - 1)];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
      for (int i = 0; i <= n; ++i) f(a + (b - a) * (double(i) / n));
    }
  }
}

CurveSet lerp(const CurveSet& c0, const CurveSet& c1, double v) {
  CurveSet c = c0;
  for (std::size_t i = 0; i < c.points.size(); ++i) c.points[i] = (1.0 - v) * c0.points[i] + v * c1.points[i];
  return c;
}

// Distance from p to the box of voxel `key` (0 inside).
double distance_to_voxel(const Eigen::Vector3d& p, VoxelKey key, double h) {
  const Eigen::Vector3d lo = unpack_voxel(key).cast<double>() * h;
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - (lo + Eigen::Vector3d::Constant(h))).cwiseMax(0.0);
  return d.norm();
}

bool any_interval_holds(const SweptVolume& v, VoxelKey key, double t) {
  for (std::uint32_t n = v.first(key); n != SweptVolume::kNone; n = v.node(n).next)
    if (v.node(n).interval.t_begin <= t + 1e-12 && t <= v.node(n).interval.t_end + 1e-12) return true;
  return false;
}

TEST(SolidSweep, EveryVoxelHoldsTheInstantsTheSolidBodyIsThereAndNoOthers) {
  // Two real poses of the CMU walk half a second apart (the monitor's prediction shift), swept at
  // 20 mm. The oracle: the solid at 41 instants, each sampled 7 mm apart (under the sanitizers 11
  // instants and 60 intervals).
  const double h = 0.02;
  const Recording& walk = test::cmu_walk();
  const SkeletonFrame& f0 = walk.frames[100];
  std::size_t k1 = 100;
  while (walk.frames[k1].timestamp < f0.timestamp + 0.5) ++k1;
  CurveSet c0 = make_human_curve_set(), c1 = make_human_curve_set();
  ASSERT_EQ(build_human_curves(f0, default_adult_profile(), c0), CurveStatus::Ok);
  ASSERT_EQ(build_human_curves(walk.frames[k1], default_adult_profile(), c1), CurveStatus::Ok);
  const double t0 = 3.0, t1 = 3.5;
  const SweepOptions options{};
  SweptVolume v(h);
  ASSERT_EQ(sweep_between(c0, t0, c1, t1, options, v), SweepStatus::Ok);

  // (a) Contains: every point of the solid at every instant lies within half a voxel diagonal of
  // a voxel whose interval holds that instant (the sweep resolves samples, not exact points).
  const int instants = test::scaled(41, 11);
  const double step = 0.007;
  const double reach = 0.5 * std::sqrt(3.0) * h;
  std::size_t points = 0, uncovered = 0;
  for (int k = 0; k < instants; ++k) {
    const double v_k = double(k) / (instants - 1);
    const double t = t0 + v_k * (t1 - t0);
    sample_solid(lerp(c0, c1, v_k), step, [&](const Eigen::Vector3d& p) {
      ++points;
      const Eigen::Vector3i centre = (p / h).array().floor().cast<int>();
      bool covered = false;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const VoxelKey key = pack_voxel(centre.x() + dx, centre.y() + dy, centre.z() + dz);
            const double d = distance_to_voxel(p, key, h);
            if (!covered && d <= reach && any_interval_holds(v, key, t)) covered = true;
          }
      if (!covered) ++uncovered;
    });
  }
  EXPECT_GT(points, 250000U * static_cast<std::size_t>(instants) / 10);
  EXPECT_EQ(uncovered, 0U) << "of " << points << " points of the solid";

  // (b) Honest: at the very instant an interval begins, and at the instant it ends, the solid is
  // within half a spacing of its voxel (a point of it within that and the oracle's spacing), and
  // in it at most max_stretch_s later (earlier), for 200 intervals drawn at random.
  std::vector<std::pair<VoxelKey, OccupancyInterval>> all;
  v.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
    for (std::uint32_t n = head; n != SweptVolume::kNone; n = v.node(n).next) all.emplace_back(key, v.node(n).interval);
  });
  ASSERT_GT(all.size(), 10000U);
  std::mt19937 rng(17);
  const double fine = 0.004;
  const auto solid_near_voxel = [&](VoxelKey key, double t, double within) {
    bool near = false;
    sample_solid(lerp(c0, c1, (t - t0) / (t1 - t0)), fine, [&](const Eigen::Vector3d& p) { near = near || distance_to_voxel(p, key, h) <= within; });
    return near;
  };
  const auto solid_in_voxel_between = [&](VoxelKey key, double ta, double tb) {
    for (int k = 0; k <= 8; ++k)
      if (solid_near_voxel(key, std::clamp(ta + (tb - ta) * k / 8.0, t0, t1), fine)) return true;
    return false;
  };
  std::size_t early = 0, late = 0;
  const int intervals = test::scaled(200, 24);
  for (int k = 0; k < intervals; ++k) {
    const auto& [key, iv] = all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)];
    const double stretch = options.max_stretch_s;
    early += solid_near_voxel(key, iv.t_begin, 0.5 * h + fine) && solid_in_voxel_between(key, iv.t_begin, iv.t_begin + stretch) ? 0 : 1;
    late += solid_near_voxel(key, iv.t_end, 0.5 * h + fine) && solid_in_voxel_between(key, iv.t_end - stretch, iv.t_end) ? 0 : 1;
  }
  EXPECT_EQ(early, 0U) << "of " << intervals << " intervals begin before the body is there";
  EXPECT_EQ(late, 0U) << "of " << intervals << " intervals end after the body left";
}

TEST(SolidSweep, ASquareMovingAcrossItsPlaneFillsTheBoxItPassesAtTheInstantsItPasses) {
  // Closed form: the square [0, 0.2]² in the plane x = 0 moves to x = 0.3 over 1 s, so the slab
  // x ∈ [x0, x0 + h] holds it during exactly [x0 / 0.3, (x0 + h) / 0.3], each voxel's interval
  // that stretched by the time the square takes to move half a voxel (h / 2 / 0.3 s). Split caps
  // (the first pose's interior, then the last one's) would leave the box's inside empty.
  const double h = 0.01;
  CurveSet c0;
  c0.points = {{0.0, 0.0, 0.0}, {0.0, 0.2, 0.0}, {0.0, 0.2, 0.2}, {0.0, 0.0, 0.2}};
  c0.labels = {1, 2, 3, 4};
  c0.curves = {{0, 4, true}};
  CurveSet c1 = c0;
  for (Eigen::Vector3d& p : c1.points) p.x() = 0.3;
  const SweepOptions options{};
  SweptVolume v(h);
  ASSERT_EQ(sweep_between(c0, 0.0, c1, 1.0, options, v), SweepStatus::Ok);
  for (int i = 1; i < 29; ++i)
    for (int j = 2; j < 18; j += 5)
      for (int k = 2; k < 18; k += 5) {
        const VoxelKey key = pack_voxel(i, j, k);
        ASSERT_NE(v.first(key), SweptVolume::kNone) << i << " " << j << " " << k;
        const OccupancyInterval& iv = v.node(v.first(key)).interval;
        EXPECT_EQ(v.node(v.first(key)).next, SweptVolume::kNone);
        const double stretch = 0.5 * h / 0.3;
        const double enter = i * h / 0.3 - stretch, leave = (i + 1) * h / 0.3 + stretch;
        EXPECT_NEAR(iv.t_begin, enter, 1e-9) << i;
        EXPECT_NEAR(iv.t_end, leave, 1e-9) << i;
      }
  // Nothing outside the box the square passes (grown by a voxel for rounding).
  v.for_each_voxel([&](VoxelKey key, std::uint32_t) {
    const Eigen::Vector3i c = unpack_voxel(key);
    EXPECT_TRUE(c.x() >= -1 && c.x() <= 30 && c.y() >= -1 && c.y() <= 20 && c.z() >= -1 && c.z() <= 20) << c.transpose();
  });
}

TEST(SolidSweep, AStillBodyHoldsItsVoxelsForTheWholeWindowAndItsInteriorToo) {
  // A still triangle: each voxel it holds, one interval, the whole window — its inside as well.
  CurveSet c;
  c.points = {{0.005, 0.005, 0.005}, {0.005, 0.105, 0.005}, {0.005, 0.005, 0.105}};
  c.labels = {1, 2, 3};
  c.curves = {{0, 3, true}};
  SweptVolume v(0.01);
  ASSERT_EQ(sweep_between(c, 0.0, c, 0.5, SweepOptions{}, v), SweepStatus::Ok);
  EXPECT_NE(v.first(pack_voxel(0, 3, 3)), SweptVolume::kNone);  // inside the triangle
  v.for_each_voxel([&](VoxelKey, std::uint32_t head) {
    EXPECT_EQ(v.node(head).next, SweptVolume::kNone);
    EXPECT_EQ(v.node(head).interval.t_begin, 0.0);
    EXPECT_EQ(v.node(head).interval.t_end, 0.5);
  });
}

}  // namespace
}  // namespace sweepwatch
