#include "sweepwatch/eval/run_targets.hpp"

namespace sweepwatch {
namespace {

TargetVerdict met_if(bool met) noexcept { return met ? TargetVerdict::Met : TargetVerdict::Missed; }

}  // namespace

const char* to_string(TargetVerdict verdict) noexcept {
  switch (verdict) {
    case TargetVerdict::NotApplicable: return "";
    case TargetVerdict::Met: return "met";
    case TargetVerdict::Missed: return "missed";
  }
  return "";
}

RunTargets judge_targets(const TargetFacts& f) noexcept {
  RunTargets t;
  if (f.closed_loop) t.no_contact_while_moving = met_if(f.closed_loop->contacts_moving == 0);
  if (f.true_contact) t.no_missed_contact = met_if(f.outcome != RunOutcome::Missed);
  if (f.closest_approach_m >= f.robot_margin_m + kClearBeyondMargin_m)
    t.no_stop_when_clear = met_if(f.stop_frames == 0 && (!f.closed_loop || f.closed_loop->stop_frames == 0));
  if (!f.true_contact && f.closed_loop) t.productivity = met_if(f.closed_loop->productivity >= kMinProductivity);
  return t;
}

}  // namespace sweepwatch
