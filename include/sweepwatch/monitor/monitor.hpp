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
#include <optional>
#include <vector>

#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/monitor/reaction.hpp"
#include "sweepwatch/monitor/separation.hpp"
#include "sweepwatch/monitor/speed_governor.hpp"
#include "sweepwatch/prediction/constant_velocity_predictor.hpp"
#include "sweepwatch/prediction/hidden_joint_carry.hpp"
#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sweepwatch/prediction/prediction_settings.hpp"
#include "sweepwatch/prediction/uncertainty_margin.hpp"
#include "sweepwatch/prediction/unplaced_reach.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/robot/schedule_clock.hpp"
#include "sweepwatch/skeleton/body_continuity.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/frame_cleaning.hpp"
#include "sweepwatch/sweep/curve_set.hpp"
#include "sweepwatch/sweep/sweep.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

/// What the robot should do (MonitorEvent::speed_scale says how fast).
enum class Verdict : std::uint8_t {
  Clear = 0,  ///< full speed: no contact predicted (and the speed has recovered)
  Slow,       ///< speed scale in (0, 1): a contact predicted that a stop later could still avoid, or recovering
  Stop,       ///< speed scale 0: a contact the robot could not stop before otherwise, or the watchdog cannot see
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
  NotOneBody,
  /// No contact predicted, but the speed is not back yet: a stop held for resume_after_s, or the
  /// scale rising at speed_ramp_up_per_s (ReactionSettings).
  Resuming,
  /// A live cell's robot has sent no joint state within its timeout (lose_robot_state()): the
  /// monitor does not know where the robot is, so it stops until a state arrives again (and the
  /// speed then comes back through the reaction's hysteresis, as after any stop). `no data` takes
  /// precedence: without frames the monitor cannot see the person either.
  NoRobotState,
  /// A live cell's robot is farther from every planned configuration near where it should be on
  /// its schedule than the cell's tolerance (robot/schedule_tracker.hpp): its sweep says nothing of
  /// where it is, so stop, as with NoRobotState, until a state on the schedule arrives.
  RobotOffSchedule,
  /// Several people (PeopleMonitor): a skeleton matched no expected person and no monitor was
  /// free for it within the stale timeout: someone is in the cell whom nobody watches, so stop.
  TooManyPeople,  // the last: kVerdictReasonCount follows it
};
inline constexpr int kVerdictReasonCount = static_cast<int>(VerdictReason::TooManyPeople) + 1;
inline constexpr int kVerdictCount = static_cast<int>(Verdict::Stop) + 1;

struct MonitorSettings {
  double grid_spacing_m = kDefaultGridSpacing_m;
  PredictionSettings prediction{};
  /// PredictionMode::Estimator: the joint estimator, one CameraNoise per camera id the monitor
  /// takes (a frame of another camera is counted and contributes nothing).
  EstimatorSettings estimator{};
  CarrySettings carry{};
  double stale_timeout_s = 0.111;  ///< no accepted frame for longer → Stop (default: 3 periods at 27 Hz)
  ReactionSettings reaction{};     ///< how a predicted contact becomes a speed scale (reaction.hpp)
  CollisionOptions collision{};
  BodyProfile profile = default_adult_profile();
  /// A frame with a segment out of tolerance: rejected whole (§3.2), or kept without the joints
  /// that explain it (drop_wild_joints), each of which must then be carried from where it was last
  /// seen plausibly (HiddenJointCarry) or the frame is rejected all the same.
  PlausibilityRule plausibility = PlausibilityRule::WholeFrame;
  SweepOptions sweep{};
  /// The check-driven sweep (docs/DESIGN.md 6.3): only the patches and wedges whose
  /// space-time box may meet the robot sweep are sampled; every answer (verdict, contact time,
  /// body part, link, colliding voxel count) equals the full sweep's. False samples everything.
  bool check_driven_sweep = true;
  /// The robot follows the commanded speed scale (closed loop, docs/DESIGN.md 6.6): its schedule
  /// time lags the wall clock, so the check compares each human interval with every schedule time
  /// the robot can reach then (`ScheduleReach`) and reports the contact on the wall clock. False:
  /// the robot runs its plan, schedule time = monitor time (open loop).
  bool closed_loop = false;
  /// Closed loop only: the robot obeys every verdict's speed scale from the verdict's own time on
  /// (the replay's simulated robot), so the reach holds only what it can still be told
  /// (SpeedGovernor::ceiling: a slowed or held robot speeds up no sooner than a verdict may let
  /// it). False (a measured robot, `watch`): it may be told anything.
  bool robot_obeys_verdicts = false;
  /// A limb §3.4 repaired onto an ancestor because nothing supplied its end joint (no camera,
  /// carry or estimate) is swept with its reach: the ball its hidden hand (foot) may be in around
  /// the joint it was repaired onto (prediction/unplaced_reach.hpp; docs/DESIGN.md 6.6). Opt-in:
  /// measured, it stops clear runs (EVALUATION.md, "Closed loop", session 14).
  ReachRule unplaced_reach = ReachRule::Off;
};

