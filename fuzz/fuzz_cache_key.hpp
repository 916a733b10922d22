#pragma once
/// \file
/// The key the robot sweep cache harness loads with and its generated seed is saved with, so that
/// mutations past the header reach the voxels.

#include <cstdint>
#include <vector>

#include "sweepwatch/robot/robot_sweep_cache.hpp"

namespace sweepwatch::fuzz {

inline RobotSweepKey cache_key() {
  RobotSweepKey k;
  k.spacing_m = 0.05;
  k.merge_gap_s = 0.1;
  k.robot = "ur5";
  k.link_radius_m = {0.125, 0.11, 0.1, 0.1, 0.1, 0.1};
  k.geometry_hash = 0x5357524f424f5401ULL;
  k.trajectory_hash = 0x5357545241434b02ULL;
  k.start_time_s = 1.0;
  // What the loader validates the voxels and intervals against: a UR5 at the origin (reach under
  // 2 m) over ten seconds.
  k.bounds.base_world = Eigen::Vector3d::Zero();
  k.bounds.reach_m = 2.5;
  k.bounds.t_begin_s = 1.0;
  k.bounds.t_end_s = 11.0;
  return k;
}

/// Replaces the file's last eight bytes by the FNV-1a checksum of all before them (the cache's own
/// checksum, docs/DESIGN.md 6.4), so that a mutated file is not refused for its checksum alone.
inline void fix_checksum(std::vector<unsigned char>& bytes) {
  if (bytes.size() < 8) return;
  std::uint64_t h = 14695981039346656037ULL;  // the FNV-1a 64-bit offset basis
  for (std::size_t i = 0; i < bytes.size() - 8; ++i) {
    h ^= bytes[i];
    h *= 1099511628211ULL;
  }
  for (std::size_t b = 0; b < 8; ++b) bytes[bytes.size() - 8 + b] = static_cast<unsigned char>(h >> (8 * b));
}

}  // namespace sweepwatch::fuzz
