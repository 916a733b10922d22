#pragma once
/// \file
/// Carrying hidden joints (beyond the paper's per-frame repair of §3.4: docs/DESIGN.md, "Carrying
/// hidden joints"). A joint that disappears keeps its last observed offset from its parent for up
/// to hidden_s, before §3.4's mapping onto the ancestor takes over: a hand hidden behind the robot
/// stays a hand instead of collapsing onto the elbow. The trunk too: a hidden hip keeps its offset
/// from the neck, a hidden neck from the hips' midpoint. A carried joint becomes Repaired with
/// mapped_to = itself and confidence 0.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

struct CarrySettings {
  /// How long a hidden joint keeps its last offset from its parent; 0 disables carrying.
  double hidden_s = 0.3;
  /// A joint that vanished within this of the robot's sweep (any time of its schedule) is carried
  /// for as long as it stays hidden: a hand hidden by the very link it reaches for must not be
  /// repaired away onto the elbow (the dither test's miss, EVALUATION.md). 0 disables.
  double near_robot_m = 0.15;
  /// A hidden wrist keeps its last offset from the elbow for as long as it stays hidden (stale,
  /// but never shorter than the arm) instead of collapsing onto the elbow after hidden_s.
  bool hands_while_hidden = true;
};

/// The last observed offset of every joint from its parent. Fixed size; carry() and remember()
/// allocate nothing and throw nothing.
class HiddenJointCarry {
 public:
  /// Throws std::invalid_argument for a negative or non-finite time or distance.
  explicit HiddenJointCarry(const CarrySettings& settings);

  /// Fills in the missing joints of `frame` (accepted by the filter, not yet repaired, at time t)
  /// that were seen recently enough, from their parents' positions in this frame. `robot` answers
  /// whether a joint vanished near the robot's sweep (CollisionChecker::robot_within; asked once
  /// per disappearance). Returns the number of joints carried.
  [[nodiscard]] std::uint8_t carry(SkeletonFrame& frame, double t, const CollisionChecker& robot) noexcept;
  /// Remembers the offsets of the observed joints of `frame` (after repair) at time t. Only the
  /// joints whose bit index(j) is set in `sighted` were seen at t (the others may still be parents):
  /// an estimate propagated past its last measurement is not a sighting (docs/DESIGN.md 6.9).
  void remember(const SkeletonFrame& frame, double t, std::uint32_t sighted = kEveryJoint) noexcept;
  static constexpr std::uint32_t kEveryJoint = (std::uint32_t{1} << kJointCount) - 1U;
  /// Forgets everything seen.
  void reset() noexcept;

  [[nodiscard]] const CarrySettings& settings() const noexcept { return settings_; }

 private:
  [[nodiscard]] bool seen_recently(Joint j, double t, const CollisionChecker& robot) noexcept;

  CarrySettings settings_;
  std::array<Eigen::Vector3d, kJointCount> last_offset_{};    // last observed joint − parent
  std::array<double, kJointCount> last_seen_{};               // when, s (−inf: never)
  std::array<Eigen::Vector3d, kJointCount> last_position_{};  // where it was last observed
  std::array<bool, kJointCount> vanished_near_robot_{};       // ... was that near the robot's sweep
  std::array<double, kJointCount> near_checked_at_{};         // the last_seen_ that answer is for
};

}  // namespace sweepwatch
