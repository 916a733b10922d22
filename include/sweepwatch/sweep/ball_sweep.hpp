#pragma once
/// \file
/// The sweep of a solid ball whose centre moves on a straight line (beyond the paper: the reach of
/// a limb the monitor cannot place, prediction/unplaced_reach.hpp; docs/DESIGN.md 6.6). The ball's
/// material points are a cubic lattice of step < one grid spacing, every lattice point within
/// radius + one voxel diagonal of the centre, each translating with the centre from c0 (at t0) to
/// c1 (at t1) and traced as the body's points are (SweptVolume::add_path, stretched by
/// SweepOptions::max_stretch_s). A voxel holding a point of the ball at an instant holds a lattice
/// point then too (a cube of side h holds a point of any lattice of step < h, and that point lies
/// within the voxel's diagonal of the ball), so every voxel the ball occupies holds that instant.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "sweepwatch/sweep/sweep.hpp"

namespace sweepwatch {

/// A reach ball of one window: centred on c0 at the window's start, moving on a straight line to
/// c1 at its end; `label` is what the sweep's voxels carry (the limb's hand or foot).
struct ReachBall {
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d c1 = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  std::uint32_t label = 0;
};

/// The balls of one window.
struct ReachBalls {
  std::array<ReachBall, 4> balls{};
  std::uint8_t count = 0;
};

/// Sweeps the ball into `out`; with a `filter`, only blocks of lattice points (filter's
/// tile_samples() a side) whose space-time box it keeps, and of their stays those its
/// stay_filter() keeps, as sweep_between() does. t1 == t0 sweeps the ball at its instant.
/// Allocation-free once `out` is reserved.
SweepStatus sweep_ball(const ReachBall& ball, double t0, double t1, const SweepOptions& options, SweptVolume& out,
                       const SweepFilter* filter = nullptr) noexcept;

/// sweep_ball() for each of a window's balls.
SweepStatus sweep_balls(const ReachBalls& balls, double t0, double t1, const SweepOptions& options, SweptVolume& out,
                        const SweepFilter* filter = nullptr) noexcept;

}  // namespace sweepwatch
