#include "sweepwatch/sweep/swept_volume.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sweepwatch {

SweptVolume::SweptVolume(double spacing_m, double merge_gap_s) : spacing_(spacing_m), merge_gap_(merge_gap_s) {
  if (!(spacing_m >= kMinGridSpacing_m - 1e-12 && spacing_m <= kMaxGridSpacing_m + 1e-12))
    throw std::invalid_argument("grid spacing " + std::to_string(spacing_m) + " m outside 0.005-0.050 m");
  if (!(merge_gap_s >= 0.0) || !std::isfinite(merge_gap_s)) throw std::invalid_argument("merge gap must be >= 0 s");
}

void SweptVolume::reserve(std::size_t voxels, std::size_t intervals) {
  index_.reserve(voxels);
  nodes_.reserve(intervals);
}

void SweptVolume::shrink_to_fit() {
  nodes_.shrink_to_fit();
  index_.rehash(0);
}

void SweptVolume::clear() noexcept {
  index_.clear();
  nodes_.clear();
  std::fill(cache_.begin(), cache_.end(), CacheSlot{});
  samples_ = 0;
  rejected_ = 0;
  lo_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  hi_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  t_min_ = std::numeric_limits<double>::infinity();
  t_max_ = -std::numeric_limits<double>::infinity();
}

void SweptVolume::add(const Eigen::Vector3d& p, double t_begin, double t_end, std::uint32_t label) noexcept {
  VoxelKey key = 0;
  if (!voxel_of(p, spacing_, key) || !std::isfinite(t_begin) || !std::isfinite(t_end)) {
    ++rejected_;
    return;
  }
  ++samples_;
  merge_into(key, {t_begin, t_end, label});
}

void SweptVolume::add_interval(VoxelKey key, const OccupancyInterval& iv) noexcept { merge_into(key, iv); }

void SweptVolume::append_interval(VoxelKey key, const OccupancyInterval& iv) {
  t_min_ = std::min(t_min_, iv.t_begin);
  t_max_ = std::max(t_max_, iv.t_end);
  const auto [it, inserted] = index_.try_emplace(key, kNone);
  if (inserted) grow_bounds(key);
  nodes_.push_back({iv, it->second});
  it.value() = static_cast<std::uint32_t>(nodes_.size() - 1);
}

void SweptVolume::merge_into(VoxelKey key, const OccupancyInterval& iv) noexcept {
  t_min_ = std::min(t_min_, iv.t_begin);
  t_max_ = std::max(t_max_, iv.t_end);
  const double gap = merge_gap_ + kTouchTolerance_s;
  CacheSlot& slot = cache_[(key * 0x9E3779B97F4A7C15ULL) >> 52];  // top 12 bits: 4096 slots
  if (slot.node != kNone && slot.key == key) {  // fast path: this voxel was filled a moment ago
    OccupancyInterval& cur = nodes_[slot.node].interval;
    if (iv.t_begin <= cur.t_end + gap && cur.t_begin <= iv.t_end + gap && iv.t_begin >= cur.t_begin) {
      cur.t_end = std::max(cur.t_end, iv.t_end);
      return;
    }
  }
  slot.key = key;
  auto [it, inserted] = index_.try_emplace(key, kNone);
  if (inserted) {
    grow_bounds(key);
  } else {
    for (std::uint32_t i = it->second; i != kNone; i = nodes_[i].next) {
      OccupancyInterval& cur = nodes_[i].interval;
      if (iv.t_begin <= cur.t_end + gap && cur.t_begin <= iv.t_end + gap) {
        if (iv.t_begin < cur.t_begin) {
          cur.t_begin = iv.t_begin;
          cur.label = iv.label;
        }
        cur.t_end = std::max(cur.t_end, iv.t_end);
        slot.node = i;
        return;
      }
    }
  }
  nodes_.push_back({iv, it->second});
  it.value() = static_cast<std::uint32_t>(nodes_.size() - 1);
  slot.node = it.value();
}

void SweptVolume::grow_bounds(VoxelKey key) noexcept {
  const Eigen::Vector3i v = unpack_voxel(key);
  lo_ = lo_.cwiseMin(v);
  hi_ = hi_.cwiseMax(v);
}

std::size_t SweptVolume::memory_bytes() const noexcept {
  // A tsl::robin_map bucket holds an int16 probe distance, a flag and the 8-aligned
  // pair<uint64, uint32>: 24 bytes.
  constexpr std::size_t kBucketBytes = 24;
  return index_.bucket_count() * kBucketBytes + nodes_.capacity() * sizeof(Node);
}

}  // namespace sweepwatch
