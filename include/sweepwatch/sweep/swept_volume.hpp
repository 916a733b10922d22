#pragma once
/// \file
/// A spatio-temporal point cloud resolved to the grid (§3.5): one entry per occupied voxel with
/// the time interval(s) during which it is occupied, each labelled with what occupied it first
/// (a human curve segment or a robot link). The same structure holds human and robot sweeps.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <tsl/robin_map.h>

#include "sweepwatch/sweep/near_robot_mask.hpp"
#include "sweepwatch/sweep/voxel_grid.hpp"

namespace sweepwatch {

/// Hash of a voxel key (the murmur3 finaliser): std::hash of an integer is the identity, which
/// with power-of-two tables would put every voxel of a column into the same buckets.
struct VoxelKeyHash {
  std::size_t operator()(VoxelKey k) const noexcept {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    k *= 0xc4ceb9fe1a85ec53ULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
};

/// Which of `count` (1–64; more are read as 64) equal spans of a path's time (from its start) to
/// keep: bit k for span k.
struct PathSpans {
  std::uint32_t count = 1;
  std::uint64_t kept = 1;
};

/// Decides, per stay of a traced path, whether SweptVolume::add_path adds it: the narrow phase
/// of the check-driven sweep (docs/DESIGN.md 6.3). keep_stay(voxel, t_begin, t_end) may be false
/// only when no answer asked of the volume depends on any interval of that voxel within
/// [t_begin, t_end]; add_path widens a stay's interval by the volume's merge slack (merge gap and
/// touch tolerance) before it asks, so that a dropped stay bridged no gap that mattered.
class StayFilter {
 public:
  virtual ~StayFilter() = default;
  [[nodiscard]] virtual bool keep_stay(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept = 0;
  /// A mask whose NearRobotMask::keeps is exactly this filter's keep_stay, or nullptr: add_path
  /// then judges each stay in line, without a call (docs/DESIGN.md 6.3).
  [[nodiscard]] virtual const NearRobotMask* near_robot_mask() const noexcept { return nullptr; }
  /// An upper bound of the earliest contact time the check finds in any volume that holds a stay
  /// of `voxel` during [t_begin, t_end] (kept by keep_stay), or +∞ when this filter gives none:
  /// what SweptVolume::cut_at_earliest_contact() cuts at (docs/DESIGN.md 6.3, "Earliest contact
  /// first").
  [[nodiscard]] virtual double contact_time(const Eigen::Vector3i& /*voxel*/, double /*t_begin*/, double /*t_end*/) const noexcept {
    return std::numeric_limits<double>::infinity();
  }

 protected:
  StayFilter() = default;
  StayFilter(const StayFilter&) = default;
  StayFilter& operator=(const StayFilter&) = default;
};

/// Seconds on the monitor's clock, and the label of what occupied the voxel at t_begin.
struct OccupancyInterval {
  double t_begin = 0.0;
  double t_end = 0.0;
  std::uint32_t label = 0;
};

/// Voxels with occupancy intervals. Intervals of one voxel that overlap, touch (to within
/// kTouchTolerance_s, so that round-off between a path's stays never splits an interval) or come
/// closer than `merge_gap_s` are merged into one, labelled with the earliest beginning's label
/// (the smaller on a tie): a voxel's list is the same whatever order its intervals arrive in. Sized once (reserve()), then cleared and
/// refilled without allocation.
class SweptVolume {
 public:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  static constexpr double kTouchTolerance_s = 1e-9;

  /// One interval in the per-voxel list; `next` is kNone at the end.
  struct Node {
    OccupancyInterval interval;
    std::uint32_t next = kNone;
  };

  /// `spacing_m` must lie in [kMinGridSpacing_m, kMaxGridSpacing_m] (std::invalid_argument).
  explicit SweptVolume(double spacing_m = kDefaultGridSpacing_m, double merge_gap_s = 0.0);

  [[nodiscard]] double spacing() const noexcept { return spacing_; }
  [[nodiscard]] double merge_gap() const noexcept { return merge_gap_; }