/// Milliseconds spent per submodule on one frame (the columns of Table II).
struct FrameTiming {
  double filter_repair_ms = 0.0;
  double curves_ms = 0.0;
  double sweep_ms = 0.0;
  double check_ms = 0.0;
  double total_ms = 0.0;
  /// PredictionMode::Estimator: the estimator's part of the cycle (the frame's update, the estimate,
  /// the prediction and its margins), already inside filter_repair_ms and sweep_ms.
  double estimator_ms = 0.0;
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
  /// PredictionMode::Estimator: the frame reached the estimator (estimator_update holds; and
  /// uncertainty, when the frame was accepted).
  bool estimated = false;
  /// PredictionMode::Estimator: what this frame (after the filter) did to the estimate.
  FrameUpdate estimator_update{};
  /// PredictionMode::Estimator: the extra radius per part the predicted pose grew by.
  PartMargins uncertainty{};
  ContinuityResult continuity{};  ///< this frame's trunk against the last accepted frame's
  SkeletonFrame repaired{};      ///< the frame after repair (joints mapped as recorded)
  /// An accepted frame's limbs given their reach (MonitorSettings::unplaced_reach).
  UnplacedReach reach{};
  /// Valid when reason == CollisionPredicted; its colliding_voxels is 0: open loop the sweep adds
  /// no stay after the earliest contact (docs/DESIGN.md 6.3, "Earliest contact first"), so how
  /// many voxels collide is not known, and no event says it in any mode.
  CollisionResult collision{};
  double time_to_contact_s = std::numeric_limits<double>::infinity();
  /// The commanded speed scale: 0 with Stop, (0, 1) with Slow, 1 with Clear (SpeedGovernor).
  double speed_scale = 0.0;
  /// This cycle's own demand for a predicted contact (valid when reason == CollisionPredicted).
  ReactionDemand demand{};
  double human_speed_mps = 0.0;  ///< v_h used (valid with a predicted contact)
  double robot_speed_mps = 0.0;  ///< v_r used: the robot's fastest point at full scale, now
  /// S: the person's surface to the robot's, now (m); NaN when the robot's state is not known.
  double separation_m = std::numeric_limits<double>::quiet_NaN();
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
  /// `robot_model` (copied; the model without margin) lets the reaction measure the robot's speed
  /// and the separation S from the states given to observe_robot(); without it, or before the
  /// first state, v_r is the stopping profile's reference speed and S is unknown (the reaction
  /// then follows the time to contact alone).
  Monitor(const MonitorSettings& settings, const SweptVolume& robot, const RobotModel* robot_model = nullptr);

  /// Where the robot is now (its planned or, closed loop, its actual state in a replay, measured in
  /// a live cell; with its schedule time and scale): used by the next process() or tick().
  /// Allocation-free.
  void observe_robot(const RobotState& state) noexcept;
  /// The robot's place is unknown — no state arrived within the live cell's timeout
  /// (NoRobotState), or the last one was off its schedule (RobotOffSchedule): every verdict is
  /// Stop with that reason (unless it is NoData) until the next observe_robot(). Allocation-free.
  void lose_robot_state(VerdictReason why = VerdictReason::NoRobotState) noexcept;

  /// Processes one frame (positions in the world frame). Allocation-free in steady state.
  /// PredictionMode::Estimator: frames of several cameras, each at its own timestamp; a frame older
  /// than the newest one (a late camera, up to EstimatorSettings::max_lag_s) still updates the
  /// estimate, and the cycle runs at the newest time seen (MonitorEvent::time).
  const MonitorEvent& process(const SkeletonFrame& frame) noexcept;
  /// A clock tick without a frame: Stop with NoData when the last accepted frame is older than
  /// the stale timeout, otherwise the previous verdict and reason hold. After such a stop, the
  /// first accepted frame cannot give Clear on its own (its sweep starts from a stale pose).
  const MonitorEvent& tick(double now) noexcept;

