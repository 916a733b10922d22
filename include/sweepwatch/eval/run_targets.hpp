#pragma once
/// \file
/// The targets every run of a suite is judged by (issue 12, "Measured"; EVALUATION.md, "Close
/// work"): no contact while the robot moves (closed loop), no missed contact (open loop), no stop
/// in a run that passes well clear of the robot's margin, and the robot's productivity in runs
/// without contact. Each is met, missed, or does not apply to the run.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "sweepwatch/eval/run_outcome.hpp"

namespace sweepwatch {

/// A run whose closest approach (ground truth, the robot on its plan, no margin) is at least this
/// far beyond the robot's margin must not be stopped for a predicted collision (`slow` is allowed).
inline constexpr double kClearBeyondMargin_m = 0.05;
/// Planned schedule seconds completed per scenario second, closed loop, in a run without contact.
inline constexpr double kMinProductivity = 0.90;

enum class TargetVerdict : std::uint8_t { NotApplicable, Met, Missed };

/// "met", "missed", or "" when the target does not apply.
[[nodiscard]] const char* to_string(TargetVerdict verdict) noexcept;

/// What the targets are decided by: the open-loop run (the robot on its plan, whose ground truth
/// makes a run a contact run or a contact-free one, and gives its closest approach) and, when the
/// run was also made closed loop, that one.
struct TargetFacts {
  bool true_contact = false;         ///< open loop: the plan's robot touches the person
  double closest_approach_m = 0.0;   ///< open loop, surface to surface, without the margin
  double robot_margin_m = 0.0;
  RunOutcome outcome = RunOutcome::Clear;  ///< open loop
  std::size_t stop_frames = 0;       ///< open loop: frames with a stop for a predicted collision
  struct ClosedLoop {
    std::size_t contacts_moving = 0;
    std::size_t stop_frames = 0;     ///< frames with a stop for a predicted collision
    double productivity = 1.0;
  };
  std::optional<ClosedLoop> closed_loop;
};

struct RunTargets {
  /// Closed loop: no true contact while the touching link moved (faster than 0.05 m/s).
  TargetVerdict no_contact_while_moving = TargetVerdict::NotApplicable;
  /// Open loop, a run with contact: predicted in time or stopped blind, never missed.
  TargetVerdict no_missed_contact = TargetVerdict::NotApplicable;
  /// Closest approach ≥ margin + kClearBeyondMargin_m: no stop for a predicted collision, in
  /// either loop.
  TargetVerdict no_stop_when_clear = TargetVerdict::NotApplicable;
  /// Contact-free (open loop): closed-loop productivity ≥ kMinProductivity.
  TargetVerdict productivity = TargetVerdict::NotApplicable;
};

[[nodiscard]] RunTargets judge_targets(const TargetFacts& facts) noexcept;

}  // namespace sweepwatch
