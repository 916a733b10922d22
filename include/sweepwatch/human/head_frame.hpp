#pragma once
/// \file
/// The head frame of §3.3, eqs 11–17: origin at the nose, h_x from the rightmost to the leftmost
/// head point, h_z = h_i × h_x forward (h_i from the nose to the neck), h_y = h_z × h_x up.

#include <cstdint>

#include <Eigen/Geometry>

#include "sweepwatch/skeleton/torso_frame.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// Which pair of points defined h_x, in the paper's order of preference.
enum class HeadFrameSource : std::uint8_t {
  Eyes = 0,       ///< both eyes observed
  Ears,           ///< both ears observed
  NoseLeftEar,    ///< nose (P_R) and left ear (P_L)
  NoseRightEar,   ///< right ear (P_R) and nose (P_L)
  NeckPoints,     ///< BP7 (P_R) and BP10 (P_L) of eqs 8–9
  TorsoFallback,  ///< degenerate geometry: the torso frame's axes were used
};

struct HeadFrame {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  ///< columns h_x h_y h_z, origin P_n (nose)
  HeadFrameSource source = HeadFrameSource::Eyes;
};

/// Eqs 11–17 for a repaired frame (the nose present, observed or approximated). Only observed
/// eyes and ears count for the choice of pair. Always finite: when h_i and h_x are (nearly)
/// parallel or zero, the torso frame's axes are used (u_y, −u_x, u_z).
HeadFrame head_frame(const SkeletonFrame& frame, const TorsoFrame& torso, const BodyDimensions& dims) noexcept;

}  // namespace sweepwatch
