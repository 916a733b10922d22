#include "sweepwatch/sweep/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sweepwatch {
namespace {

std::uint32_t samples_for(double length, double spacing) noexcept {
  // floor(length / spacing) + 1 intervals: each strictly shorter than the spacing, so that round-off
  // cannot put two neighbouring samples on either side of a voxel they both miss.
  return static_cast<std::uint32_t>(std::floor(length / spacing)) + 2;
}

// The box of four points over [t_begin, t_end]: a patch's or tile's corners (a triangle repeats one).
SpaceTimeBox box_of4(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r, const Eigen::Vector3d& w,
                     double t_begin, double t_end) noexcept {
  return {p.cwiseMin(q).cwiseMin(r.cwiseMin(w)), p.cwiseMax(q).cwiseMax(r.cwiseMax(w)), t_begin, t_end};
}

// Whether a filter (if any) keeps the primitive spanned by these points during [t_begin, t_end].
bool kept(const SweepFilter* filter, const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
          const Eigen::Vector3d& w, double t_begin, double t_end) noexcept {
  return filter == nullptr || filter->keep(box_of4(p, q, r, w, t_begin, t_end));
}

// Samples the tile [is0, is1) × [iv0, iv1) of a patch's grid if the filter keeps it, splitting it
// while it is larger than `tile` samples a side. A tile of a bilinear patch is the bilinear patch
// between its four corner samples, so it lies in their convex hull; its rows occupy
// [t_begin of its first row, t_end of its last].
template <typename Sink>
void sample_patch_tiles(const PatchGrid& g, const SweepFilter& f, std::uint32_t tile, std::uint32_t is0, std::uint32_t is1,
                        std::uint32_t iv0, std::uint32_t iv1, Sink& sink) noexcept {
  const PatchGrid::Row first = g.row(iv0);
  const PatchGrid::Row last = g.row(iv1 - 1);
  if (!f.keep(box_of4(g.point(first, is0), g.point(first, is1 - 1), g.point(last, is0), g.point(last, is1 - 1), first.t_begin,
                      last.t_end)))
    return;
  if (is1 - is0 <= tile && iv1 - iv0 <= tile) {
    g.sample(is0, is1, iv0, iv1, sink);
  } else if (is1 - is0 >= iv1 - iv0) {
    const std::uint32_t mid = is0 + (is1 - is0) / 2;
    sample_patch_tiles(g, f, tile, is0, mid, iv0, iv1, sink);
    sample_patch_tiles(g, f, tile, mid, is1, iv0, iv1, sink);
  } else {
    const std::uint32_t mid = iv0 + (iv1 - iv0) / 2;
    sample_patch_tiles(g, f, tile, is0, is1, iv0, mid, sink);
    sample_patch_tiles(g, f, tile, is0, is1, mid, iv1, sink);
  }
}

// The samples of a ring of n_s ≥ 2 whose s = is / (n_s − 1) lies in [sigma0, sigma1), the sample
// at s = 1 left to the next wedge (WedgeGrid). Adjacent tiles compute their common bound alike, so
// every sample falls in exactly one.
void ring_columns(std::uint32_t n_s, double sigma0, double sigma1, std::uint32_t& is0, std::uint32_t& is1) noexcept {
  const double last = static_cast<double>(n_s - 1);
  is0 = sigma0 == 0.0 ? 0 : static_cast<std::uint32_t>(std::ceil(sigma0 * last));
  is1 = sigma1 == 1.0 ? n_s - 1 : static_cast<std::uint32_t>(std::ceil(sigma1 * last));
}

// The box of the wedge block rings [il0, il1) × s in [sigma0, sigma1] × time rows [iv0, iv1): the
// eight corners of a multilinear map, over the rows' occupancy.
SpaceTimeBox wedge_block_box(const WedgeGrid& g, std::uint32_t il0, std::uint32_t il1, double sigma0, double sigma1,
                             std::uint32_t iv0, std::uint32_t iv1) noexcept {
  const WedgeGrid::Slice first = g.slice(iv0);
  const WedgeGrid::Slice last = g.slice(iv1 - 1);
  const double l0 = g.lambda(il0), l1 = g.lambda(il1 - 1);
  SpaceTimeBox box = box_of4(WedgeGrid::point(first, l0, sigma0), WedgeGrid::point(first, l0, sigma1), WedgeGrid::point(first, l1, sigma0),
                             WedgeGrid::point(first, l1, sigma1), first.when.t_begin, last.when.t_end);
  const SpaceTimeBox later = box_of4(WedgeGrid::point(last, l0, sigma0), WedgeGrid::point(last, l0, sigma1),
                                     WedgeGrid::point(last, l1, sigma0), WedgeGrid::point(last, l1, sigma1), 0.0, 0.0);
  box.lo = box.lo.cwiseMin(later.lo);
  box.hi = box.hi.cwiseMax(later.hi);
  return box;
}

// As sample_patch_tiles for a wedge: a block holds time rows [iv0, iv1), rings [il0, il1) and in
// each ring the samples with s in [sigma0, sigma1); kept blocks larger than `tile` samples a side
// are split along their longest side.
template <typename Sink>
void sample_wedge_tiles(const WedgeGrid& g, const SweepFilter& f, std::uint32_t tile, std::uint32_t il0, std::uint32_t il1,
                        double sigma0, double sigma1, std::uint32_t iv0, std::uint32_t iv1, Sink& sink) noexcept {
  if (!f.keep(wedge_block_box(g, il0, il1, sigma0, sigma1, iv0, iv1))) return;
  const double widest = (sigma1 - sigma0) * static_cast<double>(g.ring_samples(il1 - 1));
  const std::uint32_t rings = il1 - il0, rows = iv1 - iv0;
  if (rings <= tile && rows <= tile && widest <= static_cast<double>(tile)) {
    for (std::uint32_t iv = iv0; iv < iv1; ++iv) {
      const WedgeGrid::Slice w = g.slice(iv);
      for (std::uint32_t il = il0; il < il1; ++il) {
        const double lam = g.lambda(il);
        const std::uint32_t n_s = g.ring_samples(il);
        std::uint32_t is0 = 0, is1 = 0;
        ring_columns(n_s, sigma0, sigma1, is0, is1);
        for (std::uint32_t is = is0; is < is1; ++is)
          sink(PatchSample{WedgeGrid::point(w, lam, static_cast<double>(is) / static_cast<double>(n_s - 1)), w.when.t, w.when.t_begin,
                           w.when.t_end});
      }
    }
  } else if (widest >= static_cast<double>(rings) && widest >= static_cast<double>(rows)) {
    const double mid = 0.5 * (sigma0 + sigma1);
    sample_wedge_tiles(g, f, tile, il0, il1, sigma0, mid, iv0, iv1, sink);
    sample_wedge_tiles(g, f, tile, il0, il1, mid, sigma1, iv0, iv1, sink);
  } else if (rings >= rows) {
    const std::uint32_t mid = il0 + rings / 2;
    sample_wedge_tiles(g, f, tile, il0, mid, sigma0, sigma1, iv0, iv1, sink);
    sample_wedge_tiles(g, f, tile, mid, il1, sigma0, sigma1, iv0, iv1, sink);
  } else {
    const std::uint32_t mid = iv0 + rows / 2;
    sample_wedge_tiles(g, f, tile, il0, il1, sigma0, sigma1, iv0, mid, sink);
    sample_wedge_tiles(g, f, tile, il0, il1, sigma0, sigma1, mid, iv1, sink);
  }
}

// The rows of a patch or wedge over [t0, t1] whose corners travel at most `travel`: one grid
// spacing and one sub-step apart at most.
std::uint32_t rows_for(double travel, double t0, double t1, double spacing, const SweepOptions& o) noexcept {
  if (!(t1 > t0)) return samples_for(std::min(travel, 1e9), spacing);  // one instant: the patch's two identical rows
  return std::max(samples_for(std::min(travel, 1e9), spacing), time_rows(t1 - t0, o.max_substep_s));
}

// Samples one patch into `out`; false when it would exceed the sample budget.
bool add_patch(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b1,
               double t0, double t1, std::uint32_t label, const SweepOptions& o, SweptVolume& out, const SweepFilter* filter) noexcept {
  PatchResolution res = patch_resolution(a0, b0, a1, b1, out.spacing());
  res.n_v = rows_for(std::max((a1 - a0).norm(), (b1 - b0).norm()), t0, t1, out.spacing(), o);
  if (static_cast<std::uint64_t>(res.n_s) * res.n_v > o.max_samples_per_primitive) return false;
  auto sink = [&out, label](const PatchSample& s) { out.add(s.p, s.t_begin, s.t_end, label); };
  if (filter != nullptr && filter->tile_samples() > 0) {
    sample_patch_tiles(PatchGrid{a0, b0, a1, b1, t0, t1, res}, *filter, filter->tile_samples(), 0, res.n_s, 0, res.n_v, sink);
    return true;
  }
  if (!kept(filter, a0, b0, a1, b1, t0, t1)) return true;
  sample_patch(a0, b0, a1, b1, t0, t1, res, sink);
  return true;
}

Eigen::Vector3d centroid_of(const CurveSet& c, const Curve& curve) noexcept {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::uint32_t k = 0; k < curve.count; ++k) centroid += c.points[curve.first + k];
  return centroid / static_cast<double>(curve.count);
}

