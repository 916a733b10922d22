#pragma once
/// \file
/// The surface sweep of §3.5: Coons patches between matching segments of the boundary curves of
/// consecutive poses, caps closing the first and last pose, sampled so that no two neighbouring
/// samples are farther apart than the grid spacing, each sample carrying its occupancy time, and
/// resolved to the grid. One routine for human and robot.
///
/// With straight boundary lines between matching end points (DESIGN.md), the Coons patch between
/// segment c0(s) = (1−s)·a0 + s·b0 at t0 and c1(s) = (1−s)·a1 + s·b1 at t1 is the bilinear ruled
/// surface S(s, v) = (1−v)·c0(s) + v·c1(s), occupied at t(v) = t0 + v·(t1 − t0).

#include <cstdint>
#include <span>

#include "sweepwatch/sweep/curve_set.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

/// Outcome of a sweep call.
enum class SweepStatus : std::uint8_t {
  Ok = 0,
  LayoutMismatch,     ///< consecutive curve sets do not have the same curves
  NonFinite,          ///< a curve point or a time is NaN or infinite
  TimeNotIncreasing,  ///< t1 <= t0
  PatchTooLarge,      ///< a patch needs more samples than SweepOptions::max_samples_per_patch
};

struct SweepOptions {
  bool caps = true;  ///< close the first and the last pose (fans over every closed curve)
  /// Refuse patches bigger than this (a wild point would otherwise cost unbounded time).
  std::uint32_t max_samples_per_patch = 1U << 18;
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
/// that neighbouring samples are at most `spacing` apart.
struct PatchResolution {
  std::uint32_t n_s;
  std::uint32_t n_v;
};
PatchResolution patch_resolution(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1,
                                 const Eigen::Vector3d& b1, double spacing) noexcept;

/// Calls sink(const PatchSample&) for every sample of the bilinear patch, row by row
/// (v = 0 first); corner samples are the corners exactly, at t0 and t1 exactly.
template <typename Sink>
void sample_patch(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1,
                  const Eigen::Vector3d& b1, double t0, double t1, PatchResolution res, Sink&& sink) {
  const double dt_half = 0.5 * (t1 - t0) / static_cast<double>(res.n_v - 1);
  for (std::uint32_t iv = 0; iv < res.n_v; ++iv) {
    const double v = static_cast<double>(iv) / static_cast<double>(res.n_v - 1);
    const Eigen::Vector3d a = (1.0 - v) * a0 + v * a1;
    const Eigen::Vector3d b = (1.0 - v) * b0 + v * b1;
    const double t = iv + 1 == res.n_v ? t1 : t0 + v * (t1 - t0);
    const double tb = iv == 0 ? t0 : t - dt_half;
    const double te = iv + 1 == res.n_v ? t1 : t + dt_half;
    for (std::uint32_t is = 0; is < res.n_s; ++is) {
      const double s = static_cast<double>(is) / static_cast<double>(res.n_s - 1);
      sink(PatchSample{is + 1 == res.n_s ? b : (1.0 - s) * a + s * b, t, tb, te});
    }
  }
}

/// Sweeps every segment of c0 (at t0) to the matching segment of c1 (at t1) into `out`.
SweepStatus sweep_between(const CurveSet& c0, double t0, const CurveSet& c1, double t1, const SweepOptions& options,
                          SweptVolume& out) noexcept;

/// Closes every closed curve of c at time t with a fan of triangles from the curve's centroid.
SweepStatus sweep_caps(const CurveSet& c, double t, const SweepOptions& options, SweptVolume& out) noexcept;

/// The whole sweep of §3.5 over any number of poses (≥ 1): patches between consecutive poses,
/// plus caps on the first and last pose when options.caps. A single pose gives its own curves
/// (and caps) at its time. Times must increase.
SweepStatus sweep_sequence(std::span<const CurveSet> poses, std::span<const double> times, const SweepOptions& options,
                           SweptVolume& out) noexcept;

/// Human-readable name of a status.
const char* to_string(SweepStatus s) noexcept;

}  // namespace sweepwatch