  /// Replaces every interval's [t_begin, t_end] by what `f(t_begin, t_end)` (both by reference)
  /// makes of them, in place, once the volume is filled; t_min()/t_max() follow. For a map onto
  /// another clock that keeps each interval ordered (the closed loop: robot/schedule_clock.hpp).
  template <typename F>
  void retime(F&& f) noexcept {
    t_min_ = std::numeric_limits<double>::infinity();
    t_max_ = -std::numeric_limits<double>::infinity();
    for (Node& n : nodes_) {
      f(n.interval.t_begin, n.interval.t_end);
      t_min_ = std::min(t_min_, n.interval.t_begin);
      t_max_ = std::max(t_max_, n.interval.t_end);
    }
  }

  /// Pre-sizes for this many voxels and intervals so that filling allocates nothing.
  void reserve(std::size_t voxels, std::size_t intervals);
  /// Reserves a dense index of up to `cells` voxels (8 bytes each) for set_dense_box().
  void reserve_dense(std::size_t cells);
  /// From now until clear(), indexes the voxels of the box [lo, hi] (voxel indices, inclusive)
  /// through a dense, generation-stamped array instead of the hash table: a person's sweep fills
  /// its bounding box densely, and an array lookup is far cheaper than a hash probe (and iterates
  /// in fill order). Voxels outside the box still go to the hash table, or with
  /// OutsideDenseBox::Drop are dropped (counted in samples(), stored nowhere: a probe of a few
  /// voxels). Returns false, changing nothing, when the volume is not empty or the box holds more
  /// cells than reserved.
  enum class OutsideDenseBox : std::uint8_t { Hash, Drop };
  bool set_dense_box(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, OutsideDenseBox outside = OutsideDenseBox::Hash) noexcept;
  /// Releases spare capacity (for volumes built once and kept, like a robot task's sweep).
  void shrink_to_fit();
  /// Empties the volume, keeping its memory.
  void clear() noexcept;

  /// Marks the voxel containing p_world occupied during [t_begin, t_end]. Points that are not
  /// finite or outside the grid's range are counted (rejected_samples()) and otherwise ignored.
  void add(const Eigen::Vector3d& p_world, double t_begin, double t_end, std::uint32_t label) noexcept;
  /// A point moving on a straight line from p0 (at t0) to p1 (at t1 ≥ t0): every voxel the line
  /// passes through is occupied while the point is in it, [the instant it enters, the instant it
  /// leaves] (a 3-D DDA, Amanatides & Woo 1987; it steps exactly the voxels between the two ends'
  /// voxels, so it always ends), stretched at both ends by the time the point takes to move half a
  /// grid spacing, at most `max_stretch_s`, within [t0, t1]: the point stands for the body around
  /// it, so that its neighbours' stays join. Only the stays whose stretched interval reaches into
  /// a kept span (to within 1e-6 of [t0, t1]), and that `stays` (when given) keeps, are added (the
  /// others, whole, not at all); the walk starts at the first kept span and ends after the last.
  /// One add() per voxel added in samples(); a path with a non-finite or out-of-range end is
  /// rejected whole.
  void add_path(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double t0, double t1, std::uint32_t label,
                double max_stretch_s, PathSpans spans = PathSpans{}, const StayFilter* stays = nullptr) noexcept;
  /// From now until clear(), add_path keeps the least of `known` (a contact time already found,
  /// or +∞) and StayFilter::contact_time() of the stays it adds (contact_bound()), and adds no
  /// stay that begins more than the merge slack after it: a path's stays begin ever later, so its
  /// walk ends there. The earliest contact the check finds, its voxel, link and body part are then
  /// those of the volume without the cut, for a check against the robot sweep the filter was
  /// prepared with, or one whose earliest contact is `known` (docs/DESIGN.md 6.3, "Earliest contact
  /// first"); how many voxels collide is not: the stays after the cut are missing.
  /// `first_instant`: no stay added from now on begins before it (the window's start; a path that
  /// begins before it turns this off). Once the bound is that instant the contact is then, and a
  /// stay whose contact_time() is that instant names a voxel the check's answer is at or before
  /// in its voxel order (pack_voxel's); from then on no stay of a voxel after the least such one
  /// is added (least_contact_voxel(); docs/DESIGN.md 6.3, "The least voxel at the first instant").
  void cut_at_earliest_contact(double known = std::numeric_limits<double>::infinity(),
                               double first_instant = -std::numeric_limits<double>::infinity()) noexcept {
    cutting_ = true;
    contact_bound_ = known;
    first_instant_ = first_instant;
    least_contact_voxel_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  }
  /// The least contact_time() of the stays added since cut_at_earliest_contact() (+∞: none, or not cutting).
  [[nodiscard]] double contact_bound() const noexcept { return contact_bound_; }
  /// Merge gap + touch tolerance: a stay beginning more than this after contact_bound() is not added.
  [[nodiscard]] double merge_slack() const noexcept { return merge_gap_ + kTouchTolerance_s; }
  /// True when the contact is known to be at the first instant (cut_at_earliest_contact()), with
  /// `v` the least voxel known to meet the robot then: a stay in a voxel after it (pack_voxel's
  /// order: x, then y, then z) is not added. False otherwise.
  [[nodiscard]] bool least_contact_voxel(Eigen::Vector3i& v) const noexcept {
    v = least_contact_voxel_;
    return contact_bound_ <= first_instant_ && least_contact_voxel_.x() != std::numeric_limits<int>::max();
  }
  /// Adds an interval to a voxel directly (tests, other producers), merging like add().
  void add_interval(VoxelKey key, const OccupancyInterval& interval) noexcept;
  /// add_interval() for each of the `count` voxels first, first + x̂, …, in that order (a row of a
  /// robot capsule's voxels): the same volume, with one dense-box test per row when the row lies
  /// in the box.
  void add_row(const Eigen::Vector3i& first, int count, const OccupancyInterval& interval) noexcept;
  /// Appends an interval to a voxel's list as it is, without merging (restoring a saved volume).
  void append_interval(VoxelKey key, const OccupancyInterval& interval);

