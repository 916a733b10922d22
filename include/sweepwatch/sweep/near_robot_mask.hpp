#pragma once
/// \file
/// Where and when a prepared robot sweep may be near a human voxel, in the form the narrow phase
/// of the check-driven sweep reads per stay (the check of §4 driving the sweep of §3.5;
/// docs/DESIGN.md 6.3, "The narrow phase" and "In line"): a bit per
/// voxel of the robot's box (the robot there at some time, within the safety margin) and time
/// slabs (per slab, a bit per block of 2³ voxels). CollisionChecker::prepare() fills it;
/// SweptVolume::add_path reads it in line, without a call per stay.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sweepwatch/sweep/voxel_grid.hpp"

namespace sweepwatch {

struct NearRobotMask {
  static constexpr double kSlabDuration_s = 0.05;
  static constexpr int kSlabBlockVoxels = 2;
  static constexpr int kBrick = 4;  // a slab's blocks in bricks of 4³, one 64-bit word each

  Eigen::Vector3i origin = Eigen::Vector3i::Zero();
  Eigen::Vector3i size = Eigen::Vector3i::Zero();  // zero: nothing to meet (every stay refused)
  std::vector<std::uint64_t> mask;                 // bit (x, y, z) at x + size_x·(y + size_y·z)
  // Slab s covers [slab_t0 + s·Δ, slab_t0 + (s+1)·Δ); a brick's words of every slab side by side at
  // slabs[brick·slab_count + s], bit x + 4y + 16z for its block (x, y, z). slab_count 0: the
  // spatial mask alone.
  double slab_t0 = 0.0;
  std::size_t slab_count = 0;
  double slab_count_d = 0.0;  // slab_count as a double, and the end of the last slab
  double slab_end = 0.0;
  Eigen::Vector3i slab_bricks = Eigen::Vector3i::Zero();
  std::vector<std::uint64_t> slabs;
  double time_tolerance_s = 0.0;

  /// The slab holding time t, clamped to [0, slab_count − 1] (requires slab_count > 0).
  [[nodiscard]] std::size_t slab_of(double t) const noexcept {
    constexpr double kSlabsPerSecond = 1.0 / kSlabDuration_s;
    const double x = (t - slab_t0) * kSlabsPerSecond;
    if (!(x > 0.0)) return 0;  // also NaN
    if (!(x < slab_count_d)) return slab_count - 1;
    return static_cast<std::size_t>(static_cast<std::int64_t>(x));  // truncation is floor here: 0 < x < 2⁶³
  }

  /// Whether `m` (a voxel − origin) lies outside the robot's box: one branch, not three (a
  /// negative coordinate wraps to a large one).
  [[nodiscard]] bool outside(const Eigen::Vector3i& m) const noexcept {
    const auto beyond = [](int c, int n) { return static_cast<unsigned>(static_cast<unsigned>(c) >= static_cast<unsigned>(n)); };
    return (beyond(m.x(), size.x()) | beyond(m.y(), size.y()) | beyond(m.z(), size.z())) != 0U;  // `|` of bools warns in clang
  }

  /// The spatial mask's bit `bit` (box_index of a voxel inside the box): a robot voxel lies
  /// within the margin of that voxel at some time.
  [[nodiscard]] bool near_ever(std::size_t bit) const noexcept { return ((mask[bit / 64] >> (bit % 64)) & 1U) != 0; }
  /// The spatial mask's judgement of `voxel`: inside the box, and its bit set.
  [[nodiscard]] bool near_ever(const Eigen::Vector3i& voxel) const noexcept {
    const Eigen::Vector3i m = voxel - origin;
    return !outside(m) && near_ever(box_index(m, size));
  }

  /// The slabs' word and bit of the block that holds `m` (a voxel − origin, inside the box): the
  /// block m / kSlabBlockVoxels lies in brick block / kBrick, whose words of every slab start at
  /// slabs[brick · slab_count]; its bit there is x + 4y + 16z for the block's place (x, y, z) in the brick.
  [[nodiscard]] std::uint64_t slab_bit(const Eigen::Vector3i& m, std::size_t& brick) const noexcept {
    static_assert(kSlabBlockVoxels == 2 && kBrick == 4, "the shifts below");
    const Eigen::Vector3i in_slabs(m.x() >> 3, m.y() >> 3, m.z() >> 3);  // (m / 2) / 4
    const std::uint64_t bit = std::uint64_t{1} << (((m.x() >> 1) & 3) + kBrick * ((m.y() >> 1) & 3) + kBrick * kBrick * ((m.z() >> 1) & 3));
    brick = box_index(in_slabs, slab_bricks);
    return bit;
  }

  /// The narrow phase's judgement of a stay of `voxel` during [t_begin, t_end] (the robot's
  /// clock): false only when no robot voxel lies within the margin of it at a time within the
  /// tolerance — judged on the spatial mask, then on the slabs' blocks, as check() judges a voxel
  /// before it reads the robot's intervals. `bit` is the voxel's index into the mask, given by a
  /// caller that steps it along a walk (box_index(voxel − origin, size) when inside).
  [[nodiscard]] bool keeps(const Eigen::Vector3i& voxel, std::size_t bit, double t_begin, double t_end) const noexcept {
    const Eigen::Vector3i m = voxel - origin;
    if (outside(m)) return false;  // outside the robot's box
    if (!near_ever(bit)) return false;
    if (slab_count == 0) return true;
    const double tol = time_tolerance_s;
    if (t_end + tol < slab_t0 || t_begin - tol > slab_end) return false;  // the robot sweep holds no time then
    std::size_t brick = 0;
    const std::uint64_t in_brick = slab_bit(m, brick);
    const std::uint64_t* words = &slabs[brick * slab_count];
    for (std::size_t s = slab_of(t_begin - tol), end = slab_of(t_end + tol); s <= end; ++s)
      if (words[s] & in_brick) return true;
    return false;
  }
  /// keeps() with the mask index computed here.
  [[nodiscard]] bool keeps(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept {
    const Eigen::Vector3i m = voxel - origin;
    return !outside(m) && keeps(voxel, box_index(m, size), t_begin, t_end);
  }
};

}  // namespace sweepwatch
