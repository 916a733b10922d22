#pragma once
/// \file
/// The regular grid every sweep is resolved to (§3.5: "resolved to a standardized grid spacing").
/// Voxel (i, j, k) covers [i·h, (i+1)·h) × [j·h, (j+1)·h) × [k·h, (k+1)·h) in the world frame.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace sweepwatch {

/// Grid spacings sweepwatch accepts, metres.
inline constexpr double kMinGridSpacing_m = 0.005;
inline constexpr double kMaxGridSpacing_m = 0.050;
inline constexpr double kDefaultGridSpacing_m = 0.010;

/// A voxel index packed into 64 bits (21 bits per axis, two's complement offset): ±1,048,575
/// voxels per axis, ±5 km at 5 mm.
using VoxelKey = std::uint64_t;

inline constexpr std::int64_t kVoxelIndexLimit = (std::int64_t{1} << 20) - 1;

/// Packs integer voxel indices; each must lie in [−kVoxelIndexLimit, kVoxelIndexLimit].
constexpr VoxelKey pack_voxel(std::int64_t i, std::int64_t j, std::int64_t k) noexcept {
  constexpr std::int64_t kOffset = std::int64_t{1} << 20;
  return (static_cast<VoxelKey>(i + kOffset) << 42) | (static_cast<VoxelKey>(j + kOffset) << 21) |
         static_cast<VoxelKey>(k + kOffset);
}

/// Inverse of pack_voxel().
inline Eigen::Vector3i unpack_voxel(VoxelKey key) noexcept {
  constexpr std::int64_t kOffset = std::int64_t{1} << 20;
  constexpr VoxelKey kMask = (VoxelKey{1} << 21) - 1;
  return {static_cast<int>(static_cast<std::int64_t>((key >> 42) & kMask) - kOffset),
          static_cast<int>(static_cast<std::int64_t>((key >> 21) & kMask) - kOffset),
          static_cast<int>(static_cast<std::int64_t>(key & kMask) - kOffset)};
}

/// Voxel containing p (world, metres) for inverse spacing 1/h (a multiply, not a divide, per
/// axis: the sweep calls this for every sample); false when p is not finite or outside the
/// representable range. Every caller derives inv_h as 1.0 / h, so all agree on boundaries.
inline bool voxel_of_scaled(const Eigen::Vector3d& p, double inv_h, VoxelKey& key) noexcept {
  const double x = std::floor(p.x() * inv_h);
  const double y = std::floor(p.y() * inv_h);
  const double z = std::floor(p.z() * inv_h);
  constexpr auto lim = static_cast<double>(kVoxelIndexLimit);
  if (!(std::abs(x) <= lim && std::abs(y) <= lim && std::abs(z) <= lim)) return false;  // also rejects NaN
  key = pack_voxel(static_cast<std::int64_t>(x), static_cast<std::int64_t>(y), static_cast<std::int64_t>(z));
  return true;
}

/// Voxel containing p (world, metres) for spacing h; false when p is not finite or outside the
/// representable range.
inline bool voxel_of(const Eigen::Vector3d& p, double h, VoxelKey& key) noexcept { return voxel_of_scaled(p, 1.0 / h, key); }

/// Index of cell v (each coordinate in [0, dims)) in a dense box stored x fastest, then y, then z.
inline std::size_t box_index(const Eigen::Vector3i& v, const Eigen::Vector3i& dims) noexcept {
  return static_cast<std::size_t>(v.x()) +
         static_cast<std::size_t>(dims.x()) * (static_cast<std::size_t>(v.y()) + static_cast<std::size_t>(dims.y()) * static_cast<std::size_t>(v.z()));
}

/// Centre of a voxel, world metres.
inline Eigen::Vector3d voxel_center(VoxelKey key, double h) noexcept {
  return (unpack_voxel(key).cast<double>() + Eigen::Vector3d::Constant(0.5)) * h;
}

}  // namespace sweepwatch
