#include "sweepwatch/sweep/swept_volume.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sweepwatch {

SweptVolume::SweptVolume(double spacing_m, double merge_gap_s) : spacing_(spacing_m), inv_spacing_(1.0 / spacing_m), merge_gap_(merge_gap_s) {
  if (!(spacing_m >= kMinGridSpacing_m - 1e-12 && spacing_m <= kMaxGridSpacing_m + 1e-12))
    throw std::invalid_argument("grid spacing " + std::to_string(spacing_m) + " m outside 0.005-0.050 m");
  if (!(merge_gap_s >= 0.0) || !std::isfinite(merge_gap_s)) throw std::invalid_argument("merge gap must be >= 0 s");
}

namespace {

// floor() for |x| within the voxel index range, without a libm call (x86-64's baseline has no
// SSE4.1 round instruction). Gives exactly std::floor's value there.
inline int floor_to_int(double x) noexcept {
  const auto i = static_cast<int>(x);
  return i - static_cast<int>(x < static_cast<double>(i));
}

}  // namespace

void SweptVolume::reserve(std::size_t voxels, std::size_t intervals) {
  index_.reserve(voxels);
  nodes_.reserve(intervals);
  dense_voxels_.reserve(voxels);
}

void SweptVolume::reserve_dense(std::size_t cells) {
  if (cells > dense_.size()) dense_.resize(cells);
}

bool SweptVolume::set_dense_box(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, OutsideDenseBox outside) noexcept {
  if (!empty() || (hi.array() < lo.array()).any()) return false;
  const Eigen::Vector3i dims = hi - lo + Eigen::Vector3i::Ones();
  const double cells = static_cast<double>(dims.x()) * static_cast<double>(dims.y()) * static_cast<double>(dims.z());
  if (cells > static_cast<double>(dense_.size())) return false;
  dense_lo_ = lo;
  dense_dims_ = dims;
  drop_outside_dense_ = outside == OutsideDenseBox::Drop;
  return true;
}

void SweptVolume::shrink_to_fit() {
  nodes_.shrink_to_fit();
  dense_voxels_.shrink_to_fit();
  // The table's bucket count is a power of two: rehashing (which rebuilds the whole table) frees
  // anything only when half as many buckets would hold its voxels.
  if (static_cast<double>(index_.size()) <= static_cast<double>(index_.max_load_factor()) * static_cast<double>(index_.bucket_count() / 2))
    index_.rehash(0);
}

void SweptVolume::clear() noexcept {
  if (!index_.empty()) index_.clear();  // robin_map's clear visits every bucket, even of an empty table
  nodes_.clear();
  intervals_ = 0;
  std::fill(cache_.begin(), cache_.end(), CacheSlot{});
  dense_voxels_.clear();
  dense_dims_ = Eigen::Vector3i::Zero();
  drop_outside_dense_ = false;
  if (++generation_ == 0) {  // wrapped: no stamp may look current
    for (DenseCell& c : dense_) c.stamp = 0;
    generation_ = 1;
  }
  samples_ = 0;
  rejected_ = 0;
  lo_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  hi_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  t_min_ = std::numeric_limits<double>::infinity();
  t_max_ = -std::numeric_limits<double>::infinity();
  cutting_ = false;
  contact_bound_ = std::numeric_limits<double>::infinity();
  first_instant_ = -std::numeric_limits<double>::infinity();
  least_contact_voxel_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
}

void SweptVolume::add(const Eigen::Vector3d& p, double t_begin, double t_end, std::uint32_t label) noexcept {
  const double x = p.x() * inv_spacing_;
  const double y = p.y() * inv_spacing_;
  const double z = p.z() * inv_spacing_;
  constexpr auto lim = static_cast<double>(kVoxelIndexLimit);
  if (!(std::abs(x) <= lim && std::abs(y) <= lim && std::abs(z) <= lim) || !std::isfinite(t_begin) || !std::isfinite(t_end)) {
    ++rejected_;  // also NaN
    return;
  }
  add_voxel(Eigen::Vector3i(floor_to_int(x), floor_to_int(y), floor_to_int(z)), {t_begin, t_end, label});  // = voxel_of()
}

void SweptVolume::add_voxel(const Eigen::Vector3i& v, const OccupancyInterval& iv) noexcept {
  ++samples_;
  if (const std::size_t c = dense_index(v); c != kOutside) {
    merge_dense(c, v, iv, true);
    return;
  }
  if (drop_outside_dense_) return;
  merge_into(pack_voxel(v.x(), v.y(), v.z()), iv);
}

