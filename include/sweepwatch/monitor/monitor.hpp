#pragma once
/// \file
/// The watchdog of §4: for every skeleton frame, filter (§3.2) → carry hidden joints → repair
/// (§3.4) → boundary curves (§3.3) → prediction → human sweep (§3.5) → spatio-temporal check
/// against the robot's sweep on the same clock → verdict. A const robot sweep and settings, plus
/// workspaces allocated once: the per-frame call allocates nothing and throws nothing. The
/// prediction and the carry are their own types (prediction/); this file owns the verdict, the
/// staleness fail-safe and the order of the stages.

#include <cstdint>
#include <limits>

#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/prediction/constant_velocity_predictor.hpp"
#include "sweepwatch/prediction/hidden_joint_carry.hpp"
#include "sweepwatch/prediction/prediction_settings.hpp"
#include "sweepwatch/skeleton/body_continuity.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/frame_cleaning.hpp"
#include "sweepwatch/sweep/curve_set.hpp"
#include "sweepwatch/sweep/sweep.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

/// What the robot should do.
enum class Verdict : std::uint8_t {
  Clear = 0,  ///< no contact predicted: continue
  Warning,    ///< contact predicted, but later than the stop horizon: slow down
  Stop,       ///< contact predicted within the stop horizon, or the watchdog cannot see: protective stop
};

/// Why the verdict is what it is.
enum class VerdictReason : std::uint8_t {
  NoCollision = 0,     ///< the human sweep does not meet the robot's
  CollisionPredicted,  ///< it does (see MonitorEvent::collision)
  NoData,              ///< no accepted frame for longer than the stale timeout (or none yet)
  HeldAfterRejection,  ///< this frame was rejected; the previous verdict stands (within the timeout)
  TimeNotIncreasing,   ///< the frame's time is not after the previous frame's: dropped
  SweepFailed,         ///< the sweep could not be built (e.g. a patch too large): treated as stop
  /// The frame's trunk moved farther since the last accepted frame than a person can (another
  /// person under the same id, an identity swap): stop, and the next frame cannot clear alone.
  NotOneBody,  // the last: kVerdictReasonCount follows it
};
inline constexpr int kVerdictReasonCount = static_cast<int>(VerdictReason::NotOneBody) + 1;
inline constexpr int kVerdictCount = static_cast<int>(Verdict::Stop) + 1;

struct MonitorSettings {
  double grid_spacing_m = kDefaultGridSpacing_m;
  PredictionSettings prediction{};
  CarrySettings carry{};
  double stale_timeout_s = 0.111;  ///< no accepted frame for longer → Stop (default: 3 periods at 27 Hz)
  double stop_horizon_s = 0.3;     ///< predicted contact sooner than this → Stop, later → Warning
  CollisionOptions collision{};
  BodyProfile profile = default_adult_profile();
  SweepOptions sweep{};
};

/// Milliseconds spent per submodule on one frame (the columns of Table II).
struct FrameTiming {
  double filter_repair_ms = 0.0;
  double curves_ms = 0.0;
  double sweep_ms = 0.0;
  double check_ms = 0.0;
  double total_ms = 0.0;
};

/// Everything the monitor says about one frame (or one tick without a frame).
struct MonitorEvent {
  double time = 0.0;            ///< frame (or tick) time, s
  std::uint64_t sequence = 0;   ///< 0, 1, 2, ... over all events
  bool has_frame = false;       ///< false for a tick
  std::uint32_t camera_id = 0;
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  bool frame_accepted = false;
  CleanResult clean{};           ///< filter and repair outcome of this frame
  ContinuityResult continuity{};  ///< this frame's trunk against the last accepted frame's
  SkeletonFrame repaired{};      ///< the frame after repair (joints mapped as recorded)
  CollisionResult collision{};   ///< valid when reason == CollisionPredicted
  double time_to_contact_s = std::numeric_limits<double>::infinity();
  double window_begin_s = 0.0;   ///< time span the human sweep covers
  double window_end_s = 0.0;
  double since_accepted_s = std::numeric_limits<double>::infinity();  ///< age of the last accepted frame
  FrameTiming timing{};
};

/// The per-frame watchdog. `robot` is the robot's swept volume for the whole schedule, on the
/// same clock as the frames' timestamps, on the grid of settings.grid_spacing_m.
class Monitor {
 public:
  /// Throws std::invalid_argument for inconsistent settings (grid mismatch, non-positive times).
  /// `robot` must outlive the monitor and not change (the checker's mask is built from it once).
  Monitor(const MonitorSettings& settings, const SweptVolume& robot);

  /// Processes one frame (positions in the world frame). Allocation-free in steady state.
  const MonitorEvent& process(const SkeletonFrame& frame) noexcept;
  /// A clock tick without a frame: Stop with NoData when the last accepted frame is older than
  /// the stale timeout, otherwise the previous verdict and reason hold. After such a stop, the
  /// first accepted frame cannot give Clear on its own (its sweep starts from a stale pose).
  const MonitorEvent& tick(double now) noexcept;

  [[nodiscard]] const MonitorEvent& last_event() const noexcept { return event_; }
  /// The human sweep of the last accepted frame.
  [[nodiscard]] const SweptVolume& human_sweep() const noexcept { return human_; }
  /// Boundary curves of the last accepted frame (world, m); empty layout before the first.
  [[nodiscard]] const CurveSet& newest_curves() const noexcept { return previous_; }
  /// ConstantVelocity: the curves of the predicted pose the last sweep ran to; nullptr in the
  /// other modes or before the first accepted frame.
  [[nodiscard]] const CurveSet* predicted_curves() const noexcept {
    return settings_.prediction.mode == PredictionMode::ConstantVelocity && have_previous_ ? &predicted_ : nullptr;
  }
  [[nodiscard]] const MonitorSettings& settings() const noexcept { return settings_; }

 private:
  void begin_event(double time, bool has_frame) noexcept;
  void apply_staleness(VerdictReason held_reason) noexcept;
  void stop_because_sweep_failed() noexcept;
  void stop_because_not_one_body() noexcept;

  MonitorSettings settings_;
  const SweptVolume& robot_;
  CollisionChecker checker_;
  SweptVolume human_;
  CurveSet previous_;
  CurveSet current_;
  CurveSet predicted_;
  HiddenJointCarry carry_;
  BodyContinuity continuity_;
  ConstantVelocityPredictor predictor_;
  SkeletonFrame predicted_frame_{};
  bool have_previous_ = false;
  double previous_time_ = 0.0;
  double last_frame_time_ = -std::numeric_limits<double>::infinity();
  double last_accepted_time_ = -std::numeric_limits<double>::infinity();
  Verdict last_verdict_ = Verdict::Stop;
  VerdictReason last_reason_ = VerdictReason::NoData;
  bool recovering_ = false;  // a "no data" stop was given since the last accepted frame
  bool new_body_ = false;    // a new body was seen and has not had two frames accepted (NotOneBody)
  std::uint64_t sequence_ = 0;
  MonitorEvent event_;
};

const char* to_string(Verdict v) noexcept;
const char* to_string(VerdictReason r) noexcept;

}  // namespace sweepwatch