  /// First node of a voxel's interval list, or kNone when the voxel is free.
  [[nodiscard]] std::uint32_t first(VoxelKey key) const noexcept {
    if (const std::size_t c = dense_index(unpack_voxel(key)); c != kOutside)
      return dense_[c].stamp == generation_ ? dense_voxels_[dense_[c].voxel].head : kNone;
    const auto it = index_.find(key);
    return it == index_.end() ? kNone : it->second;
  }
  [[nodiscard]] const Node& node(std::uint32_t i) const noexcept { return nodes_[i]; }

  [[nodiscard]] std::size_t voxel_count() const noexcept { return index_.size() + dense_voxels_.size(); }
  [[nodiscard]] std::size_t interval_count() const noexcept { return intervals_; }
  /// Interval nodes stored, including those merged into another since (what reserve() must hold).
  [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.size(); }
  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }
  [[nodiscard]] std::size_t rejected_samples() const noexcept { return rejected_; }
  [[nodiscard]] bool empty() const noexcept { return voxel_count() == 0; }
  /// Earliest t_begin and latest t_end over all intervals (0, 0 when empty).
  [[nodiscard]] double t_min() const noexcept { return empty() ? 0.0 : t_min_; }
  [[nodiscard]] double t_max() const noexcept { return empty() ? 0.0 : t_max_; }
  /// Smallest and largest voxel index per axis over all occupied voxels; false when empty.
  bool bounds(Eigen::Vector3i& lo, Eigen::Vector3i& hi) const noexcept {
    lo = lo_;
    hi = hi_;
    return !empty();
  }
  /// Bytes held (hash buckets and interval nodes), for memory budgets.
  [[nodiscard]] std::size_t memory_bytes() const noexcept;

  /// Calls f(VoxelKey, first_node) for every occupied voxel, in unspecified order (the dense
  /// box's voxels in the order they were first filled, then the rest).
  template <typename F>
  void for_each_voxel(F&& f) const {
    for (const DenseVoxel& v : dense_voxels_) f(v.key, v.head);
    if (index_.empty()) return;  // iterating robin_map visits every bucket, even of an empty table
    for (const auto& [key, head] : index_) f(key, head);
  }