void SweptVolume::add_path(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double t0, double t1, std::uint32_t label,
                           double max_stretch_s, PathSpans spans, const StayFilter* stays) noexcept {
  const Eigen::Vector3d x0 = p0 * inv_spacing_;
  const Eigen::Vector3d x1 = p1 * inv_spacing_;
  constexpr auto lim = static_cast<double>(kVoxelIndexLimit);
  if (!((x0.array().abs() <= lim).all() && (x1.array().abs() <= lim).all()) || !std::isfinite(t0) || !std::isfinite(t1) || !(t1 >= t0)) {
    ++rejected_;  // also NaN
    return;
  }
  // The least voxel at the first instant (least_contact_voxel()): a stay that begins by the cut is
  // entered by the cut + the stretch (at most max_stretch_s), at u ≤ u_cut, in a voxel whose index
  // is at least the floor of the line's there, less one (entered through its upper face); when
  // that corner of the line's part before u_cut comes after the least voxel, so does every voxel
  // the walk would add.
  if (t0 < first_instant_) first_instant_ = -std::numeric_limits<double>::infinity();  // not the promise: no such cut
  if (Eigen::Vector3i least; least_contact_voxel(least)) {
    const double u_cut = t1 > t0 ? std::min((contact_bound_ + merge_slack() + max_stretch_s - t0) / (t1 - t0) + 1e-6, 1.0) : 1.0;
    const Eigen::Vector3d low = x0.cwiseMin(x0 + std::max(u_cut, 0.0) * (x1 - x0));
    if (voxel_after(Eigen::Vector3i(floor_to_int(low.x()) - 1, floor_to_int(low.y()) - 1, floor_to_int(low.z()) - 1), least)) return;
  }
  const Eigen::Vector3i first(floor_to_int(x0.x()), floor_to_int(x0.y()), floor_to_int(x0.z()));  // = voxel_of(p0)
  const Eigen::Vector3i end(floor_to_int(x1.x()), floor_to_int(x1.y()), floor_to_int(x1.z()));
  // Per axis: the faces the line crosses (faces[a], towards the end voxel), the direction, and
  // crossing(a, k), the line parameter u ∈ [0, 1] at which it crosses its k-th face, each in
  // closed form so that the walk can start at any crossing and step exactly as from the start.
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::array<int, 3> faces{}, step{};
  std::array<double, 3> face0{}, inv_d{};
  for (int a = 0; a < 3; ++a) {
    faces[a] = std::abs(end[a] - first[a]);
    step[a] = end[a] > first[a] ? 1 : -1;
    face0[a] = static_cast<double>(step[a] > 0 ? first[a] + 1 : first[a]);
    inv_d[a] = faces[a] > 0 ? 1.0 / (x1[a] - x0[a]) : 0.0;
  }
  const auto crossing = [&](int a, int k) { return (face0[a] + static_cast<double>(step[a] * k) - x0[a]) * inv_d[a]; };
  const double span = t1 - t0;
  const double travel = (x1 - x0).norm();  // in grid spacings
  const double stretch = travel > 0.0 ? std::min(0.5 * span / travel, max_stretch_s) : 0.0;
  spans.count = std::clamp<std::uint32_t>(spans.count, 1, 64);
  const std::uint64_t all = spans.count == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << spans.count) - 1;
  spans.kept &= all;
  const double stretch_u = span > 0.0 ? stretch / span : 0.0;
  const double slack = merge_gap_ + kTouchTolerance_s;
  if (spans.kept == 0) return;
  // Stays that end before u_from or begin after u_to (stretched) reach no kept span: the walk
  // starts at the first crossing not before u_from and stops past u_to (1e-6 of the line's
  // parameter to spare for round-off).
  constexpr double kSpare = 1e-6;
  const auto lowest = static_cast<double>(std::countr_zero(spans.kept));
  const auto highest = static_cast<double>(63 - std::countl_zero(spans.kept));
  const double u_from = lowest / spans.count - stretch_u - kSpare;
  const double u_to = (highest + 1.0) / spans.count + stretch_u + kSpare;
  // Cut (cut_at_earliest_contact()): the walk's first voxel is the one the line is in at u_from,
  // entered at most √3 spacings of the line before it; when even that stay, stretched, begins
  // past the cut, so does every later one, and the walk is not set up.
  constexpr double kSqrt3 = 1.7320508075688772;
  if (travel > 0.0 && t0 + (u_from - kSqrt3 / travel - kSpare) * span - stretch > contact_bound_ + slack) return;
  // The walk's state where it starts: per axis the faces crossed before u_from (crossed[a]) and
  // the next crossing, the voxel there, and u, the last crossing before u_from (0 at the start).
  std::array<int, 3> crossed{};
  std::array<double, 3> next{};
  double u = 0.0;
  for (int a = 0; a < 3; ++a) {
    int k = 0;
    if (u_from > 0.0 && faces[a] > 0) {
      const double guess = std::ceil(u_from * std::abs(x1[a] - x0[a]) - (face0[a] - x0[a]) * step[a]);
      k = static_cast<int>(std::clamp(guess, 0.0, static_cast<double>(faces[a])));
      while (k > 0 && crossing(a, k - 1) >= u_from) --k;
      while (k < faces[a] && crossing(a, k) < u_from) ++k;
      if (k > 0) u = std::max(u, crossing(a, k - 1));
    }
    crossed[a] = k;
    next[a] = k < faces[a] ? crossing(a, k) : kNever;
  }
  u = std::min(u, 1.0);
  Eigen::Vector3i v = first;
  for (int a = 0; a < 3; ++a) v[a] += step[a] * crossed[a];
  // With the kept spans one run [lowest, highest], every stay walked from u_from to u_to reaches
  // it (to within kSpare); with gaps between kept spans, a stay is tested against the mask.
  const auto run = static_cast<int>(highest - lowest) + 1;
  const bool one_run = (spans.kept >> static_cast<int>(lowest)) == (run == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << run) - 1);
  const auto count = static_cast<double>(spans.count);
  // The narrow phase in line when the filter has a NearRobotMask (docs/DESIGN.md 6.3, "The
  // narrow phase"): the voxel's index into its mask stepped with the walk (±1, ±size_x,
  // ±size_x·size_y a crossing; exact integers, read only while the voxel is inside the mask).
  const NearRobotMask* near = stays != nullptr ? stays->near_robot_mask() : nullptr;
  const std::int64_t sx = near != nullptr ? near->size.x() : 0, sxy = near != nullptr ? sx * near->size.y() : 0;
  const std::array<std::int64_t, 3> bit_step{step[0], step[1] * sx, step[2] * sxy};
  const Eigen::Vector3i m0 = near != nullptr ? Eigen::Vector3i(v - near->origin) : Eigen::Vector3i::Zero();
  std::int64_t bit = m0.x() + sx * m0.y() + sxy * m0.z();
  // Earliest contact first (cut_at_earliest_contact()): no stay beginning more than the slack
  // after the bound is added, and a kept stay that begins before it asks the filter for a lower
  // one (+∞ when not cutting: nothing is cut, nothing asked). Held in a local
  // (add_voxel writes the volume) and stored back when the walk ends.
  const bool probe = cutting_ && stays != nullptr;
  double bound = contact_bound_;
  // The least voxel at the first instant (least_contact_voxel()), held in a local as the bound is.
  const double first_instant = first_instant_;
  Eigen::Vector3i least = least_contact_voxel_;
  // The voxel v from u_enter to u_leave (of the line's parameter), if its stretched stay reaches a
  // kept span; false once it begins past the cut (every later stay of the path does too), or
  // comes after the least voxel at the first instant with x no longer falling (every later one does too).
  const auto stay = [&](double u_enter, double u_leave, double enter, double leave) {
    const double t_begin = std::max(t0, enter - stretch), t_end = std::min(t1, leave + stretch);
    if (t_begin > bound + slack) return false;
    const bool at_first_instant = bound <= first_instant;  // the contact is then
    if (at_first_instant && voxel_after(v, least)) return v.x() <= least.x() || (step[0] < 0 && crossed[0] < faces[0]);
    if (!one_run) {
      const auto span_of = [&](double w) { return static_cast<std::uint32_t>(std::clamp(std::floor(w * count), 0.0, count - 1.0)); };
      const std::uint32_t k0 = span_of(u_enter - stretch_u), k1 = span_of(u_leave + stretch_u);
      const std::uint64_t reach = (k1 >= 63 ? ~std::uint64_t{0} : (std::uint64_t{1} << (k1 + 1)) - 1) & ~((std::uint64_t{1} << k0) - 1);
      if ((spans.kept & reach) == 0) return true;
    }
    if (near != nullptr) {
      if (!near->keeps(v, static_cast<std::size_t>(bit), t_begin - slack, t_end + slack)) return true;
    } else if (stays != nullptr && !stays->keep_stay(v, t_begin - slack, t_end + slack)) {
      return true;
    }
    if (probe && (t_begin < bound || (at_first_instant && voxel_after(least, v)))) {
      const double contact = stays->contact_time(v, t_begin, t_end);
      bound = std::min(bound, contact);
      if (contact <= first_instant && voxel_after(least, v)) least = v;  // a contact at the first instant, in v
    }
    add_voxel(v, {t_begin, t_end, label});  // the interval built only for a kept stay
    return true;
  };
  while (u <= u_to) {
    // The axis whose face comes first, the lowest on a tie (without branches: which axis it is
    // follows no pattern a predictor could learn).
    const int a01 = next[1] < next[0] ? 1 : 0;
    const int a = next[2] < std::min(next[0], next[1]) ? 2 : a01;
    const bool last = next[a] == kNever;  // the end voxel, to the end
    const double leave = last ? 1.0 : std::clamp(next[a], u, 1.0);
    if (!stay(u, leave, t0 + u * span, leave == 1.0 ? t1 : t0 + leave * span) || last) break;  // one call: inlined
    u = leave;
    v[a] += step[a];
    bit += bit_step[a];
    next[a] = ++crossed[a] == faces[a] ? kNever : crossing(a, crossed[a]);
  }
  contact_bound_ = bound;
  least_contact_voxel_ = least;
}

