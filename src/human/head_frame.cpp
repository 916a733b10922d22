#include "sweepwatch/human/head_frame.hpp"

namespace sweepwatch {

HeadFrame head_frame(const SkeletonFrame& f, const TorsoFrame& torso, const BodyDimensions& dims) noexcept {
  HeadFrame h;
  const Eigen::Vector3d pn = f[Joint::Nose].position;
  Eigen::Vector3d pl;
  Eigen::Vector3d pr;
  if (f[Joint::LEye].observed() && f[Joint::REye].observed()) {
    pl = f[Joint::LEye].position;
    pr = f[Joint::REye].position;
    h.source = HeadFrameSource::Eyes;
  } else if (f[Joint::LEar].observed() && f[Joint::REar].observed()) {
    pl = f[Joint::LEar].position;
    pr = f[Joint::REar].position;
    h.source = HeadFrameSource::Ears;
  } else if (f[Joint::LEar].observed()) {
    pl = f[Joint::LEar].position;
    pr = pn;
    h.source = HeadFrameSource::NoseLeftEar;
  } else if (f[Joint::REar].observed()) {
    pl = pn;
    pr = f[Joint::REar].position;
    h.source = HeadFrameSource::NoseRightEar;
  } else {
    pl = torso.T * dims.neck_left_torso;   // BP10
    pr = torso.T * dims.neck_right_torso;  // BP7
    h.source = HeadFrameSource::NeckPoints;
  }
  const Eigen::Vector3d hi = f[Joint::Neck].position - pn;  // eq. 11
  Eigen::Vector3d hx = pl - pr;                             // eq. 12
  Eigen::Vector3d hz = hi.cross(hx);                        // eq. 13
  constexpr double kTiny = 1e-9;
  if (hx.norm() < kTiny || hi.norm() < kTiny || hz.norm() < 1e-6 * hi.norm() * hx.norm()) {
    hx = torso.u_y();
    hz = torso.u_z();
    h.source = HeadFrameSource::TorsoFallback;
  } else {
    hx.normalize();
    hz.normalize();
  }
  const Eigen::Vector3d hy = hz.cross(hx);  // eq. 14
  h.T = frame_from_axes(hx, hy, hz, pn);    // eq. 15
  return h;
}

}  // namespace sweepwatch
