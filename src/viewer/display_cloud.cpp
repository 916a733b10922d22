#include "sweepwatch/viewer/display_cloud.hpp"

#include <algorithm>
#include <cmath>

namespace sweepwatch::viewer {
namespace {

std::int32_t floor_div(std::int32_t a, std::int32_t b) noexcept {
  const std::int32_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

}  // namespace

Decimator::Decimator(std::size_t max_cells) : max_cells_(max_cells) {
  first_.reserve(max_cells);
  next_.reserve(max_cells);
}

void Decimator::decimate(const SweptVolume& volume, int factor, double merge_gap_s, DisplayCloud& out) noexcept {
  factor = std::max(factor, 1);
  out.cell_m = volume.spacing() * factor;
  out.cells.clear();
  out.truncated = false;
  out.source_voxels = volume.voxel_count();
  first_.clear();
  next_.clear();
  const auto gap = static_cast<float>(merge_gap_s);
  volume.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
    const Eigen::Vector3i v = unpack_voxel(key);
    DisplayCell c;
    c.i = floor_div(v.x(), factor);
    c.j = floor_div(v.y(), factor);
    c.k = floor_div(v.z(), factor);
    const VoxelKey cell_key = pack_voxel(c.i, c.j, c.k);
    for (std::uint32_t n = head; n != SweptVolume::kNone; n = volume.node(n).next) {
      const OccupancyInterval& iv = volume.node(n).interval;
      c.t_begin = static_cast<float>(iv.t_begin);
      c.t_end = static_cast<float>(iv.t_end);
      c.label = iv.label;
      const auto it = first_.find(cell_key);
      std::uint32_t e = it == first_.end() ? SweptVolume::kNone : it->second;
      std::uint32_t last = SweptVolume::kNone;
      for (; e != SweptVolume::kNone; last = e, e = next_[e]) {
        DisplayCell& d = out.cells[e];
        if (c.t_begin <= d.t_end + gap && c.t_end + gap >= d.t_begin) {
          d.t_begin = std::min(d.t_begin, c.t_begin);
          d.t_end = std::max(d.t_end, c.t_end);
          break;
        }
      }
      if (e != SweptVolume::kNone) continue;  // merged
      if (out.cells.size() >= max_cells_) {
        out.truncated = true;
        continue;
      }
      const auto index = static_cast<std::uint32_t>(out.cells.size());
      out.cells.push_back(c);
      next_.push_back(SweptVolume::kNone);
      if (last == SweptVolume::kNone) {
        first_.emplace(cell_key, index);
      } else {
        next_[last] = index;
      }
    }
  });
}

}  // namespace sweepwatch::viewer
