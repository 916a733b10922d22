#pragma once
/// \file
/// Occlusion repair of §3.4: a missing joint takes the position of its nearest present ancestor
/// (Fig. 5 a, b), and the nose is approximated from the eyes, ears or neck (§3.3).

#include <cstdint>

#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// Outcome of repairing one frame.
enum class [[nodiscard]] RepairStatus : std::uint8_t {
  Repaired = 0,  ///< every joint now has a position (possibly none needed repair)
  NeckMissing,   ///< the root of the hierarchy is missing: nothing to map onto
  RHipMissing,   ///< the torso frame (eqs 1–7) needs both hips
  LHipMissing,
};

/// Result of repair(). `joints_repaired` counts joints changed from Missing to Repaired.
struct [[nodiscard]] RepairResult {
  RepairStatus status = RepairStatus::Repaired;
  std::uint8_t joints_repaired = 0;

  [[nodiscard]] bool ok() const noexcept { return status == RepairStatus::Repaired; }
};

/// Repairs `frame` in place. Requires the neck and both hips (observed, or already filled in by
/// the caller, e.g. the monitor's carrying of briefly hidden joints); otherwise leaves the frame
/// unchanged and reports why. Then:
/// - a missing nose is approximated (§3.3) from the observed eyes (their mean), else the observed
///   ears (their mean, moved `nose_ahead_of_ears_m` forward along u_z), else the neck (moved
///   `nose_above_neck_m` up along −u_x and `nose_ahead_of_neck_m` forward); mapped_to names the
///   eye, ear or neck used;
/// - every other missing joint takes the position of its parent (itself possibly repaired), so it
///   lands on its nearest observed ancestor; mapped_to names that ancestor (Fig. 5 a, b).
/// Repaired joints get confidence 0. Allocation-free.
RepairResult repair(SkeletonFrame& frame, const BodyProfile& profile) noexcept;

/// Human-readable reason, e.g. "neck missing".
const char* to_string(RepairStatus s) noexcept;

}  // namespace sweepwatch