void SweptVolume::add_interval(VoxelKey key, const OccupancyInterval& iv) noexcept {
  const Eigen::Vector3i v = unpack_voxel(key);
  if (const std::size_t c = dense_index(v); c != kOutside) {
    merge_dense(c, v, iv, true);
    return;
  }
  if (drop_outside_dense_) return;
  merge_into(key, iv);
}

void SweptVolume::append_interval(VoxelKey key, const OccupancyInterval& iv) {
  const Eigen::Vector3i v = unpack_voxel(key);
  if (const std::size_t c = dense_index(v); c != kOutside) {
    merge_dense(c, v, iv, false);
    return;
  }
  t_min_ = std::min(t_min_, iv.t_begin);
  t_max_ = std::max(t_max_, iv.t_end);
  const auto [it, inserted] = index_.try_emplace(key, kNone);
  if (inserted) grow_bounds(v);
  nodes_.push_back({iv, it->second});
  ++intervals_;
  it.value() = static_cast<std::uint32_t>(nodes_.size() - 1);
  if (CacheSlot& slot = cache_slot(key); slot.key == key) slot.node = it->second;  // the new head
}

namespace {

// Grows `into` to hold `iv`; the label is that of the earlier beginning, the smaller on a tie, so
// that the merged list does not depend on the order intervals arrive in.
void absorb(OccupancyInterval& into, const OccupancyInterval& iv) noexcept {
  if (iv.t_begin < into.t_begin || (iv.t_begin == into.t_begin && iv.label < into.label)) {
    into.t_begin = iv.t_begin;
    into.label = iv.label;
  }
  into.t_end = std::max(into.t_end, iv.t_end);
}

}  // namespace

