#include "sweepwatch/collision/collision_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace sweepwatch {
namespace {

// A slab's blocks are stored in bricks of 4×4×4 blocks, one 64-bit word each (bit x + 4y + 16z
// of a brick for its block (x, y, z)): a brick that holds none is one zero word, and the blocks of a
// box within a brick are one AND with the product of three axis masks.
constexpr int kBrick = NearRobotMask::kBrick;
constexpr std::uint64_t kXMaskUnit = 0x1111111111111111ULL;  // bit x=0 of every (y, z) row
constexpr std::uint64_t kYMaskUnit = 0x000F000F000F000FULL;  // the row y=0 of every z layer
constexpr std::uint64_t kZMaskUnit = 0x000000000000FFFFULL;  // the layer z=0

// kAxisMasks[axis][lo][hi]: the bits of a brick whose block's coordinate on that axis lies in
// [lo, hi] (0..3); a box's bits in a brick are the AND of its three axes' masks.
constexpr std::array<std::array<std::array<std::uint64_t, kBrick>, kBrick>, 3> make_axis_masks() {
  std::array<std::array<std::array<std::uint64_t, kBrick>, kBrick>, 3> m{};
  constexpr std::uint64_t units[3] = {kXMaskUnit, kYMaskUnit, kZMaskUnit};
  constexpr int shifts[3] = {1, 4, 16};
  for (int axis = 0; axis < 3; ++axis)
    for (int lo = 0; lo < kBrick; ++lo)
      for (int hi = lo; hi < kBrick; ++hi)
        for (int c = lo; c <= hi; ++c) m[axis][lo][hi] |= units[axis] << (shifts[axis] * c);
  return m;
}
constexpr auto kAxisMasks = make_axis_masks();

std::uint64_t brick_mask(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) noexcept {
  return kAxisMasks[0][lo.x()][hi.x()] & kAxisMasks[1][lo.y()][hi.y()] & kAxisMasks[2][lo.z()][hi.z()];
}

int floor_div(int a, int b) noexcept { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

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
  near_ = NearRobotMask{};
  near_.time_tolerance_s = options_.time_tolerance_s;
  if (std::abs(robot.spacing() - spacing_) > 1e-12) return;
  if (robot.empty()) {  // nothing to meet: the empty mask refuses every box and stay
    prepared_ = &robot;
    return;
  }
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector3i hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  robot.for_each_voxel([&](VoxelKey k, std::uint32_t) {
    const Eigen::Vector3i v = unpack_voxel(k);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  });
  int reach = 0;
  for (const Eigen::Vector3i& o : offsets_) reach = std::max(reach, o.cwiseAbs().maxCoeff());
  near_.origin = lo - Eigen::Vector3i::Constant(reach);
  near_.size = hi - lo + Eigen::Vector3i::Constant(2 * reach + 1);
  const std::size_t bits = static_cast<std::size_t>(near_.size.x()) * static_cast<std::size_t>(near_.size.y()) *
                           static_cast<std::size_t>(near_.size.z());
  near_.mask.assign((bits + 63) / 64, 0);
  robot.for_each_voxel([&](VoxelKey k, std::uint32_t) {
    const Eigen::Vector3i v = unpack_voxel(k) - near_.origin;
    for (const Eigen::Vector3i& o : offsets_) {  // a human voxel at v − o has this robot voxel within the margin
      const std::size_t bit = box_index(v - o, near_.size);
      near_.mask[bit / 64] |= std::uint64_t{1} << (bit % 64);
    }
  });
  build_time_slabs(robot);
  prepared_ = &robot;
}

void CollisionChecker::build_time_slabs(const SweptVolume& robot) {  // after prepare()'s reset
  near_.slab_t0 = robot.t_min() - options_.time_tolerance_s;
  const double span = robot.t_max() + options_.time_tolerance_s - near_.slab_t0;
  slab_blocks_ = (near_.size + Eigen::Vector3i::Constant(kSlabBlockVoxels - 1)) / kSlabBlockVoxels;
  near_.slab_bricks = (slab_blocks_ + Eigen::Vector3i::Constant(kBrick - 1)) / kBrick;
  slab_words_ = static_cast<std::size_t>(near_.slab_bricks.x()) * static_cast<std::size_t>(near_.slab_bricks.y()) *
                static_cast<std::size_t>(near_.slab_bricks.z());
  if (!std::isfinite(span)) return;  // the spatial mask alone
  const auto count = static_cast<std::size_t>(std::floor(span / kSlabDuration_s)) + 1;
  if (count * slab_words_ * sizeof(std::uint64_t) > kMaxSlabBytes) return;  // the spatial mask alone
  near_.slab_count = count;
  near_.slab_count_d = static_cast<double>(near_.slab_count);
  near_.slab_end = near_.slab_t0 + kSlabDuration_s * near_.slab_count_d;
  near_.slabs.assign(near_.slab_count * slab_words_, 0);
  const double tol = options_.time_tolerance_s;
  robot.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    const Eigen::Vector3i v = unpack_voxel(k) - near_.origin;
    for (std::uint32_t n = head; n != SweptVolume::kNone; n = robot.node(n).next) {
      const OccupancyInterval& iv = robot.node(n).interval;
      const std::size_t s0 = near_.slab_of(iv.t_begin - tol);
      const std::size_t s1 = near_.slab_of(iv.t_end + tol);
      for (const Eigen::Vector3i& o : offsets_) {
        std::size_t word = 0;
        const std::uint64_t bit = near_.slab_bit(v - o, word);
        std::uint64_t* brick = &near_.slabs[word * near_.slab_count];
        for (std::size_t s = s0; s <= s1; ++s) brick[s] |= bit;
      }
    }
  });
}