  [[nodiscard]] const MonitorEvent& last_event() const noexcept { return event_; }
  /// The part of the last accepted frame's human sweep that the check asked for: with
  /// check_driven_sweep, only the stays in voxels the robot may be near then, and open loop none
  /// that begins after the earliest contact (docs/DESIGN.md 6.3); otherwise all of it.
  [[nodiscard]] const SweptVolume& near_sweep() const noexcept { return human_; }
  /// The window the last accepted frame swept: its two poses' curves and times (sweep_window());
  /// `from` is nullptr before the first accepted frame. Valid until the next process().
  struct Window {
    const CurveSet* from = nullptr;
    const CurveSet* to = nullptr;
    double t0 = 0.0;
    double t1 = 0.0;
  };
  [[nodiscard]] Window last_window() const noexcept { return {window_from_, window_to_, window_t0_, window_t1_}; }
  /// The whole human sweep of that window, computed now into `out` (on the monitor's grid; out is
  /// cleared first): for a PLY or a report, never needed by the check. Empty before the first
  /// accepted frame.
  [[nodiscard]] SweepStatus full_human_sweep(SweptVolume& out) const noexcept;
  /// Boundary curves of the last accepted frame (world, m); empty layout before the first.
  [[nodiscard]] const CurveSet& newest_curves() const noexcept { return previous_; }
  /// ConstantVelocity, Estimator: the curves of the predicted pose the last sweep ran to; nullptr
  /// in the other modes or before the first accepted frame.
  [[nodiscard]] const CurveSet* predicted_curves() const noexcept {
    const PredictionMode m = settings_.prediction.mode;
    return (m == PredictionMode::ConstantVelocity || m == PredictionMode::Estimator) && have_previous_ ? &predicted_ : nullptr;
  }
  /// PredictionMode::Estimator: the estimator (its per-camera counts); nullptr in the other modes.
  [[nodiscard]] const JointEstimator* estimator() const noexcept { return estimator_ ? &*estimator_ : nullptr; }
  [[nodiscard]] const MonitorSettings& settings() const noexcept { return settings_; }
  /// The robot's state last given to observe_robot(); nullptr before the first.
  [[nodiscard]] const RobotState* robot_state() const noexcept { return have_robot_state_ ? &robot_state_ : nullptr; }

 private:
  void begin_event(double time, bool has_frame) noexcept;
  // Estimator mode: this frame into the estimator, the estimate at t in its place (event_.repaired).
  void fuse(double t) noexcept;
  // Estimator mode: the predicted pose into predicted_frame_, its part margins into event_.uncertainty.
  void predict_from_estimate(double t) noexcept;
  void grow_present_pose() noexcept;
  void apply_staleness(VerdictReason held_reason) noexcept;
  void stop_because_sweep_failed() noexcept;
  void stop_because_not_one_body() noexcept;
  void command(double demand, bool hazard, VerdictReason reason) noexcept;
  void react_to_contact(double t) noexcept;
  [[nodiscard]] double human_speed() const noexcept;
  void name_contact_as_full_sweep(const ScheduleReach& reach) noexcept;
  struct WallContact {
    bool found = false;
    double time = 0.0;
    VoxelKey voxel = 0;
    std::uint32_t robot_label = 0;
    std::uint32_t human_label = 0;
  };
  void earliest_wall_contact(const SweptVolume& human, VoxelKey key, const ScheduleReach& reach, WallContact& best) const noexcept;
  // The broad and narrow phases on the robot's schedule clock (closed loop): a box's or stay's
  // times mapped as the check maps the human's intervals (ScheduleReach::to_schedule_time), then
  // the checker's judgement. A stay is judged by its place alone when `stay_times` is false (the
  // wall-clock contact without a margin, contact_on_wall_clock, which reads the first beginning of
  // a colliding voxel's whole interval): extra caution, not needed for exactness — a stay dropped
  // for its times lies more than the tolerance and the merge slack from every robot interval, so
  // the kept chain's arrival is unchanged (the session-8 review's check of DESIGN 6.3). Set before
  // every sweep (a copied monitor's filter never points at another monitor's checker).
  class ScheduleBroadPhase final : public SweepFilter, public StayFilter {
   public:
    void set(const CollisionChecker& checker, const ScheduleReach& reach, bool stay_times) noexcept {
      checker_ = &checker;
      reach_ = reach;
      stay_times_ = stay_times;
    }
    [[nodiscard]] bool keep(const SpaceTimeBox& box) const noexcept override {
      if (checker_ == nullptr || !reach_) return true;
      SpaceTimeBox on_schedule = box;
      reach_->to_schedule_time(on_schedule.t_begin, on_schedule.t_end);
      return checker_->keep(on_schedule);
    }
    [[nodiscard]] std::uint32_t tile_samples() const noexcept override { return CollisionChecker::kBroadPhaseTileSamples; }
    [[nodiscard]] bool keep_stay(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept override {
      if (checker_ == nullptr || !reach_) return true;
      if (!stay_times_) return checker_->robot_ever_near(voxel);
      reach_->to_schedule_time(t_begin, t_end);
      return checker_->keep_stay(voxel, t_begin, t_end);
    }
    [[nodiscard]] const StayFilter* stay_filter() const noexcept override { return this; }

   private:
    const CollisionChecker* checker_ = nullptr;
    std::optional<ScheduleReach> reach_;
    bool stay_times_ = true;
  };
  [[nodiscard]] double robot_speed_at_full_scale() const noexcept;
  // The closed loop (docs/DESIGN.md 6.6): the human sweep onto the robot's schedule clock before
  // the check, the contact back onto the wall clock after it.
  [[nodiscard]] ScheduleReach robot_reach(double t) const noexcept;
  void contact_on_wall_clock(const ScheduleReach& reach) noexcept;