// The solid of one closed curve from c0 at t0 to c1 at t1 (t1 == t0: at one instant), one wedge
// per segment; false when a wedge would exceed the sample budget.
bool add_solid(const CurveSet& c0, const CurveSet& c1, const Curve& curve, double t0, double t1, const SweepOptions& o,
               SweptVolume& out, const SweepFilter* filter) noexcept {
  const Eigen::Vector3d centre0 = centroid_of(c0, curve);
  const Eigen::Vector3d centre1 = centroid_of(c1, curve);
  for (std::uint32_t k = 0; k < curve.count; ++k) {
    const std::uint32_t i = curve.first + k;
    const std::uint32_t j = curve.first + (k + 1) % curve.count;
    WedgeGrid g{};
    if (!wedge_grid(centre0, c0.points[i], c0.points[j], centre1, c1.points[i], c1.points[j], t0, t1, out.spacing(), o.max_substep_s,
                    o.max_samples_per_primitive, g))
      return false;
    const std::uint32_t label = c0.labels[i];
    auto sink = [&out, label](const PatchSample& s) { out.add(s.p, s.t_begin, s.t_end, label); };
    if (filter != nullptr && filter->tile_samples() > 0) {
      sample_wedge_tiles(g, *filter, filter->tile_samples(), 0, g.n_l, 0.0, 1.0, 0, g.n_v, sink);
    } else if (filter == nullptr || filter->keep(wedge_block_box(g, 0, g.n_l, 0.0, 1.0, 0, g.n_v))) {
      g.sample(sink);
    }
  }
  return true;
}

