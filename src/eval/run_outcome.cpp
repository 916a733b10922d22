#include "sweepwatch/eval/run_outcome.hpp"

namespace sweepwatch {

RunOutcome classify_run(const OutcomeFacts& f) noexcept {
  if (!f.first_contact_s) return f.first_stop_s ? RunOutcome::FalseAlarm : RunOutcome::Clear;
  if (f.first_stop_s && *f.first_stop_s < *f.first_contact_s) return RunOutcome::PredictedInTime;
  return f.stop_in_force_at_contact ? RunOutcome::StoppedBlind : RunOutcome::Missed;
}

const char* to_string(RunOutcome o) noexcept {
  switch (o) {
    case RunOutcome::PredictedInTime: return "collision predicted in time";
    case RunOutcome::StoppedBlind: return "stopped blind: a no-data stop in force at contact";
    case RunOutcome::Missed: return "MISSED: no stop before contact";
    case RunOutcome::Clear: return "clear, as it should be";
    case RunOutcome::FalseAlarm: return "false alarm: stop without contact";
  }
  return "?";
}

}  // namespace sweepwatch
