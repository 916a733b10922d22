#pragma once
/// \file
/// The sweep of §3.5: Coons patches between matching segments of the boundary curves of
/// consecutive poses and (beyond the paper) the solid each closed curve's fan fills, moving with
/// it. Both are unions of the straight paths of material points less than a grid spacing apart;
/// each path is traced through the grid exactly (SweptVolume::add_path), so a voxel holds the
/// instants its points are in it.
///
/// With straight boundary lines between matching end points (docs/DESIGN.md), the Coons patch between
/// segment c0(s) = (1−s)·a0 + s·b0 at t0 and c1(s) = (1−s)·a1 + s·b1 at t1 is the bilinear ruled
/// surface S(s, v) = (1−v)·c0(s) + v·c1(s), occupied at t(v) = t0 + v·(t1 − t0).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>

#include "sweepwatch/sweep/curve_set.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

/// Outcome of a sweep call.
enum class [[nodiscard]] SweepStatus : std::uint8_t {
  Ok = 0,
  LayoutMismatch,     ///< consecutive curve sets do not have the same curves
  NonFinite,          ///< a curve point or a time is NaN or infinite
  TimeNotIncreasing,  ///< t1 <= t0
  PatchTooLarge,      ///< a patch or wedge needs more samples than SweepOptions::max_samples_per_primitive
};

/// An axis-aligned box in space (world, m) over a time span (s): the extent of one patch or wedge
/// of a sweep (each lies in its corners' convex hull, and its samples' occupancy intervals within
/// the span), for a filter to judge before it is sampled.
struct SpaceTimeBox {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  double t_begin;
  double t_end;
};

/// Decides, per patch and wedge, whether a sweep samples it: the broad phase of the
/// check-driven sweep (docs/DESIGN.md 6.3). A primitive whose box it refuses is skipped whole,
/// its samples never reach the volume; every other stay is added exactly as without a filter,
/// unless the narrow phase (stay_filter()) drops it. (Where the robot may be, a voxel's list then
/// holds the full sweep's intervals there, or pieces of them that meet the robot's intervals
/// exactly where those did (docs/DESIGN.md 6.3), in a volume without a merge gap, as the monitor's
/// human sweep is: boxes are not widened by a gap, which could be bridged across a refused stay.)
class SweepFilter {
 public:
  virtual ~SweepFilter() = default;
  [[nodiscard]] virtual bool keep(const SpaceTimeBox& box) const noexcept = 0;
  /// 0: judge whole primitives, traced in the full sweep's order. n > 0: a kept primitive larger
  /// than n material points a side is split in two along its longer side (a tile of a patch is a
  /// range of its points, one of a wedge rings × a range of s) and each half judged again, down to
  /// tiles of at most n points a side; a tile is judged over sub-spans of the window (kept when
  /// one is), and only kept tiles' points are traced, each as the full sweep traces it.
  [[nodiscard]] virtual std::uint32_t tile_samples() const noexcept { return 0; }
  /// The narrow phase, or nullptr: of the stays a sweep would add, it adds only those this keeps
  /// (SweptVolume::add_path).
  [[nodiscard]] virtual const StayFilter* stay_filter() const noexcept { return nullptr; }

 protected:
  SweepFilter() = default;
  SweepFilter(const SweepFilter&) = default;
  SweepFilter& operator=(const SweepFilter&) = default;
};

struct SweepOptions {
  /// Sweep the body as a solid: every closed curve's interior (the fan from its centroid) moves
  /// with the curve (wedges, WedgeGrid). Without: the curves' surfaces alone.
  bool interior = true;
  /// A material point's stay in a voxel is stretched by the time it takes to move half a grid
  /// spacing, at most this (SweptVolume::add_path): every instant of a voxel's interval is one at
  /// which the body is within half a spacing of the voxel, and at most this much before or after
  /// one at which it is in it.
  double max_stretch_s = 1.0 / 30.0;
  /// Refuse a patch or wedge that needs more work (a wild point would otherwise cost unbounded
  /// time): its material points × (the grid spacings its farthest point travels + 2).
  std::uint32_t max_samples_per_primitive = 1U << 22;
};

/// Samples (≥ 2) that divide `length` into steps strictly shorter than `spacing`, so that
/// round-off cannot put two neighbouring samples on either side of a voxel both miss.
[[nodiscard]] inline std::uint32_t samples_for(double length, double spacing) noexcept {
  return static_cast<std::uint32_t>(std::floor(std::min(length, 1e9) / spacing)) + 2;
}

/// The material points of one patch (§3.5): segment (a0, b0) at t0 moving to (a1, b1) at t1, the
/// point at s on a straight line from (1 − s)·a0 + s·b0 to (1 − s)·a1 + s·b1, so the patch
/// S(s, v) = (1 − v)·c0(s) + v·c1(s) is the union of their paths. Sample is at s = is / (n_s − 1),
/// less than a spacing from its neighbours at every instant (their offset is a convex combination
/// of the offsets at the two poses). The last sample is b exactly.
struct PatchGrid {
  Eigen::Vector3d a0, b0, a1, b1;
  std::uint32_t n_s;

  [[nodiscard]] double s_of(std::uint32_t is) const noexcept { return static_cast<double>(is) / static_cast<double>(n_s - 1); }
  /// The point at sample is at the first pose (at_end false) or the last.
  [[nodiscard]] Eigen::Vector3d point(std::uint32_t is, bool at_end) const noexcept {
    const Eigen::Vector3d& a = at_end ? a1 : a0;
    const Eigen::Vector3d& b = at_end ? b1 : b0;
    return is + 1 == n_s ? b : (1.0 - s_of(is)) * a + s_of(is) * b;
  }
};