std::uint32_t SweptVolume::merge_list(std::uint32_t& head, const OccupancyInterval& iv) noexcept {
  const double gap = merge_gap_ + kTouchTolerance_s;
  const auto meet = [gap](const OccupancyInterval& a, const OccupancyInterval& b) {
    return a.t_begin <= b.t_end + gap && b.t_begin <= a.t_end + gap;
  };
  std::uint32_t hit = head;
  while (hit != kNone && !meet(iv, nodes_[hit].interval)) hit = nodes_[hit].next;
  if (hit == kNone) {
    nodes_.push_back({iv, head});
    ++intervals_;
    head = static_cast<std::uint32_t>(nodes_.size() - 1);
    return head;
  }
  absorb(nodes_[hit].interval, iv);
  // The grown interval may now meet others of the list: they join it (and leave the list), so a
  // voxel's list is always the union of what it was given, whatever the order.
  for (bool grew = true; grew;) {
    grew = false;
    for (std::uint32_t* link = &head; *link != kNone;) {
      const std::uint32_t j = *link;
      if (j != hit && meet(nodes_[j].interval, nodes_[hit].interval)) {
        absorb(nodes_[hit].interval, nodes_[j].interval);
        *link = nodes_[j].next;
        --intervals_;
        grew = true;
      } else {
        link = &nodes_[j].next;
      }
    }
  }
  return hit;
}

