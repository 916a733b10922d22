#include "sweepwatch/robot/robot_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace sweepwatch {

RobotCapsules::RobotCapsules(const RobotModel& model) : model_(model) {
  for (std::size_t b = 0; b < kRobotDof; ++b) {
    const double r = model.link_radius_m[b];
    if (!(r > 0.0) || !std::isfinite(r)) throw std::invalid_argument("link " + std::to_string(b + 1) + " radius must be > 0");
    const auto& path = model.link_paths[b];
    for (std::size_t s = 0; s + 1 < path.size(); ++s) capsules_.push_back({b, path[s], path[s + 1], r});
  }
  if (capsules_.empty()) throw std::invalid_argument("robot '" + model.name + "' has no link path segment");
}

namespace {

// Voxels of one capsule a sweep may fill; a larger one (a wild radius) is refused.
constexpr double kMaxVoxelsPerCapsule = 16777216.0;  // 2^24
// Poses one step between two waypoints may be divided into (a wild waypoint would otherwise
// cost unbounded time).
constexpr double kMaxPartsPerStep = 65536.0;
// Edge of the cubic tiles the task's box is filled in, voxels: 64³ cells of the dense index,
// 2 MiB, whatever the grid (tiles of 128³, 16 MiB, took a third more CPU time single-threaded:
// BENCHMARKS.md, "Robot precompute").
constexpr int kTileVoxels = 64;
constexpr std::size_t kMaxWorkers = 8;  // threads filling tiles (at most one per core)

// How far any point of capsule c moves from pose `from` to pose `to`: a body point x moves by
// d(x) = (R₁ − R₀)x + (t₁ − t₀), affine along the segment (largest at an end), and a point r·n
// off the axis by at most r‖R₁ − R₀‖ = r‖R₁R₀ᵀ − I‖ = r·2 sin(θ/2) = r·√(3 − tr R₁R₀ᵀ).
double capsule_displacement(const LinkCapsule& c, const RobotPose& from, const RobotPose& to) noexcept {
  const Eigen::Isometry3d& T0 = from.body[c.body];
  const Eigen::Isometry3d& T1 = to.body[c.body];
  const double ends = std::max((T1 * c.a - T0 * c.a).norm(), (T1 * c.b - T0 * c.b).norm());
  const double trace = (T1.linear() * T0.linear().transpose()).trace();
  return ends + c.radius_m * std::sqrt(std::max(0.0, 3.0 - trace));
}

double robot_displacement(const RobotCapsules& robot, const RobotPose& from, const RobotPose& to) noexcept {
  double m = 0.0;
  for (const LinkCapsule& c : robot.capsules()) m = std::max(m, capsule_displacement(c, from, to));
  return m;
}

// The lowest voxel index whose centre (n + 0.5)·h lies at or above x, the highest at or below x.
int first_centre_at_or_above(double x, double h) noexcept { return static_cast<int>(std::ceil(x / h - 0.5)); }
int last_centre_at_or_below(double x, double h) noexcept { return static_cast<int>(std::floor(x / h - 0.5)); }

// Calls visit(i0, i1, j, k) once for every row of voxels (i0..i1, j, k) of the box [clip_lo,
// clip_hi] (indices at grid spacing h) whose centres lie within `radius` of the segment [a, b]
// (world). A capsule is convex, so each row of voxel centres along x meets it in one run: the
// union of the row's runs through its cylinder and its two end spheres, each in closed form.
template <typename Visit>
void for_each_row_in_capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, double h,
                               const Eigen::Vector3i& clip_lo, const Eigen::Vector3i& clip_hi, Visit&& visit) {
  const Eigen::Vector3d lo = a.cwiseMin(b) - Eigen::Vector3d::Constant(radius);
  const Eigen::Vector3d hi = a.cwiseMax(b) + Eigen::Vector3d::Constant(radius);
  const auto first = [h](double x, int clip) { return std::max(first_centre_at_or_above(x, h), clip); };
  const auto last = [h](double x, int clip) { return std::min(last_centre_at_or_below(x, h), clip); };
  const double r2 = radius * radius;
  const double length = (b - a).norm();
  const Eigen::Vector3d e = length > 0.0 ? Eigen::Vector3d((b - a) / length) : Eigen::Vector3d::UnitX();
  const double gg = 1.0 - e.x() * e.x();
  for (int k = first(lo.z(), clip_lo.z()); k <= last(hi.z(), clip_hi.z()); ++k) {
    const double z = (static_cast<double>(k) + 0.5) * h;
    for (int j = first(lo.y(), clip_lo.y()); j <= last(hi.y(), clip_hi.y()); ++j) {
      const double y = (static_cast<double>(j) + 0.5) * h;
      double x0 = std::numeric_limits<double>::infinity();
      double x1 = -x0;
      // The end spheres: (x − c_x)² ≤ r² − (y − c_y)² − (z − c_z)².
      for (const Eigen::Vector3d* c : {&a, &b}) {
        const double q = r2 - (y - c->y()) * (y - c->y()) - (z - c->z()) * (z - c->z());
        if (q < 0.0) continue;
        x0 = std::min(x0, c->x() - std::sqrt(q));
        x1 = std::max(x1, c->x() + std::sqrt(q));
      }
      if (length > 0.0) {
        // The cylinder: with w = (0, y, z) − a, u = w − (w·e)e and g = x̂ − e_x·e (so u·g = u_x,
        // g·g = 1 − e_x²), the point (x, y, z) is in it when |u + x·g|² ≤ r² and
        // 0 ≤ w·e + x·e_x ≤ length.
        const Eigen::Vector3d w(-a.x(), y - a.y(), z - a.z());
        const double we = w.dot(e);
        const Eigen::Vector3d u = w - we * e;
        double c0 = -std::numeric_limits<double>::infinity();
        double c1 = -c0;
        bool meets = true;
        if (gg > 1e-12) {
          const double disc = u.x() * u.x() - gg * (u.squaredNorm() - r2);
          meets = disc >= 0.0;
          if (meets) {
            c0 = (-u.x() - std::sqrt(disc)) / gg;
            c1 = (-u.x() + std::sqrt(disc)) / gg;
          }
        } else {
          meets = u.squaredNorm() <= r2;
        }
        if (std::abs(e.x()) > 1e-12) {
          const double s0 = -we / e.x();
          const double s1 = (length - we) / e.x();
          c0 = std::max(c0, std::min(s0, s1));
          c1 = std::min(c1, std::max(s0, s1));
        } else {
          meets = meets && we >= 0.0 && we <= length;
        }
        if (meets && c0 <= c1) {
          x0 = std::min(x0, c0);
          x1 = std::max(x1, c1);
        }
      }
      if (!(x0 <= x1)) continue;
      if (const int i0 = first(x0, clip_lo.x()), i1 = last(x1, clip_hi.x()); i0 <= i1) visit(i0, i1, j, k);
    }
  }
}

}  // namespace