// Whether any block of the slabs s0..s1 that holds a voxel of [lo, hi] (voxel indices) is set:
// brick by brick, a zero brick skipped at once, the others through one AND with the box's mask.
bool CollisionChecker::robot_near_in_slabs(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, std::size_t s0,
                                           std::size_t s1) const noexcept {
  // The box in blocks, clipped to the masks (outside them the robot never is).
  Eigen::Vector3i b0, b1;
  for (int a = 0; a < 3; ++a) {
    b0[a] = std::max(floor_div(lo[a] - near_.origin[a], kSlabBlockVoxels), 0);
    b1[a] = std::min(floor_div(hi[a] - near_.origin[a], kSlabBlockVoxels), slab_blocks_[a] - 1);
    if (b0[a] > b1[a]) return false;
  }
  const Eigen::Vector3i k0 = b0 / kBrick;
  const Eigen::Vector3i k1 = b1 / kBrick;
  for (int z = k0.z(); z <= k1.z(); ++z)
    for (int y = k0.y(); y <= k1.y(); ++y)
      for (int x = k0.x(); x <= k1.x(); ++x) {
        const Eigen::Vector3i brick(x, y, z);
        const Eigen::Vector3i first = brick * kBrick;
        const std::uint64_t mask = brick_mask((b0 - first).cwiseMax(0), (b1 - first).cwiseMin(kBrick - 1));
        const std::uint64_t* slabs = &near_.slabs[box_index(brick, near_.slab_bricks) * near_.slab_count];
        for (std::size_t s = s0; s <= s1; ++s)
          if (slabs[s] & mask) return true;
      }
  return false;
}