// sweep_between without its checks, for t1 >= t0 (t1 == t0: the poses' curves at one instant).
SweepStatus sweep_pair(const CurveSet& c0, double t0, const CurveSet& c1, double t1, const SweepOptions& o, SweptVolume& out,
                       const SweepFilter* filter) noexcept {
  for (const Curve& c : c0.curves) {
    if (o.interior && c.closed && c.count >= 3) {
      if (!add_solid(c0, c1, c, t0, t1, o, out, filter)) return SweepStatus::PatchTooLarge;
      continue;
    }
    const std::uint32_t n = c.segments();
    if (c.count == 1) {  // a lone point sweeps a line
      const Eigen::Vector3d& p0 = c0.points[c.first];
      const Eigen::Vector3d& p1 = c1.points[c.first];
      if (!add_patch(p0, p0, p1, p1, t0, t1, c0.labels[c.first], o, out, filter)) return SweepStatus::PatchTooLarge;
    }
    // Each patch gets its own rows; when two neighbouring patches have the same rows, their
    // shared edge column is sampled once (by the patch that starts there).
    const auto rows = [&](std::uint32_t k) {
      const std::uint32_t i = c.first + k;
      const std::uint32_t j = c.first + (k + 1) % c.count;
      return rows_for(std::max((c1.points[i] - c0.points[i]).norm(), (c1.points[j] - c0.points[j]).norm()), t0, t1, out.spacing(), o);
    };
    const std::uint32_t first_rows = n > 0 ? rows(0) : 0;
    std::uint32_t previous_rows = 0;
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t i = c.first + k;
      const std::uint32_t j = c.first + (k + 1) % c.count;
      const double along_s = std::max((c0.points[j] - c0.points[i]).norm(), (c1.points[j] - c1.points[i]).norm());
      const PatchResolution res{samples_for(std::min(along_s, 1e9), out.spacing()), rows(k)};
      if (static_cast<std::uint64_t>(res.n_s) * res.n_v > o.max_samples_per_primitive) return SweepStatus::PatchTooLarge;
      const std::uint32_t first_column = (k > 0 && res.n_v == previous_rows) ? 1 : 0;
      const std::uint32_t end_column = (c.closed && k + 1 == n && k > 0 && res.n_v == first_rows) ? res.n_s - 1 : res.n_s;
      previous_rows = res.n_v;
      const std::uint32_t label = c0.labels[i];
      auto sink = [&out, label](const PatchSample& smp) { out.add(smp.p, smp.t_begin, smp.t_end, label); };
      // A refused patch or tile takes its share of an edge column with it: the column lies in its box.
      if (filter != nullptr && filter->tile_samples() > 0) {
        if (first_column < end_column)
          sample_patch_tiles(PatchGrid{c0.points[i], c0.points[j], c1.points[i], c1.points[j], t0, t1, res}, *filter,
                             filter->tile_samples(), first_column, end_column, 0, res.n_v, sink);
        continue;
      }
      if (!kept(filter, c0.points[i], c0.points[j], c1.points[i], c1.points[j], t0, t1)) continue;
      sample_patch(c0.points[i], c0.points[j], c1.points[i], c1.points[j], t0, t1, res, sink, first_column, end_column);
    }
  }
  return SweepStatus::Ok;
}