SweepStatus sweep_robot_task(const RobotCapsules& robot, const RobotTask& task, const RobotSweepOptions& options,
                             SweptVolume& out, RobotSweepStats* stats) {
  const JointTrajectory& tr = task.trajectory;
  if (tr.empty() || tr.q.size() != tr.t.size()) return SweepStatus::LayoutMismatch;
  if (!std::isfinite(task.start_time_s)) return SweepStatus::NonFinite;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    if (!std::isfinite(tr.t[i]) || !tr.q[i].allFinite()) return SweepStatus::NonFinite;
    if (i > 0 && !(tr.t[i] > tr.t[i - 1])) return SweepStatus::TimeNotIncreasing;
  }
  const RobotModel& model = robot.model();
  const double h = out.spacing();
  const double step = options.max_step_m > 0.0 ? options.max_step_m : h;

  // 1. The poses: waypoints that move the robot more than `step` from the last pose taken (and
  // the waypoint before such a one), steps longer than `step` divided evenly in time.
  std::vector<double> times{tr.t.front()};
  RobotPose last, previous, current;
  forward_kinematics(model, tr.q.front(), last);
  previous = last;
  std::size_t last_i = 0;
  for (std::size_t i = 1; i < tr.t.size(); ++i) {
    forward_kinematics(model, tr.q[i], current);
    if (robot_displacement(robot, last, current) > step) {
      if (i - 1 > last_i) {
        times.push_back(tr.t[i - 1]);
        last = previous;
        last_i = i - 1;
      }
      if (const double d = robot_displacement(robot, last, current); d > step) {
        const double parts = std::ceil(d / step);
        if (!(parts <= kMaxPartsPerStep)) return SweepStatus::PatchTooLarge;
        for (double p = 1.0; p < parts; p += 1.0) times.push_back(tr.t[i - 1] + (tr.t[i] - tr.t[i - 1]) * (p / parts));
        times.push_back(tr.t[i]);
        last = current;
        last_i = i;
      }
    }
    previous = current;
  }
  if (last_i + 1 < tr.t.size()) times.push_back(tr.t.back());

  // 2. Each pose stands for [midpoint with the one before, midpoint with the one after] (as a
  // patch sample of §3.5 stands for ± half the time between its rows).
  const auto clock = [&](double t) { return task.start_time_s + (t - tr.start()); };
  const std::span<const LinkCapsule> capsules = robot.capsules();
  struct Placed {
    Eigen::Vector3d a, b;
    double radius;
    std::uint32_t label;
    double t_begin, t_end;  // monitor clock
    Eigen::Vector3i lo, hi;  // voxel indices of its centres' bounding box
  };
  std::vector<Placed> placed;
  placed.reserve(times.size() * capsules.size());
  RobotPose pose;
  Eigen::Vector3i box_lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector3i box_hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  constexpr double kIndexLimit = static_cast<double>(kVoxelIndexLimit) - 1.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t_begin = k == 0 ? tr.t.front() : 0.5 * (times[k - 1] + times[k]);
    const double t_end = k + 1 == times.size() ? tr.t.back() : 0.5 * (times[k] + times[k + 1]);
    forward_kinematics(model, tr.at(times[k]), pose);
    for (const LinkCapsule& cap : capsules) {
      Placed p{pose.body[cap.body] * cap.a, pose.body[cap.body] * cap.b, cap.radius_m,
               robot_label(cap.body), clock(t_begin), clock(t_end), {}, {}};
      const Eigen::Vector3d lo = p.a.cwiseMin(p.b).array() - p.radius;
      const Eigen::Vector3d hi = p.a.cwiseMax(p.b).array() + p.radius;
      if (!(lo.cwiseAbs().maxCoeff() / h < kIndexLimit && hi.cwiseAbs().maxCoeff() / h < kIndexLimit)) return SweepStatus::NonFinite;
      if (!(((hi - lo) / h + Eigen::Vector3d::Ones()).prod() <= kMaxVoxelsPerCapsule)) return SweepStatus::PatchTooLarge;
      for (int axis = 0; axis < 3; ++axis) {
        p.lo[axis] = first_centre_at_or_above(lo[axis], h);
        p.hi[axis] = last_centre_at_or_below(hi[axis], h);
      }
      box_lo = box_lo.cwiseMin(p.lo);
      box_hi = box_hi.cwiseMax(p.hi);
      placed.push_back(p);
    }
  }

  // 3. The capsules fill the voxels whose centres they hold, tile by tile of the task's box: each
  // tile through a dense index (an array access per voxel and pose, where hashing every one
  // dominated). The tiles are independent: workers (one per core, at most kMaxWorkers) fill them
  // into their own dense volumes and hand each tile's intervals over in its fill order; `out`
  // takes them tile by tile in the order of the tiles, so the result does not depend on the
  // workers (the same volume, interval for interval, as one thread gives).
  std::vector<Eigen::Vector3i> tiles;
  for (int z = box_lo.z(); z <= box_hi.z(); z += kTileVoxels)
    for (int y = box_lo.y(); y <= box_hi.y(); y += kTileVoxels)
      for (int x = box_lo.x(); x <= box_hi.x(); x += kTileVoxels) tiles.emplace_back(x, y, z);
  struct Filled {
    std::vector<std::pair<VoxelKey, OccupancyInterval>> intervals;
    std::size_t voxels = 0;
    bool ok = true;
  };
  std::vector<Filled> filled(tiles.size());
  std::atomic<std::size_t> next{0};
  const auto fill_tiles = [&]() {
    SweptVolume tile(h, out.merge_gap());
    tile.reserve_dense(static_cast<std::size_t>(kTileVoxels) * kTileVoxels * kTileVoxels);
    for (std::size_t ti = next++; ti < tiles.size(); ti = next++) {
      const Eigen::Vector3i lo = tiles[ti];
      const Eigen::Vector3i hi = (lo + Eigen::Vector3i::Constant(kTileVoxels - 1)).cwiseMin(box_hi);
      tile.clear();
      if (!tile.set_dense_box(lo, hi)) {  // cannot happen: the tile fits its reservation
        filled[ti].ok = false;
        continue;
      }
      for (const Placed& p : placed) {
        if ((p.hi.array() < lo.array()).any() || (p.lo.array() > hi.array()).any()) continue;
        for_each_row_in_capsule(p.a, p.b, p.radius, h, lo, hi, [&](int i0, int i1, int j, int k) {
          tile.add_row({i0, j, k}, i1 - i0 + 1, {p.t_begin, p.t_end, p.label});
        });
      }
      filled[ti].voxels = tile.voxel_count();
      filled[ti].intervals.reserve(tile.interval_count());
      tile.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
        for (std::uint32_t n = head; n != SweptVolume::kNone; n = tile.node(n).next) filled[ti].intervals.emplace_back(key, tile.node(n).interval);
      });
    }
  };
  std::mutex failure_mutex;
  std::exception_ptr failure;  // a worker's exception (out of memory), rethrown here after the join
  const auto work = [&]() noexcept {
    try {
      fill_tiles();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  const unsigned wanted = options.threads > 0 ? options.threads : std::max(1U, std::thread::hardware_concurrency());
  const std::size_t workers = std::min<std::size_t>({tiles.size(), kMaxWorkers, wanted});
  std::vector<std::thread> helpers;
  helpers.reserve(workers);
  for (std::size_t w = 1; w < workers; ++w) {
    try {
      helpers.emplace_back(work);
    } catch (const std::system_error&) {  // no more threads to be had: the ones started (and this one) do the rest
      break;
    }
  }
  work();
  for (std::thread& t : helpers) t.join();
  if (failure) std::rethrow_exception(failure);
  // Room for every voxel and interval first: the tiles are disjoint, so their voxels add up, and
  // the hash table does not grow (rehashing all it holds) while it is filled, nor need shrinking
  // after. A tile's lists are merged already (no two of a voxel's intervals meet), so into an
  // empty volume they are appended as they are: what merging them would give, node for node;
  // into one that holds other tasks, merged.
  std::size_t voxels = 0, intervals = 0;
  for (const Filled& f : filled) {
    voxels += f.voxels;
    intervals += f.intervals.size();
  }
  const bool was_empty = out.empty();
  out.reserve(out.voxel_count() + voxels, out.node_count() + intervals);
  for (Filled& f : filled) {
    if (!f.ok) return SweepStatus::PatchTooLarge;
    for (const auto& [key, interval] : f.intervals) {
      if (was_empty) {
        out.append_interval(key, interval);
      } else {
        out.add_interval(key, interval);
      }
    }
    f.intervals = {};  // released tile by tile
  }
  out.shrink_to_fit();
  if (stats != nullptr) *stats = {tr.t.size(), times.size()};
  return SweepStatus::Ok;
}

}  // namespace sweepwatch
