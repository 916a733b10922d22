#pragma once
/// \file
/// One tracker frame: 18 joints (COCO-18 order) with position, confidence and status.

#include <array>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sweepwatch/skeleton/joint.hpp"

namespace sweepwatch {

/// Where a joint's position comes from.
enum class JointStatus : std::uint8_t {
  Missing = 0,  ///< not delivered by the tracker (or removed); position is NaN
  Observed,     ///< delivered by the tracker
  Repaired,     ///< filled in by the repair of §3.4; JointState::mapped_to says from where
};

/// One joint of a frame.
struct JointState {
  /// Position in metres, in the frame the SkeletonFrame is expressed in (camera or world).
  /// NaN while Missing, so that a missing joint can never leak into geometry as a zero vector.
  Eigen::Vector3d position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  float confidence = 0.0F;  ///< tracker confidence in [0, 1]; 0 while Missing
  JointStatus status = JointStatus::Missing;
  /// For a Repaired joint: the joint whose position (or rule) it was given. Equal to the
  /// joint itself otherwise.
  Joint mapped_to = Joint::Neck;

  [[nodiscard]] bool missing() const noexcept { return status == JointStatus::Missing; }
  [[nodiscard]] bool observed() const noexcept { return status == JointStatus::Observed; }
  [[nodiscard]] bool repaired() const noexcept { return status == JointStatus::Repaired; }
  /// Has a usable position (observed or repaired).
  [[nodiscard]] bool present() const noexcept { return status != JointStatus::Missing; }
};

/// A skeleton as delivered by one camera at one instant.
struct SkeletonFrame {
  double timestamp = 0.0;        ///< seconds on the monotonic clock of the recording
  std::uint32_t camera_id = 0;   ///< which camera saw it
  std::uint32_t person_id = 0;   ///< which tracked person (0 when only one)
  std::array<JointState, kJointCount> joints{};

  [[nodiscard]] JointState& operator[](Joint j) noexcept { return joints[index(j)]; }
  [[nodiscard]] const JointState& operator[](Joint j) const noexcept { return joints[index(j)]; }

  /// Marks joint j as observed at p with confidence c (clamped to [0, 1]).
  void observe(Joint j, const Eigen::Vector3d& p, float c = 1.0F) noexcept;
  /// Marks joint j as missing (position NaN, confidence 0).
  void clear(Joint j) noexcept;
  /// Moves every present joint by T (e.g. T_world_camera); missing joints stay NaN.
  void transform(const Eigen::Isometry3d& T) noexcept;
  /// Number of joints with the given status.
  [[nodiscard]] std::size_t count(JointStatus s) const noexcept;
};

}  // namespace sweepwatch
