#pragma once
/// \file
/// The torso frame of §3.3, eqs 1–7: origin at the neck P1, u_x down the torso to the hips'
/// midpoint, u_z the chest normal (forward), u_y = u_z × u_x to the person's left.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sweepwatch {

/// Torso frame in the frame of its input points (camera or world).
struct TorsoFrame {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  ///< T_input_torso, columns u_x u_y u_z, origin P1
  bool degenerate = false;  ///< neck and hips (nearly) collinear or coincident: a fall-back basis was used

  [[nodiscard]] Eigen::Vector3d u_x() const { return T.linear().col(0); }  ///< down the torso
  [[nodiscard]] Eigen::Vector3d u_y() const { return T.linear().col(1); }  ///< to the person's left
  [[nodiscard]] Eigen::Vector3d u_z() const { return T.linear().col(2); }  ///< forward (chest normal)
};

/// The frame with unit axes x, y, z (right-handed, orthonormal) and origin o: [x y z o; 0 0 0 1]
/// as in eqs 7 and 15.
Eigen::Isometry3d frame_from_axes(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z,
                                  const Eigen::Vector3d& origin) noexcept;

/// Eqs 1–7 from the neck P1 and the hips P8 (right), P11 (left). Always finite: when the three
/// points are collinear (|u_z| < 1e-9 before normalisation) u_z is chosen perpendicular to u_x
/// and to the axis of the input frame least aligned with u_x; when the hips' midpoint coincides
/// with the neck, u_x = −z of the input frame. Both cases set `degenerate`.
TorsoFrame torso_frame(const Eigen::Vector3d& p1_neck, const Eigen::Vector3d& p8_rhip,
                       const Eigen::Vector3d& p11_lhip) noexcept;

}  // namespace sweepwatch
