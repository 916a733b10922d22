#pragma once
/// \file
/// The watchdog of §4: for every skeleton frame, filter (§3.2) → repair (§3.4) → prediction →
/// boundary curves (§3.3) → human sweep (§3.5) → spatio-temporal check against the robot's
/// sweep on the same clock → verdict. A const robot sweep and settings, plus workspaces
/// allocated once: the per-frame call allocates nothing and throws nothing.

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "sweepwatch/collision/collision_check.hpp"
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
};

/// How the future is obtained (§3, §4).
enum class PredictionMode : std::uint8_t {
  /// The paper's emulation: the previous accepted frame is the present (at the newest frame's
  /// time t), the newest frame is the prediction, at t + prediction_shift_s.
  Paper = 0,
  /// No prediction: the sweep between the last two accepted frames at their own times.
  None,
  /// Beyond the paper: the body (the mean of neck and hips) continues at its velocity for the
  /// whole shift; each limb and head joint moves with the body
  /// and continues its own velocity relative to it for at most limb_horizon_s (hands and feet
  /// swing and turn; they rarely keep a direction for half a second). Displacements are capped at
  /// max_prediction_speed_mps · shift. Velocities are the frame-to-frame differences of the
  /// accepted frames, smoothed exponentially with time constant velocity_time_constant_s (a
  /// tracker's 1–2 cm noise over 37 ms is ~0.5 m/s of false velocity); a joint repaired in either
  /// frame has no velocity of its own. The sweep runs from the
  /// newest frame at its time t to the predicted pose at t + prediction_shift_s.
  ConstantVelocity,
};

struct MonitorSettings {
  double grid_spacing_m = kDefaultGridSpacing_m;
  PredictionMode prediction = PredictionMode::Paper;
  double prediction_shift_s = 0.5;  ///< Paper / ConstantVelocity: how far ahead the prediction reaches
  /// ConstantVelocity: joint speeds above this are capped (ISO 13855's approach speed of the body, 1.6 m/s)
  double max_prediction_speed_mps = 1.6;
  double limb_horizon_s = 0.2;  ///< ConstantVelocity: how long a limb keeps its own velocity
  double velocity_time_constant_s = 0.1;  ///< ConstantVelocity: smoothing of the velocity estimate
  double stale_timeout_s = 0.111;   ///< no accepted frame for longer → Stop (default: 3 periods at 27 Hz)
  double stop_horizon_s = 0.3;      ///< predicted contact sooner than this → Stop, later → Warning
  /// Beyond the paper's per-frame repair: a joint that disappears keeps its last observed offset
  /// from its parent for up to this long (then §3.4's mapping onto the ancestor takes over). A
  /// hand hidden behind the robot stays a hand instead of collapsing onto the elbow. The trunk too:
  /// a hidden hip keeps its offset from the neck, a hidden neck from the hips' midpoint. Such
  /// joints are Repaired with mapped_to = themselves. 0 disables.
  double carry_hidden_s = 0.3;
  /// A joint that vanished within this of the robot's sweep (any time of its schedule) is carried
  /// for as long as it stays hidden: a hand hidden by the very link it reaches for must not be
  /// repaired away onto the elbow (the dither test's miss, EVALUATION.md). 0 disables.
  double carry_near_robot_m = 0.15;
  /// A hidden hand keeps its last offset from the elbow for as long as it stays hidden (stale,
  /// but never shorter than the arm) instead of collapsing onto the elbow after carry_hidden_s.
  bool carry_hands_while_hidden = true;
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
    return settings_.prediction == PredictionMode::ConstantVelocity && have_previous_ ? &predicted_ : nullptr;
  }
  [[nodiscard]] const MonitorSettings& settings() const noexcept { return settings_; }

 private:
  void begin_event(double time, bool has_frame) noexcept;
  void apply_staleness(VerdictReason held_reason) noexcept;
  void predict_constant_velocity(double t) noexcept;
  std::uint8_t carry_hidden_joints(double t) noexcept;
  void remember_observed_joints(double t) noexcept;

  MonitorSettings settings_;
  const SweptVolume& robot_;
  CollisionChecker checker_;
  SweptVolume human_;
  CurveSet previous_;
  CurveSet current_;
  CurveSet predicted_;
  SkeletonFrame previous_frame_{};
  std::array<Eigen::Vector3d, kJointCount> velocity_{};  // smoothed joint velocities, m/s
  std::array<Eigen::Vector3d, kJointCount> last_offset_{};  // last observed joint − parent
  std::array<double, kJointCount> last_seen_{};             // when, s (−inf: never)
  std::array<Eigen::Vector3d, kJointCount> last_position_{};  // where it was last observed
  std::array<bool, kJointCount> vanished_near_robot_{};      // ... was that near the robot's sweep
  std::array<double, kJointCount> near_checked_at_{};        // last_seen_ the answer is for
  bool have_velocity_ = false;
  SkeletonFrame predicted_frame_{};
  bool have_previous_ = false;
  double previous_time_ = 0.0;
  double last_frame_time_ = -std::numeric_limits<double>::infinity();
  double last_accepted_time_ = -std::numeric_limits<double>::infinity();
  Verdict last_verdict_ = Verdict::Stop;
  VerdictReason last_reason_ = VerdictReason::NoData;
  bool recovering_ = false;  // a "no data" stop was given since the last accepted frame
  std::uint64_t sequence_ = 0;
  MonitorEvent event_;
};

const char* to_string(Verdict v) noexcept;
const char* to_string(VerdictReason r) noexcept;
const char* to_string(PredictionMode m) noexcept;
/// "paper", "none" or "constant-velocity"; false when the name is unknown.
bool prediction_mode_from_name(std::string_view name, PredictionMode& mode) noexcept;

}  // namespace sweepwatch
