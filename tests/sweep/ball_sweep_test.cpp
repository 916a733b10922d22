#include "sweepwatch/sweep/ball_sweep.hpp"

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace sweepwatch {
namespace {

constexpr double kH = 0.02;
const ReachBall kBall{{0.10, 0.20, 0.30}, {0.35, 0.05, 0.42}, 0.20, 7};
constexpr double kT0 = 1.0;
constexpr double kT1 = 1.5;

Eigen::Vector3d centre_at(double t) { return kBall.c0 + (t - kT0) / (kT1 - kT0) * (kBall.c1 - kBall.c0); }

bool holds(const SweptVolume& v, VoxelKey key, double t) {
  for (std::uint32_t n = v.first(key); n != SweptVolume::kNone; n = v.node(n).next)
    if (v.node(n).interval.t_begin <= t && t <= v.node(n).interval.t_end) return true;
  return false;
}

// Oracle: the ball's definition. 100,000 points drawn uniformly in the ball at uniform instants of
// the window: the voxel each lies in holds that instant.
TEST(BallSweep, EveryVoxelTheMovingBallOccupiesHoldsThatInstant) {
  SweptVolume v(kH);
  ASSERT_EQ(sweep_ball(kBall, kT0, kT1, SweepOptions{}, v), SweepStatus::Ok);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), when(kT0, kT1);
  int missed = 0, drawn = 0;
  while (drawn < 100000) {
    const Eigen::Vector3d u(unit(rng), unit(rng), unit(rng));
    if (u.squaredNorm() > 1.0) continue;
    ++drawn;
    const double t = when(rng);
    VoxelKey key = 0;
    ASSERT_TRUE(voxel_of(centre_at(t) + kBall.radius_m * u, kH, key));
    if (!holds(v, key, t)) ++missed;
  }
  EXPECT_EQ(missed, 0);
}

// The other bound: at the instant an interval begins (and ends) the ball is within one voxel
// diagonal (the lattice's reach beyond the radius) and half a spacing (the stay's stretch) of its
// voxel.
TEST(BallSweep, EveryIntervalBeginsAndEndsWithTheBallBesideItsVoxel) {
  SweptVolume v(kH);
  ASSERT_EQ(sweep_ball(kBall, kT0, kT1, SweepOptions{}, v), SweepStatus::Ok);
  const double bound = kBall.radius_m + std::sqrt(3.0) * kH + 0.5 * kH + 1e-9;
  std::size_t intervals = 0;
  v.for_each_voxel([&](VoxelKey key, std::uint32_t) {
    const Eigen::Vector3d lo = unpack_voxel(key).cast<double>() * kH;
    const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(kH);
    for (std::uint32_t n = v.first(key); n != SweptVolume::kNone; n = v.node(n).next)
      for (const double t : {v.node(n).interval.t_begin, v.node(n).interval.t_end}) {
        const Eigen::Vector3d c = centre_at(t);
        const double d = (c - c.cwiseMax(lo).cwiseMin(hi)).norm();  // centre to the voxel's box
        EXPECT_LE(d, bound) << "at " << t;
        ++intervals;
      }
  });
  EXPECT_GT(intervals, 1000U);
}

// A voxel's intervals, in order (a list's order depends on the order they arrived in).
std::vector<std::pair<double, double>> intervals(const SweptVolume& v, VoxelKey key) {
  std::vector<std::pair<double, double>> out;
  for (std::uint32_t n = v.first(key); n != SweptVolume::kNone; n = v.node(n).next) out.emplace_back(v.node(n).interval.t_begin, v.node(n).interval.t_end);
  std::sort(out.begin(), out.end());
  return out;
}

// Keeps boxes that reach into a slab x ≥ 0.5 m (tiles of 8 lattice points a side).
class SlabFilter final : public SweepFilter {
 public:
  [[nodiscard]] bool keep(const SpaceTimeBox& box) const noexcept override { return box.hi.x() + kH >= 0.5; }
  [[nodiscard]] std::uint32_t tile_samples() const noexcept override { return 8; }
};

// Oracle: the unfiltered sweep. Every voxel in the slab holds the same intervals with the filter;
// outside it fewer voxels are swept.
TEST(BallSweep, AFilterKeepsEveryIntervalOfTheVoxelsItsBoxesReach) {
  SweptVolume full(kH), kept(kH);
  ASSERT_EQ(sweep_ball(kBall, kT0, kT1, SweepOptions{}, full), SweepStatus::Ok);
  const SlabFilter slab;
  ASSERT_EQ(sweep_ball(kBall, kT0, kT1, SweepOptions{}, kept, &slab), SweepStatus::Ok);
  std::size_t in_slab = 0;
  full.for_each_voxel([&](VoxelKey key, std::uint32_t) {
    if (unpack_voxel(key).x() * kH < 0.5) return;
    ++in_slab;
    EXPECT_EQ(intervals(full, key), intervals(kept, key));
  });
  EXPECT_GT(in_slab, 100U);
  EXPECT_LT(kept.voxel_count(), full.voxel_count());
}

TEST(BallSweep, RefusesNonFiniteAndBackwardsInput) {
  SweptVolume v(kH);
  ReachBall nan = kBall;
  nan.c1.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(sweep_ball(nan, kT0, kT1, SweepOptions{}, v), SweepStatus::NonFinite);
  EXPECT_EQ(sweep_ball(kBall, kT1, kT0, SweepOptions{}, v), SweepStatus::TimeNotIncreasing);
  EXPECT_EQ(v.voxel_count(), 0U);
}

}  // namespace
}  // namespace sweepwatch