  MonitorSettings settings_;
  const SweptVolume& robot_;
  CollisionChecker checker_;
  ScheduleBroadPhase schedule_broad_phase_;
  SweptVolume human_;
  // The window last swept (curves as they are after process() returns) for full_human_sweep().
  const CurveSet* window_from_ = nullptr;
  const CurveSet* window_to_ = nullptr;
  double window_t0_ = 0.0;
  double window_t1_ = 0.0;
  ReachBalls window_balls_{};    // the window's reach balls (unplaced_reach.hpp), swept with its curves
  SkeletonFrame previous_frame_{};  // the last accepted repaired frame (the window's first pose without a prediction)
  // One voxel of the full sweep, replayed to name the contact's body part exactly (monitor.cpp).
  SweptVolume label_probe_;
  CurveSet previous_;
  CurveSet current_;
  CurveSet predicted_;
  HiddenJointCarry carry_;
  BodyContinuity continuity_;
  ConstantVelocityPredictor predictor_;
  std::optional<JointEstimator> estimator_;  // PredictionMode::Estimator
  PoseEstimate estimate_{};                  // at the cycle's time
  PoseEstimate predicted_estimate_{};        // at the cycle's time + shift
  BodyProfile predicted_profile_;            // the profile with the torso's and head's uncertainty margins (Estimator)
  JointWidening predicted_widening_{};       // each limb joint's uncertainty margin (Estimator)
  BodyProfile present_profile_;              // the same for the present pose: the estimate's uncertainty (Estimator)
  JointWidening present_widening_{};
  SpeedGovernor governor_;
  std::optional<SeparationMeter> separation_;
  std::vector<VoxelKey> colliding_;  // closed loop: the check's colliding human voxels (reserved)
  RobotState robot_state_{};
  bool have_robot_state_ = false;
  bool robot_state_lost_ = false;  // lose_robot_state() since the last observe_robot()
  VerdictReason robot_lost_reason_ = VerdictReason::NoRobotState;
  SkeletonFrame predicted_frame_{};
  bool have_previous_ = false;
  double previous_time_ = 0.0;
  double last_frame_time_ = -std::numeric_limits<double>::infinity();
  double last_accepted_time_ = -std::numeric_limits<double>::infinity();
  VerdictReason last_reason_ = VerdictReason::NoData;
  VerdictReason held_stop_reason_ = VerdictReason::NoData;  // the reason of the last cycle that demanded a stop
  bool recovering_ = false;  // a "no data" stop was given since the last accepted frame
  bool new_body_ = false;    // a new body was seen and has not had two frames accepted (NotOneBody)
  std::uint64_t sequence_ = 0;
  MonitorEvent event_;
};

const char* to_string(Verdict v) noexcept;
const char* to_string(VerdictReason r) noexcept;

}  // namespace sweepwatch
