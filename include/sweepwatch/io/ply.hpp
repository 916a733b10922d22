#pragma once
/// \file
/// PLY export of a sweep (Figs 6–10): one vertex per occupied voxel at its centre, coloured by
/// occupancy time (blue early → yellow late), colliding voxels in red, with the time as a float
/// vertex property `time` (s) that CloudCompare shows as a scalar field. binary_little_endian 1.0,
/// readable by Open3D, CloudCompare and MeshLab.

#include <filesystem>
#include <vector>

#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

/// Writes `volume` to `path`. Time of a voxel: the start of its earliest interval. `colliding`
/// (optional, any order) lists voxels to paint red. Throws InputError when the file cannot be
/// written.
void write_sweep_ply(const std::filesystem::path& path, const SweptVolume& volume,
                     const std::vector<VoxelKey>* colliding = nullptr);

}  // namespace sweepwatch
