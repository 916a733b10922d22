#include "sweepwatch/collision/collision_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>
#include <tuple>

namespace sweepwatch {

CollisionChecker::CollisionChecker(double spacing_m, const CollisionOptions& options) : spacing_(spacing_m), options_(options) {
  if (!(spacing_m > 0.0)) throw std::invalid_argument("grid spacing must be > 0");
  if (!(options.safety_margin_m >= 0.0) || !std::isfinite(options.safety_margin_m))
    throw std::invalid_argument("safety margin must be >= 0 m");
  if (!(options.time_tolerance_s >= 0.0) || !std::isfinite(options.time_tolerance_s))
    throw std::invalid_argument("time tolerance must be >= 0 s");
  const int r = static_cast<int>(std::ceil(options.safety_margin_m / spacing_m));
  const double limit = options.safety_margin_m / spacing_m + 1e-9;
  offsets_.emplace_back(0, 0, 0);
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z)
        if ((x != 0 || y != 0 || z != 0) && std::sqrt(double(x * x + y * y + z * z)) <= limit) offsets_.emplace_back(x, y, z);
}

void CollisionChecker::prepare(const SweptVolume& robot) {
  prepared_ = nullptr;
  mask_.clear();
  if (robot.empty() || std::abs(robot.spacing() - spacing_) > 1e-12) return;
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector3i hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  robot.for_each_voxel([&](VoxelKey k, std::uint32_t) {
    const Eigen::Vector3i v = unpack_voxel(k);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  });
  int reach = 0;
  for (const Eigen::Vector3i& o : offsets_) reach = std::max(reach, o.cwiseAbs().maxCoeff());
  mask_origin_ = lo - Eigen::Vector3i::Constant(reach);
  mask_size_ = hi - lo + Eigen::Vector3i::Constant(2 * reach + 1);
  const std::size_t bits = static_cast<std::size_t>(mask_size_.x()) * static_cast<std::size_t>(mask_size_.y()) *
                           static_cast<std::size_t>(mask_size_.z());
  mask_.assign((bits + 63) / 64, 0);
  robot.for_each_voxel([&](VoxelKey k, std::uint32_t) {
    const Eigen::Vector3i v = unpack_voxel(k) - mask_origin_;
    for (const Eigen::Vector3i& o : offsets_) {  // a human voxel at v − o has this robot voxel within the margin
      const Eigen::Vector3i m = v - o;
      const std::size_t bit = static_cast<std::size_t>(m.x()) +
                              static_cast<std::size_t>(mask_size_.x()) *
                                  (static_cast<std::size_t>(m.y()) + static_cast<std::size_t>(mask_size_.y()) * static_cast<std::size_t>(m.z()));
      mask_[bit / 64] |= std::uint64_t{1} << (bit % 64);
    }
  });
  prepared_ = &robot;
}

bool CollisionChecker::may_collide(const Eigen::Vector3i& voxel) const noexcept {
  const Eigen::Vector3i m = voxel - mask_origin_;
  if ((m.array() < 0).any() || (m.array() >= mask_size_.array()).any()) return false;
  const std::size_t bit = static_cast<std::size_t>(m.x()) +
                          static_cast<std::size_t>(mask_size_.x()) *
                              (static_cast<std::size_t>(m.y()) + static_cast<std::size_t>(mask_size_.y()) * static_cast<std::size_t>(m.z()));
  return (mask_[bit / 64] >> (bit % 64)) & 1U;
}

bool CollisionChecker::robot_within(const Eigen::Vector3d& p, double radius_m) const noexcept {
  VoxelKey key = 0;
  if (prepared_ == nullptr || !voxel_of(p, spacing_, key)) return false;
  const Eigen::Vector3i c = unpack_voxel(key);
  const int r = static_cast<int>(std::ceil(radius_m / spacing_));
  const double limit = radius_m / spacing_ + 1.0;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z)
        if (std::sqrt(double(x * x + y * y + z * z)) <= limit && may_collide(c + Eigen::Vector3i(x, y, z))) return true;
  return false;
}

CheckStatus CollisionChecker::check(const SweptVolume& human, const SweptVolume& robot, CollisionResult& result,
                                    std::vector<VoxelKey>* colliding) const noexcept {
  result = CollisionResult{};
  if (std::abs(human.spacing() - spacing_) > 1e-12 || std::abs(robot.spacing() - spacing_) > 1e-12) return CheckStatus::GridMismatch;
  if (human.empty() || robot.empty()) return CheckStatus::Ok;
  const double tol = options_.time_tolerance_s;
  double best_time = 0.0;
  const bool masked = prepared_ == &robot;
  human.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
    const Eigen::Vector3i base = unpack_voxel(key);
    if (masked && !may_collide(base)) return;
    bool hit = false;
    for (const Eigen::Vector3i& o : offsets_) {
      const Eigen::Vector3i k = base + o;
      const std::uint32_t r_head = robot.first(pack_voxel(k.x(), k.y(), k.z()));
      for (std::uint32_t r = r_head; r != SweptVolume::kNone; r = robot.node(r).next) {
        const OccupancyInterval& ri = robot.node(r).interval;
        for (std::uint32_t h = head; h != SweptVolume::kNone; h = human.node(h).next) {
          const OccupancyInterval& hi = human.node(h).interval;
          if (hi.t_begin > ri.t_end + tol || ri.t_begin > hi.t_end + tol) continue;
          hit = true;
          const double t = std::max(hi.t_begin, ri.t_begin);
          // Earliest time first; ties broken by voxel, then labels, so the answer is unique.
          if (!result.collision ||
              std::tie(t, key, ri.label, hi.label) < std::tie(best_time, result.human_voxel, result.robot_label, result.human_label)) {
            result.collision = true;
            best_time = t;
            result.time = t;
            result.human_voxel = key;
            result.human_label = hi.label;
            result.robot_label = ri.label;
          }
        }
      }
    }
    if (hit) {
      ++result.colliding_voxels;
      if (colliding != nullptr && colliding->size() < colliding->capacity()) colliding->push_back(key);
    }
  });
  if (result.collision) result.location = voxel_center(result.human_voxel, spacing_);
  return CheckStatus::Ok;
}

}  // namespace sweepwatch