inline void SweptVolume::merge_dense_cell(std::size_t c, const Eigen::Vector3i& v, const OccupancyInterval& iv, bool merge) noexcept {
  DenseCell& cell = dense_[c];
  if (cell.stamp != generation_) {
    cell.stamp = generation_;
    cell.voxel = static_cast<std::uint32_t>(dense_voxels_.size());
    dense_voxels_.push_back({pack_voxel(v.x(), v.y(), v.z()), kNone});
    grow_bounds(v);
  }
  std::uint32_t& head = dense_voxels_[cell.voxel].head;
  if (merge) {
    // Most voxels hold one interval, which a path's next stay there meets: absorbing it is all
    // that merge_list() would do.
    if (head != kNone && nodes_[head].next == kNone) {
      OccupancyInterval& only = nodes_[head].interval;
      const double gap = merge_gap_ + kTouchTolerance_s;
      if (iv.t_begin <= only.t_end + gap && only.t_begin <= iv.t_end + gap) {
        absorb(only, iv);
        return;
      }
    }
    merge_list(head, iv);
  } else {
    nodes_.push_back({iv, head});
    ++intervals_;
    head = static_cast<std::uint32_t>(nodes_.size() - 1);
  }
}

void SweptVolume::merge_dense(std::size_t c, const Eigen::Vector3i& v, const OccupancyInterval& iv, bool merge) noexcept {
  t_min_ = std::min(t_min_, iv.t_begin);
  t_max_ = std::max(t_max_, iv.t_end);
  merge_dense_cell(c, v, iv, merge);
}

void SweptVolume::add_row(const Eigen::Vector3i& first, int count, const OccupancyInterval& iv) noexcept {
  if (count <= 0) return;
  const Eigen::Vector3i last(first.x() + count - 1, first.y(), first.z());
  const std::size_t c0 = dense_index(first);
  if (c0 == kOutside || dense_index(last) == kOutside) {
    for (Eigen::Vector3i v = first; v.x() <= last.x(); ++v.x()) add_interval(pack_voxel(v.x(), v.y(), v.z()), iv);
    return;
  }
  t_min_ = std::min(t_min_, iv.t_begin);
  t_max_ = std::max(t_max_, iv.t_end);
  Eigen::Vector3i v = first;
  for (int n = 0; n < count; ++n, ++v.x()) merge_dense_cell(c0 + static_cast<std::size_t>(n), v, iv, true);  // x is the box's fastest axis
}

void SweptVolume::merge_into(VoxelKey key, const OccupancyInterval& iv) noexcept {
  t_min_ = std::min(t_min_, iv.t_begin);
  t_max_ = std::max(t_max_, iv.t_end);
  const double gap = merge_gap_ + kTouchTolerance_s;
  CacheSlot& slot = cache_slot(key);
  if (slot.node != kNone && slot.key == key) {
    // Fast path: this voxel was filled a moment ago and slot.node is its list's head, the node
    // merge_list() would try first; when it is the list's only node, extending it here is
    // exactly what merge_list() would do.
    OccupancyInterval& cur = nodes_[slot.node].interval;
    if (nodes_[slot.node].next == kNone && iv.t_begin <= cur.t_end + gap && cur.t_begin <= iv.t_end + gap &&
        (iv.t_begin > cur.t_begin || (iv.t_begin == cur.t_begin && iv.label >= cur.label))) {
      cur.t_end = std::max(cur.t_end, iv.t_end);
      return;
    }
  }
  slot.key = key;
  auto [it, inserted] = index_.try_emplace(key, kNone);
  if (inserted) grow_bounds(unpack_voxel(key));
  std::uint32_t head = it->second;
  merge_list(head, iv);
  it.value() = head;
  slot.node = head;
}

void SweptVolume::grow_bounds(const Eigen::Vector3i& v) noexcept {
  lo_ = lo_.cwiseMin(v);
  hi_ = hi_.cwiseMax(v);
}

std::size_t SweptVolume::memory_bytes() const noexcept {
  // A tsl::robin_map bucket holds an int16 probe distance, a flag and the 8-aligned
  // pair<uint64, uint32>: 24 bytes.
  constexpr std::size_t kBucketBytes = 24;
  return index_.bucket_count() * kBucketBytes + nodes_.capacity() * sizeof(Node) + dense_.capacity() * sizeof(DenseCell) +
         dense_voxels_.capacity() * sizeof(DenseVoxel);
}

}  // namespace sweepwatch