/// The material points of one wedge of a closed curve's solid (docs/DESIGN.md 6.3; beyond the
/// paper): the fan triangle of the curve's centroid c and one of its segments a–b, at t0 (c0, a0,
/// b0) and at t1 (c1, a1, b1), each point on a straight line between its two places:
///   W(λ, s, v) = c(v) + λ·((1 − s)·a(v) + s·b(v) − c(v)),   c(v) = (1 − v)·c0 + v·c1, a and b alike,
/// at t0 + v·(t1 − t0). Ring il has λ = il / (n_l − 1) from the centroid (λ = 0) out to the
/// segment (λ = 1); its samples are at s = is / (n_s(il) − 1) for is < n_s(il) − 1 — the one at
/// s = 1 lies on the next wedge's spoke, which samples that spoke (at its own rings). Neighbours are less than a spacing
/// apart at every instant. W is multilinear in (λ, s, v), so a block of rings × a range of s over
/// a span of v lies in the hull of its eight corners (the check-driven tiles rely on it).
struct WedgeGrid {
  Eigen::Vector3d c0, a0, b0, c1, a1, b1;
  double spacing;
  double edge;        ///< max |b − a| over both poses
  std::uint32_t n_l;  ///< rings, ≥ 2

  [[nodiscard]] double lambda(std::uint32_t il) const noexcept { return static_cast<double>(il) / static_cast<double>(n_l - 1); }
  /// Samples ring il would have from s = 0 to s = 1 inclusive (n_s ≥ 2, less than `spacing` apart).
  [[nodiscard]] std::uint32_t ring_samples(std::uint32_t il) const noexcept { return samples_for(lambda(il) * edge, spacing); }
  /// W(λ, s) at the first pose (at_end false) or the last.
  [[nodiscard]] Eigen::Vector3d point(double lambda, double s, bool at_end) const noexcept {
    const Eigen::Vector3d& c = at_end ? c1 : c0;
    return c + lambda * ((1.0 - s) * (at_end ? a1 : a0) + s * (at_end ? b1 : b0) - c);
  }
  /// Calls path(p0, p1) for every material point, ring by ring.
  template <typename Path>
  void for_each_point(Path&& path) const {
    for (std::uint32_t il = 0; il < n_l; ++il) {
      const double lam = lambda(il);
      const std::uint32_t n_s = ring_samples(il);
      for (std::uint32_t is = 0; is + 1 < n_s; ++is) {
        const double s = static_cast<double>(is) / static_cast<double>(n_s - 1);
        path(point(lam, s, false), point(lam, s, true));
      }
    }
  }
};

/// The spans of a window [t0, t1] over which a filter keeps a block of a primitive's material
/// points, given at the first pose (corners0) and the last (corners1), every point of the block
/// in the box of its corners at each instant: the window cut into spans over which no corner
/// moves more than `reach` (the block's own size), each judged by its box (docs/DESIGN.md 6.3);
/// those beginning after `cut` (SweptVolume::contact_bound()) judged together.
[[nodiscard]] PathSpans block_spans(const SweepFilter& f, const std::array<Eigen::Vector3d, 4>& corners0,
                                    const std::array<Eigen::Vector3d, 4>& corners1, double t0, double t1, double reach, double cut) noexcept;

/// The grid of the wedge (c0, a0, b0) → (c1, a1, b1); false when it is absurdly large or its
/// material points × (travel / spacing + 2) exceed `max_samples`.
bool wedge_grid(const Eigen::Vector3d& c0, const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& c1,
                const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, double spacing, std::uint32_t max_samples, WedgeGrid& out) noexcept;

/// The voxel box holding every point of the given curve sets, grown by one voxel: every sample
/// of a sweep between them (patches and wedges lie in their points' convex hull) falls inside it,
/// the box to give SweptVolume::set_dense_box(). False when a point is not finite.
bool curve_box(std::span<const CurveSet* const> sets, double spacing, Eigen::Vector3i& lo, Eigen::Vector3i& hi) noexcept;

/// Sweeps c0 (at t0) to c1 (at t1 > t0) into `out`: every open curve's segments (and lone
/// points) as bilinear patches, every closed curve as the solid its fan fills (options.interior:
/// one wedge per segment, WedgeGrid) or as its surface's patches; with a `filter`, only what it keeps.
SweepStatus sweep_between(const CurveSet& c0, double t0, const CurveSet& c1, double t1, const SweepOptions& options,
                          SweptVolume& out, const SweepFilter* filter = nullptr) noexcept;

/// The whole sweep of §3.5 over any number of poses (≥ 1): sweep_between each consecutive pair.
/// A single pose gives its own curves (and with options.interior its fans) at its instant. Times
/// must increase.
///
/// The interior is the paper's gap: it gives the body's surface times and its interior none. Here
/// the solid moves with its curves, so every voxel holds every instant the body (surface or
/// interior) occupies it, and exceeds those instants by at most the stretch (the time to move half
/// a spacing, at most SweepOptions::max_stretch_s; docs/DESIGN.md 6.3).
SweepStatus sweep_sequence(std::span<const CurveSet> poses, std::span<const double> times, const SweepOptions& options,
                           SweptVolume& out, const SweepFilter* filter = nullptr) noexcept;

/// The monitor's window (§3.5 between two poses): sweep_sequence over {from at t0, to at t1}
/// without copying the poses; t1 == t0 sweeps `from` alone at its instant.
SweepStatus sweep_window(const CurveSet& from, double t0, const CurveSet& to, double t1, const SweepOptions& options,
                         SweptVolume& out, const SweepFilter* filter = nullptr) noexcept;

/// Human-readable name of a status.
const char* to_string(SweepStatus s) noexcept;

}  // namespace sweepwatch
