#pragma once
/// \file
/// The sweep of §3.5: Coons patches between matching segments of the boundary curves of
/// consecutive poses, and (beyond the paper) the solid each closed curve's fan fills moving with
/// it, sampled so that no two neighbouring samples are farther apart than the grid spacing nor
/// their rows farther apart in time than a sub-step, each sample carrying its occupancy time, and
/// resolved to the grid.
///
/// With straight boundary lines between matching end points (docs/DESIGN.md), the Coons patch between
/// segment c0(s) = (1−s)·a0 + s·b0 at t0 and c1(s) = (1−s)·a1 + s·b1 at t1 is the bilinear ruled
/// surface S(s, v) = (1−v)·c0(s) + v·c1(s), occupied at t(v) = t0 + v·(t1 − t0).

#include <algorithm>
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
/// its samples never reach the volume; every other sample is emitted exactly as without a filter.
class SweepFilter {
 public:
  virtual ~SweepFilter() = default;
  [[nodiscard]] virtual bool keep(const SpaceTimeBox& box) const noexcept = 0;
  /// 0: judge whole primitives, sampled in the full sweep's order. n > 0: a kept primitive larger
  /// than n samples a side is split in two along its longest side (a tile of a patch spans rows
  /// and columns of its sample grid, one of a wedge time rows, rings and a range of s) and each
  /// half judged again, down to tiles of at most n samples a side; only kept tiles are sampled,
  /// each sample as the full sweep computes it (PatchGrid, WedgeGrid).
  [[nodiscard]] virtual std::uint32_t tile_samples() const noexcept { return 0; }

 protected:
  SweepFilter() = default;
  SweepFilter(const SweepFilter&) = default;
  SweepFilter& operator=(const SweepFilter&) = default;
};

struct SweepOptions {
  /// Sweep the body as a solid: every closed curve's interior (the fan from its centroid) moves
  /// with the curve, so every voxel the solid passes holds the instants it is there (wedges,
  /// WedgeGrid). Without: the curves' surfaces alone.
  bool interior = true;
  /// Rows of a sweep are at most this far apart in time (and one grid spacing apart in space), so
  /// that a voxel's interval exceeds the instants the body occupies it by at most one sub-step.
  double max_substep_s = 1.0 / 30.0;
  /// Refuse a patch or wedge that needs more samples (a wild point would otherwise cost unbounded
  /// time); a wedge is counted as rows × rings × samples along its edge.
  std::uint32_t max_samples_per_primitive = 1U << 22;
};

/// One sample of a patch. A sample stands for the patch around it: it is occupied during
/// [t_begin, t_end] = [t − Δt/2, t + Δt/2] ∩ [t0, t1], Δt the time between sample rows.
struct PatchSample {
  Eigen::Vector3d p;
  double t;
  double t_begin;
  double t_end;
};

/// Sample counts of the patch between (a0, b0) and (a1, b1): along s and along v, each ≥ 2, such
/// that neighbouring samples are at most `spacing` apart (and rows at most a sub-step apart in
/// time: time_rows()).
struct PatchResolution {
  std::uint32_t n_s;
  std::uint32_t n_v;
};
PatchResolution patch_resolution(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1,
                                 const Eigen::Vector3d& b1, double spacing) noexcept;

/// Rows a sweep over `duration` seconds needs so that consecutive rows are at most `max_substep`
/// apart in time (≥ 2; 1 for a zero duration: one instant).
[[nodiscard]] inline std::uint32_t time_rows(double duration, double max_substep) noexcept {
  if (!(duration > 0.0)) return 1;
  const double intervals = std::min(std::ceil(duration / max_substep - 1e-9), 1e9);
  return std::max<std::uint32_t>(2, static_cast<std::uint32_t>(intervals) + 1);
}

