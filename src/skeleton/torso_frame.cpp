#include "sweepwatch/skeleton/torso_frame.hpp"

namespace sweepwatch {
namespace {
constexpr double kTiny = 1e-9;

// A unit vector perpendicular to the unit vector a, from the input axis least aligned with it.
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& a) noexcept {
  Eigen::Index axis = 0;
  a.cwiseAbs().minCoeff(&axis);
  return a.cross(Eigen::Vector3d::Unit(axis)).normalized();
}
}  // namespace

Eigen::Isometry3d frame_from_axes(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z,
                                  const Eigen::Vector3d& origin) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = origin;
  return T;
}

TorsoFrame torso_frame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p8, const Eigen::Vector3d& p11) noexcept {
  TorsoFrame f;
  const Eigen::Vector3d u18 = p8 - p1;                    // eq. 1
  const Eigen::Vector3d u111 = p11 - p1;                  // eq. 2
  Eigen::Vector3d uz = u18.cross(u111);                   // eq. 3
  const Eigen::Vector3d mid = 0.5 * (p8 + p11);           // eq. 4
  Eigen::Vector3d ux = mid - p1;                          // eq. 5
  if (ux.norm() < kTiny) {
    ux = -Eigen::Vector3d::UnitZ();
    f.degenerate = true;
  } else {
    ux.normalize();
  }
  if (uz.norm() < kTiny) {
    uz = any_perpendicular(ux);
    f.degenerate = true;
  } else {
    uz.normalize();
  }
  // u_x ⟂ u_z holds exactly for non-degenerate input (the midpoint lies in the torso plane);
  // re-orthogonalise against round-off and the fall-back cases.
  uz = (uz - uz.dot(ux) * ux).normalized();
  const Eigen::Vector3d uy = uz.cross(ux);  // eq. 6
  f.T = frame_from_axes(ux, uy, uz, p1);    // eq. 7
  return f;
}

}  // namespace sweepwatch
