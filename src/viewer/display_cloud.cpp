#include "sweepwatch/viewer/display_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sweepwatch::viewer {
namespace {

constexpr float kDeadBegin = std::numeric_limits<float>::infinity();  // an entry absorbed into another

bool dead(const DisplayCell& c) noexcept { return c.t_begin == kDeadBegin; }

bool overlaps(const DisplayCell& a, const DisplayCell& b, float gap) noexcept {
  return a.t_begin <= b.t_end + gap && a.t_end + gap >= b.t_begin;
}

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
  dead_ = 0;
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
      const std::uint32_t head_entry = it == first_.end() ? SweptVolume::kNone : it->second;
      std::uint32_t e = head_entry;
      std::uint32_t last = SweptVolume::kNone;
      for (; e != SweptVolume::kNone; last = e, e = next_[e])
        if (!dead(out.cells[e]) && overlaps(c, out.cells[e], gap)) break;
      if (e != SweptVolume::kNone) {
        // Merged; the grown entry may now reach others of the cell: absorb them until none does.
        DisplayCell& d = out.cells[e];
        d.t_begin = std::min(d.t_begin, c.t_begin);
        d.t_end = std::max(d.t_end, c.t_end);
        for (bool grew = true; grew;) {
          grew = false;
          for (std::uint32_t o = head_entry; o != SweptVolume::kNone; o = next_[o]) {
            DisplayCell& other = out.cells[o];
            if (o == e || dead(other) || !overlaps(other, d, gap)) continue;
            d.t_begin = std::min(d.t_begin, other.t_begin);
            d.t_end = std::max(d.t_end, other.t_end);
            other.t_begin = kDeadBegin;
            grew = true;
            ++dead_;
          }
        }
        continue;
      }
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
  if (dead_ > 0) out.cells.erase(std::remove_if(out.cells.begin(), out.cells.end(), dead), out.cells.end());
}

}  // namespace sweepwatch::viewer