// sweep_sequence over any indexable run of poses (values or pointers): pose(k) is the k-th.
template <typename Pose>
SweepStatus sweep_poses(std::size_t count, Pose&& pose, std::span<const double> times, const SweepOptions& o, SweptVolume& out,
                        const SweepFilter* filter) noexcept {
  if (count == 0 || count != times.size()) return SweepStatus::LayoutMismatch;
  for (std::size_t k = 0; k < count; ++k) {
    if (!pose(k).same_layout(pose(0))) return SweepStatus::LayoutMismatch;
    if (!std::isfinite(times[k]) || !pose(k).all_finite()) return SweepStatus::NonFinite;
    if (k > 0 && !(times[k] > times[k - 1])) return SweepStatus::TimeNotIncreasing;
  }
  if (!(o.max_substep_s > 0.0)) return SweepStatus::NonFinite;
  if (filter != nullptr) {
    // Every primitive lies in the poses' joint box and within their times: a filter that refuses
    // the whole refuses each of them. Only when no primitive in a box that size can exceed the
    // sample budget (its sides at most the diagonal D: at most D/h + 2 samples along each, rows
    // at most that or the time rows), so that the full sweep could not have failed with
    // PatchTooLarge either.
    SpaceTimeBox all{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), times.front(), times.back()};
    if (!pose(0).points.empty()) all.lo = all.hi = pose(0).points.front();
    for (std::size_t k = 0; k < count; ++k)
      for (const Eigen::Vector3d& p : pose(k).points) {
        all.lo = all.lo.cwiseMin(p);
        all.hi = all.hi.cwiseMax(p);
      }
    const double side = (all.hi - all.lo).norm() / out.spacing() + 2.0;
    double rows = side;
    for (std::size_t k = 0; k + 1 < count; ++k) rows = std::max(rows, static_cast<double>(time_rows(times[k + 1] - times[k], o.max_substep_s)));
    const double most = (o.interior ? side : 1.0) * side * rows;
    if (most <= static_cast<double>(o.max_samples_per_primitive) && !filter->keep(all)) return SweepStatus::Ok;
  }
  if (count == 1) return sweep_pair(pose(0), times[0], pose(0), times[0], o, out, filter);
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const SweepStatus s = sweep_pair(pose(k), times[k], pose(k + 1), times[k + 1], o, out, filter);
    if (s != SweepStatus::Ok) return s;
  }
  return SweepStatus::Ok;
}

}  // namespace

