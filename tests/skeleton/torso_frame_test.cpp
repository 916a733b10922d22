#include "sweepwatch/skeleton/torso_frame.hpp"

#include <gtest/gtest.h>

namespace sweepwatch {
namespace {

TEST(TorsoFrame, UprightPersonFacingPlusX) {
  // Neck above the hips' midpoint, right hip at −y: facing +x, left is +y (docs/DESIGN.md).
  const TorsoFrame f = torso_frame({0, 0, 1.5}, {0, -0.1, 1.0}, {0, 0.1, 1.0});
  EXPECT_FALSE(f.degenerate);
  EXPECT_TRUE(f.u_x().isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(f.u_z().isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(f.u_y().isApprox(Eigen::Vector3d(0, 1, 0)));
  // eq. 8: BP7 is 7 cm above the neck and 8 cm to the right.
  EXPECT_TRUE((f.T * Eigen::Vector3d(-0.07, -0.08, 0)).isApprox(Eigen::Vector3d(0, -0.08, 1.57)));
}

TEST(TorsoFrame, IsFrameIndependent) {
  const Eigen::Vector3d p1(0.1, 0.2, 1.4), p8(0.05, 0.05, 0.9), p11(0.2, 0.3, 0.95);
  const Eigen::Isometry3d T = Eigen::Translation3d(1, -2, 3) * Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized());
  const TorsoFrame a = torso_frame(p1, p8, p11);
  const TorsoFrame b = torso_frame(T * p1, T * p8, T * p11);
  EXPECT_TRUE(b.T.matrix().isApprox((T * a.T).matrix(), 1e-12));
  EXPECT_TRUE(a.T.linear().isUnitary(1e-12));
  EXPECT_NEAR(a.T.linear().determinant(), 1.0, 1e-12);
}

TEST(TorsoFrame, DegenerateInputGivesAFiniteRightHandedFrame) {
  for (const auto& pts : {std::array<Eigen::Vector3d, 3>{Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d(0, 0, 0.5)},
                          std::array<Eigen::Vector3d, 3>{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1)},
                          std::array<Eigen::Vector3d, 3>{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, -0.1, 1), Eigen::Vector3d(0, 0.1, 1)}}) {
    const TorsoFrame f = torso_frame(pts[0], pts[1], pts[2]);
    EXPECT_TRUE(f.degenerate);
    EXPECT_TRUE(f.T.matrix().allFinite());
    EXPECT_TRUE(f.T.linear().isUnitary(1e-12));
    EXPECT_NEAR(f.T.linear().determinant(), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace sweepwatch