 private:
  static constexpr std::size_t kOutside = std::numeric_limits<std::size_t>::max();
  struct DenseCell {
    std::uint32_t stamp = 0;  // == generation_: occupied in this fill
    std::uint32_t voxel = 0;  // its entry in dense_voxels_
  };
  // The box's voxels in fill order, with their interval lists: iterating them (the check, a
  // viewer's capture) reads this array in order instead of the box's cells at random.
  struct DenseVoxel {
    VoxelKey key;
    std::uint32_t head;
  };

  void merge_into(VoxelKey key, const OccupancyInterval& iv) noexcept;
  void add_voxel(const Eigen::Vector3i& v, const OccupancyInterval& iv) noexcept;
  void merge_dense(std::size_t cell, const Eigen::Vector3i& v, const OccupancyInterval& iv, bool merge) noexcept;
  /// merge_dense() without the volume's time range, which the caller keeps.
  void merge_dense_cell(std::size_t cell, const Eigen::Vector3i& v, const OccupancyInterval& iv, bool merge) noexcept;
  /// Merges iv into the list starting at head (or prepends it); returns the node that holds it.
  std::uint32_t merge_list(std::uint32_t& head, const OccupancyInterval& iv) noexcept;
  void grow_bounds(const Eigen::Vector3i& v) noexcept;
  [[nodiscard]] std::size_t dense_index(const Eigen::Vector3i& v) const noexcept {
    const Eigen::Vector3i d = v - dense_lo_;
    if ((d.array() < 0).any() || (d.array() >= dense_dims_.array()).any()) return kOutside;
    return box_index(d, dense_dims_);
  }

  double spacing_;
  double inv_spacing_;
  double merge_gap_;
  tsl::robin_map<VoxelKey, std::uint32_t, VoxelKeyHash> index_;
  std::vector<Node> nodes_;  // a node merged into another stays here, in no list
  std::size_t intervals_ = 0;  // nodes in lists
  // Direct-mapped cache in front of the hash table: neighbouring stays (along a path, and of the
  // next path) mostly land in voxels seen a moment ago, and find their interval here.
  struct CacheSlot {
    VoxelKey key = 0;
    std::uint32_t node = kNone;
  };
  static constexpr std::size_t kCacheSlots = 4096;
  std::vector<CacheSlot> cache_ = std::vector<CacheSlot>(kCacheSlots);
  CacheSlot& cache_slot(VoxelKey key) noexcept { return cache_[(key * 0x9E3779B97F4A7C15ULL) >> 52]; }  // top 12 bits
  std::vector<DenseCell> dense_;
  std::vector<DenseVoxel> dense_voxels_;
  std::uint32_t generation_ = 1;
  Eigen::Vector3i dense_lo_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i dense_dims_ = Eigen::Vector3i::Zero();  // zero: no dense box (every voxel hashes)
  bool drop_outside_dense_ = false;
  std::size_t samples_ = 0;
  std::size_t rejected_ = 0;
  Eigen::Vector3i lo_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector3i hi_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  double t_min_ = std::numeric_limits<double>::infinity();
  double t_max_ = -std::numeric_limits<double>::infinity();
  bool cutting_ = false;
  double contact_bound_ = std::numeric_limits<double>::infinity();
  double first_instant_ = -std::numeric_limits<double>::infinity();
  Eigen::Vector3i least_contact_voxel_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
};

/// Whether voxel a comes after voxel b in pack_voxel's order (x, then y, then z): the check's
/// tie-break between voxels.
[[nodiscard]] inline bool voxel_after(const Eigen::Vector3i& a, const Eigen::Vector3i& b) noexcept {
  if (a.x() != b.x()) return a.x() > b.x();
  if (a.y() != b.y()) return a.y() > b.y();
  return a.z() > b.z();
}

}  // namespace sweepwatch
