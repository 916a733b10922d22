#include "sweepwatch/sweep/sweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace sweepwatch {
namespace {

// The box of the points given, over [t_begin, t_end].
SpaceTimeBox box_of(std::initializer_list<Eigen::Vector3d> points, double t_begin, double t_end) noexcept {
  SpaceTimeBox box{*points.begin(), *points.begin(), t_begin, t_end};
  for (const Eigen::Vector3d& p : points) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

}  // namespace

// A block of a bilinear or multilinear map lies in the hull of its corners at every v, and at v
// between v_a and v_b in the hull of its corners at both. The window is cut into spans over which
// no corner moves more than `reach` (the tile's own size), each judged by its own box: the spans
// kept (PathSpans), none when the filter refuses every one. The spans that begin after `cut` (the
// volume's contact bound, SweptVolume::cut_at_earliest_contact) are judged by one box, the hull
// of them all, and kept together: a superset of the spans kept one by one (each one's box lies in
// the hull), whose extra stays are the full sweep's and still pass the narrow phase, so the answer
// is the same (docs/DESIGN.md 6.3, "Earliest contact first"); past the cut only a stay that began
// before it is added at all.
PathSpans block_spans(const SweepFilter& f, const std::array<Eigen::Vector3d, 4>& corners0, const std::array<Eigen::Vector3d, 4>& corners1,
                      double t0, double t1, double reach, double cut) noexcept {
  double travel = 0.0;
  for (std::size_t k = 0; k < 4; ++k) travel = std::max(travel, (corners1[k] - corners0[k]).norm());
  PathSpans spans{static_cast<std::uint32_t>(std::clamp(std::ceil(travel / reach), 1.0, 64.0)), 0};
  const auto at = [&](std::size_t k, double v) -> Eigen::Vector3d { return (1.0 - v) * corners0[k] + v * corners1[k]; };
  for (std::uint32_t k = 0; k < spans.count; ++k) {
    const double va = static_cast<double>(k) / spans.count, vb = static_cast<double>(k + 1) / spans.count;
    const double ta = k == 0 ? t0 : t0 + va * (t1 - t0), tb = k + 1 == spans.count ? t1 : t0 + vb * (t1 - t0);
    if (ta > cut && k + 1 < spans.count) {
      if (f.keep(box_of({at(0, va), at(1, va), at(2, va), at(3, va), corners1[0], corners1[1], corners1[2], corners1[3]}, ta, t1)))
        spans.kept |= ~std::uint64_t{0} << k;  // add_path masks off the bits past the count
      break;
    }
    if (f.keep(box_of({at(0, va), at(1, va), at(2, va), at(3, va), at(0, vb), at(1, vb), at(2, vb), at(3, vb)}, ta, tb)))
      spans.kept |= std::uint64_t{1} << k;
  }
  return spans;
}

namespace {

// Whether a block of a primitive's material points (corners as for block_spans) holds no stay the
// volume adds: the contact is known to be at the volume's first instant, and every place the
// block's points pass by the cut and the longest stretch after it (SweptVolume::add_path: later
// ones enter their voxels too late) lies after the least voxel known to meet the robot then
// (SweptVolume::least_contact_voxel; docs/DESIGN.md 6.3, "The least voxel at the first
// instant"). Two voxels to spare below the block: one for a voxel entered through its upper face,
// one for round-off between the corners and the points computed from them.
bool after_the_least_contact(const SweptVolume& out, const std::array<Eigen::Vector3d, 4>& corners0,
                             const std::array<Eigen::Vector3d, 4>& corners1, double t0, double t1, double max_stretch) noexcept {
  Eigen::Vector3i least;
  if (!out.least_contact_voxel(least)) return false;
  const double v = t1 > t0 ? std::clamp((out.contact_bound() + out.merge_slack() + max_stretch - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
  Eigen::Vector3d lo = corners0[0];
  for (std::size_t k = 0; k < 4; ++k) lo = lo.cwiseMin(corners0[k]).cwiseMin((1.0 - v) * corners0[k] + v * corners1[k]);
  VoxelKey key = 0;
  if (!voxel_of(lo, out.spacing(), key)) return false;
  return voxel_after(unpack_voxel(key) - Eigen::Vector3i::Constant(2), least);
}

// Traces the points [is0, is1) of a patch if the filter keeps them, splitting them while there are
// more than `tile`.
template <typename Trace>
void trace_patch_tiles(const PatchGrid& g, const SweepFilter& f, std::uint32_t tile, double reach, double t0, double t1,
                       std::uint32_t is0, std::uint32_t is1, const SweptVolume& out, double max_stretch, Trace& trace) noexcept {
  const Eigen::Vector3d a0 = g.point(is0, false), b0 = g.point(is1 - 1, false), a1 = g.point(is0, true), b1 = g.point(is1 - 1, true);
  if (after_the_least_contact(out, {a0, b0, a0, b0}, {a1, b1, a1, b1}, t0, t1, max_stretch)) return;
  const PathSpans spans = block_spans(f, {a0, b0, a0, b0}, {a1, b1, a1, b1}, t0, t1, reach, out.contact_bound());
  if (spans.kept == 0) return;
  if (is1 - is0 <= tile) {
    for (std::uint32_t is = is0; is < is1; ++is) trace(g.point(is, false), g.point(is, true), spans);
    return;
  }
  const std::uint32_t mid = is0 + (is1 - is0) / 2;
  trace_patch_tiles(g, f, tile, reach, t0, t1, is0, mid, out, max_stretch, trace);
  trace_patch_tiles(g, f, tile, reach, t0, t1, mid, is1, out, max_stretch, trace);
}

// The samples of a ring of n_s ≥ 2 whose s = is / (n_s − 1) lies in [sigma0, sigma1), the sample
// at s = 1 left to the next wedge (WedgeGrid). Adjacent tiles compute their common bound alike, so
// every sample falls in exactly one.
void ring_columns(std::uint32_t n_s, double sigma0, double sigma1, std::uint32_t& is0, std::uint32_t& is1) noexcept {
  const double last = static_cast<double>(n_s - 1);
  is0 = sigma0 == 0.0 ? 0 : static_cast<std::uint32_t>(std::ceil(sigma0 * last));
  is1 = sigma1 == 1.0 ? n_s - 1 : static_cast<std::uint32_t>(std::ceil(sigma1 * last));
}

// As trace_patch_tiles for a wedge: a tile holds rings [il0, il1) and in each the points with s in
// [sigma0, sigma1); kept tiles with more than `tile` points a side are split along the longer side.
template <typename Trace>
void trace_wedge_tiles(const WedgeGrid& g, const SweepFilter& f, std::uint32_t tile, double reach, double t0, double t1,
                       std::uint32_t il0, std::uint32_t il1, double sigma0, double sigma1, const SweptVolume& out, double max_stretch,
                       Trace& trace) noexcept {
  const double l0 = g.lambda(il0), l1 = g.lambda(il1 - 1);
  const std::array<Eigen::Vector3d, 4> corners0{g.point(l0, sigma0, false), g.point(l0, sigma1, false), g.point(l1, sigma0, false),
                                                g.point(l1, sigma1, false)};
  const std::array<Eigen::Vector3d, 4> corners1{g.point(l0, sigma0, true), g.point(l0, sigma1, true), g.point(l1, sigma0, true),
                                                g.point(l1, sigma1, true)};
  if (after_the_least_contact(out, corners0, corners1, t0, t1, max_stretch)) return;
  const PathSpans spans = block_spans(f, corners0, corners1, t0, t1, reach, out.contact_bound());
  if (spans.kept == 0) return;
  const double widest = (sigma1 - sigma0) * static_cast<double>(g.ring_samples(il1 - 1));
  const std::uint32_t rings = il1 - il0;
  if (rings <= tile && widest <= static_cast<double>(tile)) {
    for (std::uint32_t il = il0; il < il1; ++il) {
      const double lam = g.lambda(il);
      const std::uint32_t n_s = g.ring_samples(il);
      std::uint32_t is0 = 0, is1 = 0;
      ring_columns(n_s, sigma0, sigma1, is0, is1);
      for (std::uint32_t is = is0; is < is1; ++is) {
        const double s = static_cast<double>(is) / static_cast<double>(n_s - 1);
        trace(g.point(lam, s, false), g.point(lam, s, true), spans);
      }
    }
  } else if (widest >= static_cast<double>(rings)) {
    const double mid = 0.5 * (sigma0 + sigma1);
    trace_wedge_tiles(g, f, tile, reach, t0, t1, il0, il1, sigma0, mid, out, max_stretch, trace);
    trace_wedge_tiles(g, f, tile, reach, t0, t1, il0, il1, mid, sigma1, out, max_stretch, trace);
  } else {
    const std::uint32_t mid = il0 + rings / 2;
    trace_wedge_tiles(g, f, tile, reach, t0, t1, il0, mid, sigma0, sigma1, out, max_stretch, trace);
    trace_wedge_tiles(g, f, tile, reach, t0, t1, mid, il1, sigma0, sigma1, out, max_stretch, trace);
  }
}

// Traces one material point's path from p0 at t0 to p1 at t1 into `out` (the spans a tile kept,
// the stays the filter's narrow phase keeps).
auto path_tracer(SweptVolume& out, std::uint32_t label, double t0, double t1, const SweepOptions& o, const SweepFilter* filter) noexcept {
  const StayFilter* stays = filter != nullptr ? filter->stay_filter() : nullptr;
  return [&out, label, t0, t1, &o, stays](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, PathSpans spans = PathSpans{}) {
    out.add_path(p0, p1, t0, t1, label, o.max_stretch_s, spans, stays);
  };
}

// Work of a primitive of `points` material points whose farthest one travels `travel`.
double work_of(double points, double travel, double spacing) noexcept { return points * static_cast<double>(samples_for(travel, spacing)); }

// Traces one patch into `out`, its last point (b) only with `trace_end` (else the next patch's
// first); false when it would exceed the work budget.
bool add_patch(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b1,
               double t0, double t1, std::uint32_t label, bool trace_end, const SweepOptions& o, SweptVolume& out,
               const SweepFilter* filter) noexcept {
  const double h = out.spacing();
  const PatchGrid g{a0, b0, a1, b1, samples_for(std::max((b0 - a0).norm(), (b1 - a1).norm()), h)};
  if (work_of(g.n_s, std::max((a1 - a0).norm(), (b1 - b0).norm()), h) > o.max_samples_per_primitive) return false;
  const std::uint32_t end = trace_end ? g.n_s : g.n_s - 1;
  auto trace = path_tracer(out, label, t0, t1, o, filter);
  if (filter != nullptr && filter->tile_samples() > 0) {
    trace_patch_tiles(g, *filter, filter->tile_samples(), filter->tile_samples() * h, t0, t1, 0, end, out, o.max_stretch_s, trace);
  } else if (filter == nullptr || filter->keep(box_of({a0, b0, a1, b1}, t0, t1))) {
    for (std::uint32_t is = 0; is < end; ++is) trace(g.point(is, false), g.point(is, true));
  }
  return true;
}

Eigen::Vector3d centroid_of(const CurveSet& c, const Curve& curve) noexcept {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::uint32_t k = 0; k < curve.count; ++k) centroid += c.points[curve.first + k];
  return centroid / static_cast<double>(curve.count);
}

// The solid of one closed curve from c0 at t0 to c1 at t1 (t1 == t0: at one instant), one wedge
// per segment; false when a wedge would exceed the work budget.
bool add_solid(const CurveSet& c0, const CurveSet& c1, const Curve& curve, double t0, double t1, const SweepOptions& o,
               SweptVolume& out, const SweepFilter* filter) noexcept {
  const Eigen::Vector3d centre0 = centroid_of(c0, curve);
  const Eigen::Vector3d centre1 = centroid_of(c1, curve);
  for (std::uint32_t k = 0; k < curve.count; ++k) {
    const std::uint32_t i = curve.first + k;
    const std::uint32_t j = curve.first + (k + 1) % curve.count;
    WedgeGrid g{};
    if (!wedge_grid(centre0, c0.points[i], c0.points[j], centre1, c1.points[i], c1.points[j], out.spacing(), o.max_samples_per_primitive, g))
      return false;
    const std::uint32_t label = c0.labels[i];
    auto trace = path_tracer(out, label, t0, t1, o, filter);
    if (filter != nullptr && filter->tile_samples() > 0) {
      trace_wedge_tiles(g, *filter, filter->tile_samples(), filter->tile_samples() * out.spacing(), t0, t1, 0, g.n_l, 0.0, 1.0, out, o.max_stretch_s,
                        trace);
    } else if (filter == nullptr || filter->keep(box_of({centre0, c0.points[i], c0.points[j], centre1, c1.points[i], c1.points[j]}, t0, t1))) {
      g.for_each_point(trace);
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
    if (c.count == 1) {  // a lone point sweeps a line
      const Eigen::Vector3d& p0 = c0.points[c.first];
      const Eigen::Vector3d& p1 = c1.points[c.first];
      if (!add_patch(p0, p0, p1, p1, t0, t1, c0.labels[c.first], false, o, out, filter)) return SweepStatus::PatchTooLarge;
      continue;
    }
    // Neighbouring patches share their edge's point: the patch that starts there traces it.
    const std::uint32_t n = c.segments();
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t i = c.first + k;
      const std::uint32_t j = c.first + (k + 1) % c.count;
      const bool last_of_open = !c.closed && k + 1 == n;
      if (!add_patch(c0.points[i], c0.points[j], c1.points[i], c1.points[j], t0, t1, c0.labels[i], last_of_open, o, out, filter))
        return SweepStatus::PatchTooLarge;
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
  if (filter != nullptr) {
    // Every primitive lies in the poses' joint box and within their times: a filter that refuses
    // the whole refuses each of them. Only when no primitive in a box that size can exceed the
    // work budget (at most D/h + 2 points along each side of its grid and D/h + 2 voxels along
    // each path, D the box's diagonal), so that the full sweep could not have failed with
    // PatchTooLarge either.
    SpaceTimeBox all{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), times.front(), times.back()};
    if (!pose(0).points.empty()) all.lo = all.hi = pose(0).points.front();
    for (std::size_t k = 0; k < count; ++k)
      for (const Eigen::Vector3d& p : pose(k).points) {
        all.lo = all.lo.cwiseMin(p);
        all.hi = all.hi.cwiseMax(p);
      }
    const double side = (all.hi - all.lo).norm() / out.spacing() + 2.0;
    const double most = (o.interior ? side : 1.0) * side * side;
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
                const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, double spacing, std::uint32_t max_samples, WedgeGrid& out) noexcept {
  const double radial = std::max({(a0 - c0).norm(), (b0 - c0).norm(), (a1 - c1).norm(), (b1 - c1).norm()});
  const double edge = std::max((b0 - a0).norm(), (b1 - a1).norm());
  const double travel = std::max({(c1 - c0).norm(), (a1 - a0).norm(), (b1 - b0).norm()});
  if (!(radial < 1e6 && edge < 1e6 && travel < 1e6)) return false;
  const std::uint32_t n_l = samples_for(radial, spacing);
  if (work_of(static_cast<double>(n_l) * samples_for(edge, spacing), travel, spacing) > static_cast<double>(max_samples)) return false;
  out = WedgeGrid{c0, a0, b0, c1, a1, b1, spacing, edge, n_l};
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

SweepStatus sweep_between(const CurveSet& c0, double t0, const CurveSet& c1, double t1, const SweepOptions& o,
                          SweptVolume& out, const SweepFilter* filter) noexcept {
  if (!c0.same_layout(c1)) return SweepStatus::LayoutMismatch;
  if (!std::isfinite(t0) || !std::isfinite(t1) || !c0.all_finite() || !c1.all_finite()) return SweepStatus::NonFinite;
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
