#pragma once
/// \file
/// Can this frame be the body of the previous ones? One camera stream is one person (until
/// several people are tracked, issue 13); a tracker that swaps identities, or two people's frames
/// interleaved under one id, moves the whole trunk farther in one frame period than a person can.
/// Such a frame must not produce `clear` (issue 16: alternating frames read `clear` on 58 of 116
/// frames of a true contact). Judged on trunk joints the tracker observed in both frames, never on
/// carried or repaired ones (those follow the body by construction), against the last accepted
/// frame's. The joint that moved least (against what it could have moved in that time) decides:
/// a single wild joint cannot make a jump; a swap is found whenever the whole trunk moved.
/// Fixed size: allocation-free.

#include <array>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// The trunk: neck, shoulders, hips (COCO-18).
inline constexpr std::array<Joint, 5> kTrunkJoints = {Joint::Neck, Joint::RShoulder, Joint::LShoulder, Joint::RHip, Joint::LHip};

struct ContinuitySettings {
  /// Fastest a trunk joint moves: a sprint start (ISO 13855's approach speed is 1.6 m/s).
  double max_trunk_speed_mps = 3.0;
  /// Added to speed × time: tracker noise and skeleton-model jitter between frames.
  double allowance_m = 0.15;
};

struct [[nodiscard]] ContinuityResult {
  bool same_body = true;    ///< false: no human moves so far in so little time
  std::uint8_t compared = 0;  ///< trunk joints observed now and remembered (0: nothing to judge)
  double jump_m = 0.0;      ///< the smallest displacement among them
  double limit_m = std::numeric_limits<double>::infinity();  ///< what that joint could have moved
};

class BodyContinuity {
 public:
  explicit BodyContinuity(const ContinuitySettings& settings = {}) noexcept : settings_(settings) {}

  /// Judges `frame` (its observed trunk joints, at frame.timestamp) against what was remembered.
  [[nodiscard]] ContinuityResult judge(const SkeletonFrame& frame) const noexcept;
  /// Remembers the trunk joints an accepted frame observed, with its time, and forgets the others:
  /// the next frame is judged against this one alone.
  void remember(const SkeletonFrame& frame) noexcept;
  /// Forgets everything: the next frame starts a new body.
  void reset() noexcept;

 private:
  struct Seen {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double time = -std::numeric_limits<double>::infinity();
  };
  ContinuitySettings settings_;
  std::array<Seen, kTrunkJoints.size()> seen_{};
};

}  // namespace sweepwatch
