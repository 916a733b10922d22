#pragma once
/// \file
/// The outcome of one run against its ground truth — the one classification `eval` counts and
/// `demo` prints. With a true contact: predicted in time, stopped blind or missed; without one:
/// clear or a false alarm.

#include <cstdint>
#include <optional>

namespace sweepwatch {

enum class RunOutcome : std::uint8_t {
  PredictedInTime,  ///< a stop for a predicted collision came before the first true contact
  StoppedBlind,     ///< not predicted in time, but a stop (the fail-safe "no data" one) was in force at the contact
  Missed,           ///< a true contact with neither
  Clear,            ///< no true contact and no stop for a predicted collision
  FalseAlarm,       ///< no true contact, but a stop for a predicted collision
};

/// What a run's outcome is decided by.
struct OutcomeFacts {
  std::optional<double> first_contact_s;  ///< the first true contact; none in a contact-free run
  std::optional<double> first_stop_s;     ///< the first stop for a predicted collision
  /// The verdict of the last event at or before the first contact was a stop, of any reason.
  bool stop_in_force_at_contact = false;
};

/// Predicted in time only when the first stop came strictly before the contact: a stop at the
/// contact's own moment is not in time (it is stopped blind when a stop was in force then).
[[nodiscard]] RunOutcome classify_run(const OutcomeFacts& facts) noexcept;

/// "collision predicted in time", "stopped blind: a no-data stop in force at contact",
/// "MISSED: no stop before contact", "clear, as it should be", "false alarm: stop without contact".
[[nodiscard]] const char* to_string(RunOutcome outcome) noexcept;

}  // namespace sweepwatch