/// When row iv of n (v = iv / (n − 1)) between t0 and t1 is: at t = t0 + v·(t1 − t0), standing for
/// the rows around it, so occupied during [t − Δt/2, t + Δt/2] ∩ [t0, t1], Δt = (t1 − t0)/(n − 1);
/// the first row begins at t0 exactly, the last is at t1 exactly. One row (n = 1): the instant t0.
struct RowTime {
  double t, t_begin, t_end;
};
[[nodiscard]] inline RowTime row_time(std::uint32_t iv, std::uint32_t n, double t0, double t1) noexcept {
  if (n <= 1) return {t0, t0, t1};
  const double v = static_cast<double>(iv) / static_cast<double>(n - 1);
  const double dt_half = 0.5 * (t1 - t0) / static_cast<double>(n - 1);
  const double t = iv + 1 == n ? t1 : t0 + v * (t1 - t0);
  return {t, iv == 0 ? t0 : t - dt_half, iv + 1 == n ? t1 : t + dt_half};
}

/// The samples of one bilinear patch: row iv (v = iv / (n_v − 1)) runs from a(v) to b(v), sample
/// is of it at s = is / (n_s − 1). One definition of every sample's position and interval, shared
/// by the full sampling and the check-driven tiles (so both give bit-identical samples).
struct PatchGrid {
  Eigen::Vector3d a0, b0, a1, b1;
  double t0, t1;
  PatchResolution res;

  struct Row {
    Eigen::Vector3d a, b;
    double t, t_begin, t_end;
  };
  [[nodiscard]] Row row(std::uint32_t iv) const noexcept {
    const double v = static_cast<double>(iv) / static_cast<double>(res.n_v - 1);
    const RowTime when = row_time(iv, res.n_v, t0, t1);
    return {(1.0 - v) * a0 + v * a1, (1.0 - v) * b0 + v * b1, when.t, when.t_begin, when.t_end};
  }
  [[nodiscard]] Eigen::Vector3d point(const Row& r, std::uint32_t is) const noexcept {
    const double s = static_cast<double>(is) / static_cast<double>(res.n_s - 1);
    return is + 1 == res.n_s ? r.b : (1.0 - s) * r.a + s * r.b;
  }
  /// Calls sink(const PatchSample&) for samples [is0, is1) of rows [iv0, iv1), row by row.
  template <typename Sink>
  void sample(std::uint32_t is0, std::uint32_t is1, std::uint32_t iv0, std::uint32_t iv1, Sink&& sink) const {
    for (std::uint32_t iv = iv0; iv < iv1; ++iv) {
      const Row r = row(iv);
      for (std::uint32_t is = is0; is < is1; ++is) sink(PatchSample{point(r, is), r.t, r.t_begin, r.t_end});
    }
  }
};

/// Calls sink(const PatchSample&) for every sample of the bilinear patch, row by row
/// (v = 0 first); corner samples are the corners exactly, at t0 and t1 exactly. Only columns
/// [first_column, end_column) are emitted (neighbouring patches share their edge columns).
template <typename Sink>
void sample_patch(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1,
                  const Eigen::Vector3d& b1, double t0, double t1, PatchResolution res, Sink&& sink,
                  std::uint32_t first_column = 0, std::uint32_t end_column = 0xFFFFFFFFU) {
  const PatchGrid grid{a0, b0, a1, b1, t0, t1, res};
  grid.sample(first_column, std::min(end_column, res.n_s), 0, res.n_v, sink);
}

/// The samples of one wedge of a closed curve's solid swept between two poses (docs/DESIGN.md 6.3):
/// the fan triangle of the curve's centroid c and one of its segments a–b, at t0 (c0, a0, b0) and
/// at t1 (c1, a1, b1), every point moving on a straight line between the two:
///   W(λ, s, v) = c(v) + λ·((1 − s)·a(v) + s·b(v) − c(v)),   c(v) = (1 − v)·c0 + v·c1, a and b alike,
/// at t0 + v·(t1 − t0). Time row iv has v = iv / (n_v − 1) (row_time()); ring il has
/// λ = il / (n_l − 1) from the centroid (λ = 0) out to the segment (λ = 1); its samples are at
/// s = is / (n_s(il) − 1) for is < n_s(il) − 1 (n_s ≥ 2) — the sample at s = 1 lies on the next
/// wedge's spoke, which samples it. W is multilinear in (λ, s, v), so every block of the grid lies in the
/// hull of its eight corners (the check-driven tiles rely on it). Neighbouring samples are less
/// than `spacing` apart along each of the three axes.
struct WedgeGrid {
  Eigen::Vector3d c0, a0, b0, c1, a1, b1;
  double t0, t1;
  double spacing;
  double edge;        ///< max |b − a| over both poses
  std::uint32_t n_l;  ///< rings, ≥ 2
  std::uint32_t n_v;  ///< time rows, ≥ 1 (one: the instant t0 == t1)