// Whether any voxel of [lo, hi] has its bit in the spatial mask (the robot at any time).
bool CollisionChecker::robot_near_in_mask(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const noexcept {
  const Eigen::Vector3i m0 = (lo - near_.origin).cwiseMax(0);
  const Eigen::Vector3i m1 = (hi - near_.origin).cwiseMin(near_.size - Eigen::Vector3i::Ones());
  if ((m0.array() > m1.array()).any()) return false;
  for (int z = m0.z(); z <= m1.z(); ++z)
    for (int y = m0.y(); y <= m1.y(); ++y)
      for (int x = m0.x(); x <= m1.x(); ++x)
        if (near_.near_ever(box_index({x, y, z}, near_.size))) return true;
  return false;
}

bool CollisionChecker::keep(const SpaceTimeBox& box) const noexcept {
  if (prepared_ == nullptr) return true;
  VoxelKey a = 0, b = 0;
  if (!voxel_of(box.lo, spacing_, a) || !voxel_of(box.hi, spacing_, b) || !std::isfinite(box.t_begin) || !std::isfinite(box.t_end))
    return true;  // nothing to judge it by: sample it (the sweep counts what falls off the grid)
  // One voxel of slack: a sample computed from the corners may round across a voxel face.
  const Eigen::Vector3i lo = unpack_voxel(a) - Eigen::Vector3i::Ones();
  const Eigen::Vector3i hi = unpack_voxel(b) + Eigen::Vector3i::Ones();
  if (near_.slab_count == 0) return robot_near_in_mask(lo, hi);
  const double tol = options_.time_tolerance_s;
  if (box.t_end + tol < near_.slab_t0 || box.t_begin - tol > near_.slab_end) return false;  // the robot sweep holds no time then
  return robot_near_in_slabs(lo, hi, near_.slab_of(box.t_begin - tol), near_.slab_of(box.t_end + tol));
}

// Called per stay only through the closed loop's ScheduleBroadPhase and tests: the open loop's
// sweep reads the same NearRobotMask::keeps in line (near_robot_mask()).
bool CollisionChecker::keep_stay(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept {
  return prepared_ == nullptr || near_.keeps(voxel, t_begin, t_end);
}

double CollisionChecker::contact_time(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept {
  double earliest = std::numeric_limits<double>::infinity();
  if (prepared_ == nullptr) return earliest;
  const double tol = options_.time_tolerance_s;
  for (std::uint32_t r = prepared_->first(pack_voxel(voxel.x(), voxel.y(), voxel.z())); r != SweptVolume::kNone; r = prepared_->node(r).next) {
    const OccupancyInterval& ri = prepared_->node(r).interval;
    if (t_begin > ri.t_end + tol || ri.t_begin > t_end + tol) continue;  // the check's overlap
    earliest = std::min(earliest, std::max(t_begin, ri.t_begin));
  }
  return earliest;
}

bool CollisionChecker::may_collide(const Eigen::Vector3i& voxel) const noexcept { return near_.near_ever(voxel); }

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
  // The robot's time slabs that the human's window (with the tolerance) reaches.
  const bool slabbed = masked && near_.slab_count > 0;
  const std::size_t s0 = slabbed ? near_.slab_of(human.t_min() - tol) : 0;
  const std::size_t s1 = slabbed ? near_.slab_of(human.t_max() + tol) : 0;
  const bool window_outside = slabbed && (human.t_max() + tol < near_.slab_t0 ||
                                          human.t_min() - tol > near_.slab_end);
  if (window_outside) return CheckStatus::Ok;  // the robot sweep holds no time near the window
  Eigen::Vector3i human_lo, human_hi;
  if (slabbed && human.bounds(human_lo, human_hi) && !robot_near_in_slabs(human_lo, human_hi, s0, s1))
    return CheckStatus::Ok;  // nowhere near the human's box then
  human.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
    const Eigen::Vector3i base = unpack_voxel(key);
    if (masked && !may_collide(base)) return;
    if (slabbed) {  // the robot near this voxel's block in a slab of one of its own intervals
      std::size_t word = 0;
      const std::uint64_t bit = near_.slab_bit(base - near_.origin, word);
      bool near_in_time = false;
      for (std::uint32_t h = head; h != SweptVolume::kNone && !near_in_time; h = human.node(h).next) {
        const OccupancyInterval& hi = human.node(h).interval;
        for (std::size_t s = near_.slab_of(hi.t_begin - tol), end = near_.slab_of(hi.t_end + tol); s <= end && !near_in_time; ++s)
          near_in_time = (near_.slabs[word * near_.slab_count + s] & bit) != 0;
      }
      if (!near_in_time) return;
    }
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
