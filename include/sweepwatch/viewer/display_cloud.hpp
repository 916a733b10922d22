#pragma once
/// \file
/// Sweeps made small enough to draw: voxels grouped into cubic cells of `factor` voxels a side,
/// each cell keeping the time intervals of its voxels (merged where they overlap). A browser
/// draws a 20,000-cell cloud at frame rate; it does not draw a 140,000-voxel one.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <tsl/robin_map.h>

#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch::viewer {

/// One cell occupied during [t_begin, t_end] (s, monitor clock). Cell (i, j, k) covers
/// [i·c, (i+1)·c) × … in the world frame, c = DisplayCloud::cell_m.
struct DisplayCell {
  std::int32_t i = 0;
  std::int32_t j = 0;
  std::int32_t k = 0;
  float t_begin = 0.0F;
  float t_end = 0.0F;
  std::uint32_t label = 0;  ///< label of the first interval that reached the cell
};

/// Cells in the order they were first reached. A cell with several disjoint intervals appears
/// once per interval.
struct DisplayCloud {
  double cell_m = 0.0;
  std::vector<DisplayCell> cells;
  std::size_t source_voxels = 0;  ///< voxels of the sweep it was made from
  bool truncated = false;         ///< the cell budget ran out: some cells are not shown
};

/// Coarsens sweeps into display clouds. Workspace sized at construction: allocation-free for
/// sweeps within the budget once warmed up.
class Decimator {
 public:
  /// At most `max_cells` cells per cloud (further cells are dropped, out.truncated set).
  explicit Decimator(std::size_t max_cells);

  /// Fills `out` from `volume` with cells of `factor` ≥ 1 voxels a side (clamped to 1). Intervals
  /// of one cell closer than `merge_gap_s` are merged.
  void decimate(const SweptVolume& volume, int factor, double merge_gap_s, DisplayCloud& out) noexcept;

  [[nodiscard]] std::size_t max_cells() const noexcept { return max_cells_; }

 private:
  std::size_t max_cells_;
  tsl::robin_map<VoxelKey, std::uint32_t, VoxelKeyHash> first_;  // cell → first entry in out.cells
  std::vector<std::uint32_t> next_;                                // entry → next entry of its cell
  std::size_t dead_ = 0;                                           // entries absorbed by a merge
};

}  // namespace sweepwatch::viewer