bool wedge_grid(const Eigen::Vector3d& c0, const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& c1,
                const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, double t0, double t1, double spacing, double max_substep,
                std::uint32_t max_samples, WedgeGrid& out) noexcept {
  const double radial = std::max({(a0 - c0).norm(), (b0 - c0).norm(), (a1 - c1).norm(), (b1 - c1).norm()});
  const double edge = std::max((b0 - a0).norm(), (b1 - a1).norm());
  const double travel = std::max({(c1 - c0).norm(), (a1 - a0).norm(), (b1 - b0).norm()});
  if (!(radial < 1e6 && edge < 1e6 && travel < 1e6)) return false;
  const std::uint32_t n_l = samples_for(radial, spacing);
  const std::uint32_t n_edge = samples_for(edge, spacing);
  const std::uint32_t n_v = t1 > t0 ? std::max(samples_for(travel, spacing), time_rows(t1 - t0, max_substep)) : 1;
  if (static_cast<double>(n_v) * n_l * n_edge > static_cast<double>(max_samples)) return false;
  out = WedgeGrid{c0, a0, b0, c1, a1, b1, t0, t1, spacing, edge, n_l, n_v};
  return true;
}

bool curve_box(std::span<const CurveSet* const> sets, double spacing, Eigen::Vector3i& lo, Eigen::Vector3i& hi) noexcept {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -min;
  for (const CurveSet* c : sets)
    for (const Eigen::Vector3d& p : c->points) {
      min = min.cwiseMin(p);
      max = max.cwiseMax(p);
    }
  VoxelKey a = 0, b = 0;
  if (!min.allFinite() || !max.allFinite() || !voxel_of(min, spacing, a) || !voxel_of(max, spacing, b)) return false;
  lo = unpack_voxel(a) - Eigen::Vector3i::Ones();
  hi = unpack_voxel(b) + Eigen::Vector3i::Ones();
  return true;
}

PatchResolution patch_resolution(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1,
                                 const Eigen::Vector3d& b1, double spacing) noexcept {
  const double along_s = std::max((b0 - a0).norm(), (b1 - a1).norm());
  const double along_v = std::max((a1 - a0).norm(), (b1 - b0).norm());
  // Guard the conversion: a non-finite or absurd length saturates and is refused by the budget.
  const double cap = 1e9;
  return {samples_for(std::min(along_s, cap), spacing), samples_for(std::min(along_v, cap), spacing)};
}

SweepStatus sweep_between(const CurveSet& c0, double t0, const CurveSet& c1, double t1, const SweepOptions& o,
                          SweptVolume& out, const SweepFilter* filter) noexcept {
  if (!c0.same_layout(c1)) return SweepStatus::LayoutMismatch;
  if (!std::isfinite(t0) || !std::isfinite(t1) || !c0.all_finite() || !c1.all_finite() || !(o.max_substep_s > 0.0))
    return SweepStatus::NonFinite;
  if (!(t1 > t0)) return SweepStatus::TimeNotIncreasing;
  return sweep_pair(c0, t0, c1, t1, o, out, filter);
}

SweepStatus sweep_sequence(std::span<const CurveSet> poses, std::span<const double> times, const SweepOptions& o,
                           SweptVolume& out, const SweepFilter* filter) noexcept {
  return sweep_poses(poses.size(), [poses](std::size_t k) -> const CurveSet& { return poses[k]; }, times, o, out, filter);
}

SweepStatus sweep_window(const CurveSet& from, double t0, const CurveSet& to, double t1, const SweepOptions& o, SweptVolume& out,
                         const SweepFilter* filter) noexcept {
  const CurveSet* poses[2] = {&from, &to};
  const double times[2] = {t0, t1};
  const std::size_t count = t1 == t0 ? 1 : 2;
  return sweep_poses(count, [&poses](std::size_t k) -> const CurveSet& { return *poses[k]; }, std::span<const double>(times, count), o,
                     out, filter);
}

const char* to_string(SweepStatus s) noexcept {
  switch (s) {
    case SweepStatus::Ok: return "ok";
    case SweepStatus::LayoutMismatch: return "curve layouts differ";
    case SweepStatus::NonFinite: return "non-finite point or time";
    case SweepStatus::TimeNotIncreasing: return "time not increasing";
    case SweepStatus::PatchTooLarge: return "patch too large";
  }
  return "unknown";
}

}  // namespace sweepwatch
