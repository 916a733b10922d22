#pragma once
/// \file
/// The spatio-temporal collision check of §3.5/§4: a collision is a voxel occupied by the human
/// and by the robot (or by the robot within a safety margin of it) at overlapping times.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sweepwatch/sweep/sweep.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

struct CollisionOptions {
  double safety_margin_m = 0.0;   ///< robot voxels whose centre is within this of a human voxel's centre count
  double time_tolerance_s = 0.0;  ///< intervals closer than this in time count as overlapping
};

/// The earliest predicted contact and how much of the sweeps collide.
struct CollisionResult {
  bool collision = false;
  double time = 0.0;            ///< earliest time both occupy a colliding place (s, monitor clock)
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  ///< centre of that human voxel (world, m)
  std::size_t colliding_voxels = 0;  ///< human voxels with at least one collision
  std::uint32_t human_label = 0;     ///< label of the human interval (curve, segment, body part)
  std::uint32_t robot_label = 0;     ///< label of the robot interval (link)
  VoxelKey human_voxel = 0;
};

enum class [[nodiscard]] CheckStatus : std::uint8_t {
  Ok = 0,
  GridMismatch,  ///< the two volumes do not share one grid spacing
};

/// Checks human sweeps against a robot sweep. Holds the neighbour offsets of the safety margin,
/// computed once. `check` allocates nothing. As a SweepFilter it is the broad phase of the
/// check-driven sweep: it keeps a patch only where the prepared robot sweep may meet it; as its
/// StayFilter the narrow phase: of a kept patch's stays, only those in voxels the robot may be
/// near at the stay's times.
class CollisionChecker final : public SweepFilter, public StayFilter {
 public:
  CollisionChecker(double spacing_m, const CollisionOptions& options);

  [[nodiscard]] const CollisionOptions& options() const noexcept { return options_; }

  /// Builds, once, a dense bit mask over `robot`'s bounding box with a bit set wherever a robot
  /// voxel lies within the safety margin, and time slabs: per kSlabDuration_s of the robot's
  /// schedule a coarse mask (blocks of kSlabBlockVoxels³ voxels) of where the robot is (within
  /// the margin and time tolerance) during that slab. Later checks against this same volume
  /// reject most human voxels with bit tests instead of hash lookups: the robot's whole schedule
  /// fills much of the cell, its next half second does not. `robot` must outlive the checker and
  /// not change; a check against another volume ignores the masks. The slabs are skipped when
  /// they would take more than kMaxSlabBytes. An empty `robot` (of this spacing) has nothing to
  /// meet: every box and stay is refused, so a monitor over it sweeps nothing.
  void prepare(const SweptVolume& robot);

  static constexpr double kSlabDuration_s = NearRobotMask::kSlabDuration_s;
  static constexpr int kSlabBlockVoxels = NearRobotMask::kSlabBlockVoxels;

  static constexpr std::size_t kMaxSlabBytes = std::size_t{256} << 20;
  /// Bytes held by the masks (for memory budgets).
  [[nodiscard]] std::size_t mask_bytes() const noexcept {
    return (near_.mask.capacity() + near_.slabs.capacity()) * sizeof(std::uint64_t);
  }

  /// Whether any voxel of the prepared robot sweep (at any time, within the safety margin) lies
  /// within `radius_m` of p (world). False when prepare() was not called.
  [[nodiscard]] bool robot_within(const Eigen::Vector3d& p, double radius_m) const noexcept;

  /// The broad phase (docs/DESIGN.md 6.3): false only when no voxel of the box, grown by one
  /// voxel, has a voxel of the prepared robot sweep within the safety margin at a time within
  /// the time tolerance of [t_begin, t_end] — judged on the time slabs' blocks (coarse in space
  /// and time, so never falsely false). True when prepare() was not called.
  [[nodiscard]] bool keep(const SpaceTimeBox& box) const noexcept override;
  /// The narrow phase (docs/DESIGN.md 6.3): false only when no voxel of the prepared robot sweep
  /// lies within the safety margin of `voxel` at a time within the time tolerance of [t_begin,
  /// t_end] — judged on the spatial mask and the time slabs' blocks, as check() judges a voxel
  /// before it looks at the robot's intervals. True when prepare() was not called.
  [[nodiscard]] bool keep_stay(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept override;
  /// keep_stay at any time: false only when no voxel of the prepared robot sweep ever lies within
  /// the safety margin of `voxel`. True when prepare() was not called.
  [[nodiscard]] bool robot_ever_near(const Eigen::Vector3i& voxel) const noexcept { return prepared_ == nullptr || may_collide(voxel); }
  /// The earliest time a stay of `voxel` during [t_begin, t_end] meets the prepared robot sweep
  /// in that same voxel (within the time tolerance; neighbours within the margin are not looked
  /// at), +∞ when it does not or prepare() was not called: a check against the prepared sweep of
  /// any volume holding the stay finds a contact no later (its interval there begins no later and
  /// overlaps as much).
  [[nodiscard]] double contact_time(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept override;
  [[nodiscard]] const StayFilter* stay_filter() const noexcept override { return this; }
  /// keep_stay's data, read in line by the sweep (nullptr when prepare() was not called).
  [[nodiscard]] const NearRobotMask* near_robot_mask() const noexcept override { return prepared_ != nullptr ? &near_ : nullptr; }
  /// Kept patches are judged again in tiles down to this many samples a side.
  static constexpr std::uint32_t kBroadPhaseTileSamples = 8;
  [[nodiscard]] std::uint32_t tile_samples() const noexcept override { return kBroadPhaseTileSamples; }

  /// Fills `result`. When `colliding` is given, colliding human voxels are appended to it while
  /// its capacity lasts (reserve() it; result.colliding_voxels counts them all).
  CheckStatus check(const SweptVolume& human, const SweptVolume& robot, CollisionResult& result,
                    std::vector<VoxelKey>* colliding = nullptr) const noexcept;

 private:
  [[nodiscard]] bool may_collide(const Eigen::Vector3i& voxel) const noexcept;
  void build_time_slabs(const SweptVolume& robot);
  [[nodiscard]] bool robot_near_in_slabs(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, std::size_t s0,
                                         std::size_t s1) const noexcept;
  [[nodiscard]] bool robot_near_in_mask(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const noexcept;

  double spacing_;
  CollisionOptions options_;
  std::vector<Eigen::Vector3i> offsets_;  // voxel offsets within the safety margin (0,0,0 first)
  const SweptVolume* prepared_ = nullptr;
  // The spatial mask and the time slabs (their layout: NearRobotMask).
  NearRobotMask near_;
  std::size_t slab_words_ = 0;
  Eigen::Vector3i slab_blocks_ = Eigen::Vector3i::Zero();
};

}  // namespace sweepwatch