  /// The fan triangle at time row iv, and when that row is occupied.
  struct Slice {
    Eigen::Vector3d c, a, b;
    RowTime when;
  };
  [[nodiscard]] Slice slice(std::uint32_t iv) const noexcept {
    const double v = n_v > 1 ? static_cast<double>(iv) / static_cast<double>(n_v - 1) : 0.0;
    const RowTime when = row_time(iv, n_v, t0, t1);
    if (iv + 1 == n_v && n_v > 1) return {c1, a1, b1, when};
    return {(1.0 - v) * c0 + v * c1, (1.0 - v) * a0 + v * a1, (1.0 - v) * b0 + v * b1, when};
  }
  [[nodiscard]] double lambda(std::uint32_t il) const noexcept { return static_cast<double>(il) / static_cast<double>(n_l - 1); }
  /// Samples ring il would have from s = 0 to s = 1 inclusive (less than `spacing` apart).
  [[nodiscard]] std::uint32_t ring_samples(std::uint32_t il) const noexcept {
    return static_cast<std::uint32_t>(std::floor(lambda(il) * edge / spacing)) + 2;
  }
  /// W(λ, s) on a slice.
  [[nodiscard]] static Eigen::Vector3d point(const Slice& w, double lambda, double s) noexcept {
    return w.c + lambda * ((1.0 - s) * w.a + s * w.b - w.c);
  }
  /// Calls sink(const PatchSample&) for every sample, time row by time row, ring by ring.
  template <typename Sink>
  void sample(Sink&& sink) const {
    for (std::uint32_t iv = 0; iv < n_v; ++iv) {
      const Slice w = slice(iv);
      for (std::uint32_t il = 0; il < n_l; ++il) {
        const double lam = lambda(il);
        const std::uint32_t n_s = ring_samples(il);
        for (std::uint32_t is = 0; is + 1 < n_s; ++is)
          sink(PatchSample{point(w, lam, static_cast<double>(is) / static_cast<double>(n_s - 1)), w.when.t, w.when.t_begin, w.when.t_end});
      }
    }
  }
};

/// The grid of the wedge (c0, a0, b0) at t0 → (c1, a1, b1) at t1 (t1 == t0: one instant); false
/// when it is absurdly large or would take more than `max_samples` samples (rows × rings ×
/// samples along the edge).
bool wedge_grid(const Eigen::Vector3d& c0, const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& c1,
                const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, double t0, double t1, double spacing, double max_substep,
                std::uint32_t max_samples, WedgeGrid& out) noexcept;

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
/// interior) occupies it, and exceeds those instants by at most one sub-step (docs/DESIGN.md 6.3).
SweepStatus sweep_sequence(std::span<const CurveSet> poses, std::span<const double> times, const SweepOptions& options,
                           SweptVolume& out, const SweepFilter* filter = nullptr) noexcept;

/// The monitor's window (§3.5 between two poses): sweep_sequence over {from at t0, to at t1}
/// without copying the poses; t1 == t0 sweeps `from` alone at its instant.
SweepStatus sweep_window(const CurveSet& from, double t0, const CurveSet& to, double t1, const SweepOptions& options,
                         SweptVolume& out, const SweepFilter* filter = nullptr) noexcept;

/// Human-readable name of a status.
const char* to_string(SweepStatus s) noexcept;

}  // namespace sweepwatch
