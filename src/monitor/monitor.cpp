#include "sweepwatch/monitor/monitor.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/monitor/setting_ranges.hpp"
#include "sweepwatch/sweep/ball_sweep.hpp"

namespace sweepwatch {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) noexcept {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Workspace for a human sweep: room for 256 k voxels at 10 mm (the check-driven sweep fills the
// part near the robot; the whole solid of a walker 0.5 s ahead is more and grows the volume),
// scaled with the grid (area ∝ 1/h²).
// The dense index of the human sweep: 2^22 cells (32 MiB), a 1.6 m cube at 10 mm — a person and
// half a second of motion. A larger box (a finer grid, a faster person) falls back to hashing.
constexpr std::size_t kDenseCells = std::size_t{1} << 22;
// Closed loop: colliding human voxels the wall-clock contact is found over (beyond: a bound).
constexpr std::size_t kCollidingVoxels = std::size_t{1} << 16;
// A robot slower than this scale shows too little of its plan's speed to scale it up from.
constexpr double kRestingScale = 1e-3;

std::size_t expected_voxels(double spacing) noexcept {
  const double scale = (0.01 / spacing) * (0.01 / spacing);
  return static_cast<std::size_t>(262144.0 * std::max(1.0, scale));
}

// The settings, once every one is inside its documented range (setting_ranges.hpp): checked
// before any member is built from them (the checker's offsets grow with the margin's cube).
const MonitorSettings& within_ranges(const MonitorSettings& settings) {
  if (const std::string problem = monitor_settings_problem(settings); !problem.empty()) throw std::invalid_argument(problem);
  return settings;
}

// Keeps the primitives whose box, grown by one voxel, reaches into one voxel (the label probe).
class ReachesVoxel final : public SweepFilter {
 public:
  ReachesVoxel(VoxelKey voxel, double spacing) noexcept
      : lo_(unpack_voxel(voxel).cast<double>() * spacing), hi_(lo_ + Eigen::Vector3d::Constant(spacing)), slack_(spacing) {}
  [[nodiscard]] bool keep(const SpaceTimeBox& box) const noexcept override {
    return ((box.lo.array() - slack_) <= hi_.array()).all() && ((box.hi.array() + slack_) >= lo_.array()).all();
  }
  // A voxel's list does not depend on the order its intervals arrive in: tiles will do.
  [[nodiscard]] std::uint32_t tile_samples() const noexcept override { return CollisionChecker::kBroadPhaseTileSamples; }

 private:
  Eigen::Vector3d lo_;
  Eigen::Vector3d hi_;
  double slack_;
};

}  // namespace

Monitor::Monitor(const MonitorSettings& settings, const SweptVolume& robot, const RobotModel* robot_model)
    : settings_(within_ranges(settings)),
      robot_(robot),
      checker_(settings.grid_spacing_m, settings.collision),
      human_(settings.grid_spacing_m),
      label_probe_(settings.grid_spacing_m),
      previous_(make_human_curve_set()),
      current_(make_human_curve_set()),
      predicted_(make_human_curve_set()),
      carry_(settings.carry),
      predictor_(settings.prediction),
      predicted_profile_(settings.profile),
      present_profile_(settings.profile),
      governor_(settings.reaction) {
  if (settings.prediction.mode == PredictionMode::Estimator) estimator_.emplace(settings.estimator);
  if (robot_model != nullptr) separation_.emplace(*robot_model, settings.profile.dimensions);
  if (std::abs(robot.spacing() - settings.grid_spacing_m) > 1e-12)
    throw std::invalid_argument("robot sweep grid " + std::to_string(robot.spacing()) + " m differs from the monitor grid " +
                                std::to_string(settings.grid_spacing_m) + " m");
  const std::size_t n = expected_voxels(settings.grid_spacing_m);
  human_.reserve(n, n);
  human_.reserve_dense(kDenseCells);
  label_probe_.reserve(1, 4096);  // one voxel and its intervals (a handful)
  label_probe_.reserve_dense(1);
  if (settings.closed_loop) colliding_.reserve(kCollidingVoxels);
  checker_.prepare(robot_);
}

void Monitor::begin_event(double time, bool has_frame) noexcept {
  const SkeletonFrame keep_out{};
  event_.time = time;
  event_.sequence = sequence_++;
  event_.has_frame = has_frame;
  event_.frame_accepted = false;
  event_.clean = CleanResult{};
  event_.repaired = keep_out;
  event_.collision = CollisionResult{};
  event_.estimated = false;
  event_.estimator_update = FrameUpdate{};
  event_.uncertainty = PartMargins{};
  event_.reach = UnplacedReach{};
  event_.continuity = ContinuityResult{};
  event_.time_to_contact_s = std::numeric_limits<double>::infinity();
  event_.demand = ReactionDemand{};
  event_.human_speed_mps = 0.0;
  event_.robot_speed_mps = 0.0;
  event_.separation_m = std::numeric_limits<double>::quiet_NaN();
  event_.timing = FrameTiming{};
  event_.since_accepted_s = time - last_accepted_time_;
}

// Without a fresh accepted frame: the previous verdict holds within the timeout (with
// `held_reason`); after it the monitor cannot see, and says stop.
void Monitor::apply_staleness(VerdictReason held_reason) noexcept {
  if (event_.since_accepted_s > settings_.stale_timeout_s) {
    recovering_ = have_previous_;  // the first frame after seeing again must not clear alone
    command(0.0, true, VerdictReason::NoData);
  } else if (robot_state_lost_) {
    command(0.0, true, robot_lost_reason_);
  } else {  // the commanded speed holds, neither ramped nor lowered
    const double k = governor_.commanded();
    event_.speed_scale = k;
    event_.verdict = k <= 0.0 ? Verdict::Stop : k < 1.0 ? Verdict::Slow : Verdict::Clear;
    event_.reason = last_reason_ = held_reason;
  }
}

void Monitor::stop_because_not_one_body() noexcept { command(0.0, true, VerdictReason::NotOneBody); }

void Monitor::stop_because_sweep_failed() noexcept { command(0.0, true, VerdictReason::SweepFailed); }

// Every verdict passes here: the governor turns this cycle's demand into the commanded scale,
// and the verdict is that scale's (docs/DESIGN.md 6.6).
void Monitor::command(double demand, bool hazard, VerdictReason reason) noexcept {
  if (robot_state_lost_ && reason != VerdictReason::NoData) {  // the robot's place is unknown: stop
    demand = 0.0;
    hazard = true;
    reason = robot_lost_reason_;
  }
  const double k = governor_.update(event_.time, demand, hazard);
  event_.speed_scale = k;
  event_.verdict = k <= 0.0 ? Verdict::Stop : k < 1.0 ? Verdict::Slow : Verdict::Clear;
  if (!(demand > 0.0)) held_stop_reason_ = reason;  // the governor reads NaN and negatives as a stop too
  // While the last stop demand's own hold lasts (resume_after_s), that stop is why the robot is
  // stopped: a contact predicted then that asks only for a slow does not stop it (a held `no data`
  // stop stays a `no data` stop). Once only such contacts hold it, the stop is theirs.
  if (reason == VerdictReason::CollisionPredicted && governor_.holding_last_stop()) reason = held_stop_reason_;
  if (reason == VerdictReason::NoCollision && k < 1.0) reason = VerdictReason::Resuming;
  event_.reason = last_reason_ = reason;
}

void Monitor::observe_robot(const RobotState& state) noexcept {
  robot_state_ = state;
  have_robot_state_ = true;
  robot_state_lost_ = false;
}

void Monitor::lose_robot_state(VerdictReason why) noexcept {
  have_robot_state_ = false;
  robot_state_lost_ = true;
  robot_lost_reason_ = why;
}

// v_h: the fastest joint of the constant-velocity estimate (ConstantVelocity) or of the
// estimator's prediction (Estimator: the velocities the prediction moved the joints by), capped at
// the prediction's speed cap; the settings' approach speed in the modes that estimate no velocity.
double Monitor::human_speed() const noexcept {
  double fastest = 0.0;
  if (settings_.prediction.mode == PredictionMode::ConstantVelocity) {
    for (Joint j : kAllJoints) fastest = std::max(fastest, predictor_.velocity(j).norm());
  } else if (settings_.prediction.mode == PredictionMode::Estimator) {
    for (Joint j : kAllJoints)
      if (predicted_estimate_.pose[j].observed()) fastest = std::max(fastest, predicted_estimate_.velocity[index(j)].norm());
  } else {
    return settings_.reaction.human_speed_mps;
  }
  return std::min(fastest, settings_.prediction.max_speed_mps);
}

// This camera's frame, judged by the filter (§3.2), updates the estimate at its own timestamp
// with its camera's noise; the estimate at the cycle's time t takes its place (joints the
// estimator has coasted past its bound are missing: the carry and §3.4's repair follow). So is a
// joint less sure than the uncertainty margin can cover (largest_covered_sigma): a track just
// restarted, its velocity two measurements' difference, is not extrapolated away from where it
// was last seen; the carry puts it there (docs/DESIGN.md 6.9).
void Monitor::fuse(double t) noexcept {
  const Clock::time_point start = Clock::now();
  event_.estimated = true;
  event_.estimator_update = estimator_->update(event_.repaired);
  estimator_->estimate(t, estimate_);
  const double covered = largest_covered_sigma(settings_.prediction);
  for (Joint j : kAllJoints)
    if (estimate_.pose[j].observed() && !(estimate_.position_variance[index(j)] <= covered * covered)) estimate_.pose.clear(j);
  const std::uint32_t camera = event_.repaired.camera_id;
  const std::uint32_t person = event_.repaired.person_id;
  event_.repaired = estimate_.pose;
  event_.repaired.camera_id = camera;
  event_.repaired.person_id = person;
  event_.timing.estimator_ms += ms_since(start);
}

// The present pose's parts grow by the estimate's uncertainty at t, by the margin's law
// (uncertainty_margin.hpp) with the estimate's variances and no displacement: min(k·σ, m_max); a
// joint not taken from the estimate (carried, repaired) by m_max.
void Monitor::grow_present_pose() noexcept {
  const PartMargins m = uncertainty_margins(event_.repaired, event_.repaired, estimate_, settings_.prediction);
  present_profile_.dimensions = grown_dimensions(settings_.profile.dimensions, m);
  present_widening_ = limb_widening(m);
}

// The estimator's prediction shift_s after t; a joint it does not have (carried, repaired) moves
// with the body (the mean displacement of the trunk joints it has). The predicted pose's parts
// grow by the prediction's uncertainty (uncertainty_margin.hpp).
void Monitor::predict_from_estimate(double t) noexcept {
  const Clock::time_point start = Clock::now();
  estimator_->predict(t, settings_.prediction, predicted_estimate_);
  for (Joint j : kAllJoints)
    if (!estimate_.pose[j].observed()) predicted_estimate_.pose.clear(j);  // not taken from the estimate (fuse())
  Eigen::Vector3d body = Eigen::Vector3d::Zero();
  int trunk = 0;
  for (Joint j : {Joint::Neck, Joint::RHip, Joint::LHip})
    if (predicted_estimate_.pose[j].observed() && estimate_.pose[j].observed()) {
      body += predicted_estimate_.pose[j].position - estimate_.pose[j].position;
      ++trunk;
    }
  if (trunk > 0) body /= trunk;
  predicted_frame_ = event_.repaired;
  for (Joint j : kAllJoints)
    predicted_frame_[j].position =
        predicted_estimate_.pose[j].observed() ? predicted_estimate_.pose[j].position : Eigen::Vector3d(event_.repaired[j].position + body);
  event_.uncertainty = uncertainty_margins(event_.repaired, predicted_frame_, predicted_estimate_, settings_.prediction);
  predicted_profile_.dimensions = grown_dimensions(settings_.profile.dimensions, event_.uncertainty);
  predicted_widening_ = limb_widening(event_.uncertainty);
  event_.timing.estimator_ms += ms_since(start);
}

// v_r at full scale (the law scales it, reaction.hpp): a robot that follows a scale k moves at
// k × its plan's speed; one at rest shows nothing of its plan's speed, so the stopping profile's
// reference speed stands in.
double Monitor::robot_speed_at_full_scale() const noexcept {
  const double k = robot_state_.speed_scale;
  if (k >= 1.0) return fastest_link_point_speed(separation_->robot(), robot_state_);
  if (!(k >= kRestingScale)) return settings_.reaction.stopping.reference_speed_mps;
  RobotState full = robot_state_;
  full.qdot /= k;
  return fastest_link_point_speed(separation_->robot(), full);
}

// Closed loop: every schedule time the robot can reach from its observed state (without one, from
// τ = t at any scale; a measured state whose scale is unknown, at any scale from its τ); one that
// obeys the verdicts, under the commands the governor can still give.
ScheduleReach Monitor::robot_reach(double t) const noexcept {
  const ScheduleClockLimits limits = robot_clock_limits(settings_.reaction);
  if (!have_robot_state_) return {limits, t, t, 0.0, 1.0};
  if (!robot_state_.speed_scale_known) return {limits, robot_state_.time_s, robot_state_.schedule_time_s, 0.0, 1.0};
  const double k = robot_state_.speed_scale, spread = robot_state_.speed_scale_spread;
  const double slowest = std::max(0.0, k - spread), fastest = std::min(1.0, k + spread);
  if (settings_.robot_obeys_verdicts)
    return {limits, robot_state_.time_s, robot_state_.schedule_time_s, slowest, fastest, governor_.ceiling(t)};
  return {limits, robot_state_.time_s, robot_state_.schedule_time_s, slowest, fastest};
}

// Closed loop: the check found the earliest contact on the robot's schedule clock; the reaction
// needs it on the wall clock. Per colliding pair (human [A, B] = [τ_min(a), τ_max(b)], robot
// [r0, r1], docs/DESIGN.md 6.6): the earliest wall time both can be there, max(a', τ_max⁻¹(min(r0,
// B))), a' the first wall time τ_min reaches A (never after the person's arrival a). Over every
// voxel the check listed; with a safety margin (pairs across neighbouring voxels) or more colliding
// voxels than the list holds, τ_max⁻¹(τ_c): no wall time sooner reaches the schedule's first contact.
void Monitor::contact_on_wall_clock(const ScheduleReach& reach) noexcept {
  CollisionResult& c = event_.collision;
  const double bound = reach.first_time_reaching(c.time);
  if (settings_.collision.safety_margin_m > 0.0 || colliding_.size() < c.colliding_voxels) {
    c.time = bound;
    return;
  }
  WallContact best;
  for (const VoxelKey key : colliding_) earliest_wall_contact(human_, key, reach, best);
  if (!best.found) {
    c.time = bound;
    return;
  }
  c.time = best.time;
  c.human_voxel = best.voxel;
  c.human_label = best.human_label;
  c.robot_label = best.robot_label;
  c.location = voxel_center(c.human_voxel, settings_.grid_spacing_m);
}

// The pairs of one human voxel (intervals on the schedule clock) with the robot's there: `best`
// keeps the least (wall time, voxel, robot label, human label), the check's tie-break, so that
// the answer does not depend on the order the voxels are visited in.
void Monitor::earliest_wall_contact(const SweptVolume& human, VoxelKey key, const ScheduleReach& reach, WallContact& best) const noexcept {
  const double tol = settings_.collision.time_tolerance_s;
  for (std::uint32_t h = human.first(key); h != SweptVolume::kNone; h = human.node(h).next) {
    const OccupancyInterval& hi = human.node(h).interval;
    const double arrival = reach.first_time_earliest_reaches(hi.t_begin);
    for (std::uint32_t r = robot_.first(key); r != SweptVolume::kNone; r = robot_.node(r).next) {
      const OccupancyInterval& ri = robot_.node(r).interval;
      if (hi.t_begin > ri.t_end + tol || ri.t_begin > hi.t_end + tol) continue;
      const double w = std::max(arrival, reach.first_time_reaching(std::min(ri.t_begin, hi.t_end)));
      if (!best.found || std::tie(w, key, ri.label, hi.label) < std::tie(best.time, best.voxel, best.robot_label, best.human_label))
        best = {true, w, key, ri.label, hi.label};
    }
  }
}

// A contact predicted at event_.collision.time: the reaction's demand (reaction.hpp).
void Monitor::react_to_contact(double t) noexcept {
  event_.time_to_contact_s = std::max(0.0, event_.collision.time - t);
  ReactionInput in;
  in.time_to_contact_s = event_.time_to_contact_s;
  in.window_s = event_.window_end_s - event_.window_begin_s;
  in.human_speed_mps = human_speed();
  in.robot_speed_mps = settings_.reaction.stopping.reference_speed_mps;
  in.separation_m = std::numeric_limits<double>::quiet_NaN();
  if (separation_ && have_robot_state_) {
    // A robot at rest that obeys its monitor and is commanded to stand still stays at rest until
    // the next verdict whatever this one asks for (a predicted contact is a hazard: the governor
    // holds the stop, resume_after_s > 0), so its stopping time and distance are 0 until a later
    // verdict, judged afresh, lets it move: v_r = 0 then, not the profile's reference speed.
    const bool held_at_rest = settings_.closed_loop && settings_.robot_obeys_verdicts && settings_.reaction.resume_after_s > 0.0 &&
                              governor_.commanded() <= 0.0 && !(robot_state_.speed_scale >= kRestingScale);
    in.robot_speed_mps = held_at_rest ? 0.0 : robot_speed_at_full_scale();
    in.separation_m = separation_->measure(event_.repaired, robot_state_.q);
  }
  event_.human_speed_mps = in.human_speed_mps;
  event_.robot_speed_mps = in.robot_speed_mps;
  event_.separation_m = in.separation_m;
  event_.demand = protective_speed_scale(in, settings_.reaction);
  command(event_.demand.speed_scale, true, VerdictReason::CollisionPredicted);
}

// The check-driven sweep leaves out the patches the broad phase refused. None of their samples
// can meet the robot, so the verdict, contact time, contact voxel, link and colliding-voxel count
// are the full sweep's (docs/DESIGN.md 6.3); but the full sweep merges a refused patch's interval
// into a neighbouring kept one's where they share a voxel, and the merged interval carries the
// label of whichever began first. The contact voxel's intervals are therefore swept again: every
// tile whose box reaches that voxel, into a one-voxel probe (a voxel's list does not depend on
// the order its intervals arrive in); its check names the body part the full sweep's check names.
void Monitor::name_contact_as_full_sweep(const ScheduleReach& reach) noexcept {
  const VoxelKey voxel = event_.collision.human_voxel;
  label_probe_.clear();
  if (!label_probe_.set_dense_box(unpack_voxel(voxel), unpack_voxel(voxel), SweptVolume::OutsideDenseBox::Drop)) return;
  // Open loop the contact time is the probe's too: no later stay can change its label there
  // (docs/DESIGN.md 6.3, "Earliest contact first").
  if (!settings_.closed_loop) label_probe_.cut_at_earliest_contact(event_.collision.time);
  const ReachesVoxel reaches(voxel, settings_.grid_spacing_m);
  if (sweep_window(*window_from_, window_t0_, *window_to_, window_t1_, settings_.sweep, label_probe_, &reaches) != SweepStatus::Ok ||
      sweep_balls(window_balls_, window_t0_, window_t1_, settings_.sweep, label_probe_, &reaches) != SweepStatus::Ok)
    return;
  if (settings_.closed_loop) label_probe_.retime([&reach](double& b, double& e) { reach.to_schedule_time(b, e); });
  const bool on_wall_clock = settings_.closed_loop && settings_.collision.safety_margin_m <= 0.0;  // contact_on_wall_clock's exact path
  if (on_wall_clock) {
    WallContact probe;
    earliest_wall_contact(label_probe_, voxel, reach, probe);
    if (probe.found && probe.voxel == voxel) event_.collision.human_label = probe.human_label;
    return;
  }
  CollisionResult probe;
  if (checker_.check(label_probe_, robot_, probe) != CheckStatus::Ok || !probe.collision || probe.human_voxel != voxel) return;
  event_.collision.human_label = probe.human_label;
}

SweepStatus Monitor::full_human_sweep(SweptVolume& out) const noexcept {
  out.clear();
  if (window_from_ == nullptr) return SweepStatus::Ok;
  const SweepStatus s = sweep_window(*window_from_, window_t0_, *window_to_, window_t1_, settings_.sweep, out);
  return s != SweepStatus::Ok ? s : sweep_balls(window_balls_, window_t0_, window_t1_, settings_.sweep, out);
}

const MonitorEvent& Monitor::tick(double now) noexcept {
  begin_event(now, false);
  apply_staleness(last_reason_);
  return event_;
}

const MonitorEvent& Monitor::process(const SkeletonFrame& frame) noexcept {
  const Clock::time_point start = Clock::now();
  // Fusing several cameras, a frame up to max_lag_s older than the newest one (a late camera)
  // still updates the estimate; the cycle runs at the newest time seen.
  const bool fusing = estimator_.has_value();
  const double captured = frame.timestamp;
  const double oldest = fusing ? last_frame_time_ - settings_.estimator.max_lag_s : last_frame_time_;
  const double t = fusing ? std::max(captured, last_frame_time_) : captured;
  begin_event(t, true);
  event_.camera_id = frame.camera_id;
  if (!(captured > oldest) || !std::isfinite(captured)) {
    event_.time = captured;
    event_.since_accepted_s = last_frame_time_ - last_accepted_time_;
    apply_staleness(VerdictReason::TimeNotIncreasing);
    return event_;
  }
  last_frame_time_ = t;
  // Blind for longer than the timeout without a tick having said so (a caller that only calls
  // process()): the first accepted frame cannot clear alone, as after a `no data` stop.
  if (event_.since_accepted_s > settings_.stale_timeout_s && have_previous_) recovering_ = true;

  // Filter (§3.2), carry briefly hidden joints, repair the rest (§3.4).
  event_.repaired = frame;
  event_.clean = CleanResult{};
  event_.clean.face_points_dropped = drop_wild_face_points(event_.repaired);
  event_.clean.filter = check_plausibility(event_.repaired, settings_.profile);
  const FilterResult whole_frame = event_.clean.filter;
  if (settings_.plausibility == PlausibilityRule::PerJoint && !event_.clean.filter.accepted()) {
    const WildJointDrop d = drop_wild_joints(event_.repaired, settings_.profile, event_.clean.filter);
    event_.clean.filter = d.filter;
    event_.clean.wild_joints_dropped = d.wild;
    event_.clean.joints_dropped_beyond = d.beyond;
    event_.clean.joints_dropped = d.joints;
  }
  if (event_.clean.filter.accepted()) {
    // Another body than the last one (an identity swap, two people under one id): nothing of the
    // last body's history may shape this one's carry, velocity or sweep.
    event_.continuity = continuity_.judge(event_.repaired);
    if (!event_.continuity.same_body) {
      continuity_.reset();
      carry_.reset();
      predictor_.reset();
      if (fusing) estimator_->reset();
      have_previous_ = false;
      new_body_ = true;  // until one of its frames has been accepted after this one
    }
    if (fusing) fuse(t);
    const std::uint8_t carried = carry_.carry(event_.repaired, t, checker_);
    // A joint dropped as wild that neither the carry nor the estimator could fill in from a
    // plausible sighting would be repaired onto its parent: a hand the monitor cannot see would
    // vanish into the arm, which may read clear. Such a frame is rejected as the paper rejects it
    // (its stale timeout stops). With the estimator, the frame's sound joints are fused by then.
    bool unseen = false;
    for (Joint j : kAllJoints) unseen = unseen || ((event_.clean.joints_dropped >> index(j) & 1U) != 0 && event_.repaired[j].missing());
    if (unseen) {
      event_.clean.filter = whole_frame;
      event_.clean.wild_joints_dropped = 0;
      event_.clean.joints_dropped_beyond = 0;
      event_.clean.joints_dropped = 0;
    } else {
      event_.clean.repair = repair(event_.repaired, settings_.profile);
      if (event_.clean.repair.ok()) event_.clean.repair.joints_repaired = static_cast<std::uint8_t>(event_.clean.repair.joints_repaired + carried);
    }
  }
  event_.timing.filter_repair_ms = ms_since(start);
  if (!event_.clean.accepted()) {
    apply_staleness(VerdictReason::HeldAfterRejection);
    if (!event_.continuity.same_body) stop_because_not_one_body();  // the held verdict was another body's
    event_.timing.total_ms = ms_since(start);
    return event_;
  }

  const Clock::time_point t_curves = Clock::now();
  // With the estimator the present pose is an estimate too: it grows by its own uncertainty, as
  // the predicted pose by the prediction's (docs/DESIGN.md 6.9).
  if (fusing) grow_present_pose();
  const CurveStatus curves = build_human_curves(event_.repaired, fusing ? present_profile_ : settings_.profile, current_, nullptr,
                                                fusing ? &present_widening_ : nullptr);
  event_.timing.curves_ms = ms_since(t_curves);
  if (curves != CurveStatus::Ok) {  // cannot happen after a successful repair; never read as "no human"
    stop_because_sweep_failed();
    event_.timing.total_ms = ms_since(start);
    return event_;
  }
  event_.frame_accepted = true;
  // With the estimator, a joint is seen where this frame measured it, not where its estimate
  // was propagated to: the carry keeps its offset from the last measurement.
  carry_.remember(event_.repaired, t, fusing ? event_.estimator_update.measured : HiddenJointCarry::kEveryJoint);
  continuity_.remember(event_.repaired);
  last_accepted_time_ = t;
  event_.since_accepted_s = 0.0;

  // The human sweep: present → prediction (Paper, ConstantVelocity) or previous → newest (None);
  // None's first frame: its pose at its instant.
  const Clock::time_point t_sweep = Clock::now();
  human_.clear();
  const CurveSet* from = have_previous_ ? &previous_ : &current_;
  const CurveSet* to = &current_;
  double t0 = t;
  double t1 = t + settings_.prediction.shift_s;
  SweepStatus status = SweepStatus::Ok;
  if (settings_.prediction.mode == PredictionMode::None) {
    t0 = have_previous_ ? previous_time_ : t;
    t1 = t;
  } else if (settings_.prediction.mode == PredictionMode::ConstantVelocity || fusing) {
    if (fusing) {
      predict_from_estimate(t);
    } else {
      predictor_.predict(event_.repaired, t, predicted_frame_);
    }
    // A predicted pose is as complete as the frame it came from; a non-finite velocity (a wild
    // point the filter let through) makes its curves fail: never a sweep from stale curves.
    const BodyProfile& profile = fusing ? predicted_profile_ : settings_.profile;
    if (build_human_curves(predicted_frame_, profile, predicted_, nullptr, fusing ? &predicted_widening_ : nullptr) != CurveStatus::Ok)
      status = SweepStatus::NonFinite;
    from = &current_;
    to = &predicted_;
  }
  // A limb nothing placed sweeps its reach from the window's first pose to its last.
  event_.reach = unplaced_reach(event_.repaired, settings_.profile, settings_.unplaced_reach);
  window_balls_ = reach_balls(event_.reach, from == &previous_ ? previous_frame_ : event_.repaired,
                              to == &predicted_ ? predicted_frame_ : event_.repaired);
  {
    const CurveSet* sets[2] = {from, to};
    Eigen::Vector3i lo, hi;
    if (curve_box(sets, settings_.grid_spacing_m, lo, hi)) human_.set_dense_box(lo, hi);
  }
  // Closed loop: the broad phase judges each box at the schedule times the check will compare it
  // at (below), so that it refuses nothing the check could find.
  const ScheduleReach reach = robot_reach(t);
  schedule_broad_phase_.set(checker_, reach, settings_.collision.safety_margin_m > 0.0);
  const SweepFilter* near_robot = !settings_.check_driven_sweep ? nullptr
                                  : settings_.closed_loop      ? static_cast<const SweepFilter*>(&schedule_broad_phase_)
                                                               : &checker_;
  // Open loop, the check-driven sweep adds no stay that begins after the earliest contact its
  // kept stays already show (docs/DESIGN.md 6.3, "Earliest contact first"), and once that is the
  // window's start, none in a voxel after the least known to meet the robot then.
  if (near_robot == &checker_) human_.cut_at_earliest_contact(std::numeric_limits<double>::infinity(), t0);
  if (status == SweepStatus::Ok) status = sweep_window(*from, t0, *to, t1, settings_.sweep, human_, near_robot);
  if (status == SweepStatus::Ok) status = sweep_balls(window_balls_, t0, t1, settings_.sweep, human_, near_robot);
  event_.window_begin_s = t0;
  event_.window_end_s = t1;
  event_.timing.sweep_ms = ms_since(t_sweep);
  // The newest curves become the previous ones; the window's pointers follow their contents.
  std::swap(previous_.points, current_.points);
  const auto moved = [this](const CurveSet* c) { return c == &current_ ? &previous_ : c == &previous_ ? &current_ : c; };
  window_from_ = moved(from);
  window_to_ = moved(to);
  window_t0_ = t0;
  window_t1_ = t1;
  have_previous_ = true;
  previous_time_ = t;
  previous_frame_ = event_.repaired;
  if (status != SweepStatus::Ok) {
    stop_because_sweep_failed();
    event_.timing.total_ms = ms_since(start);
    return event_;
  }

  const Clock::time_point t_check = Clock::now();
  if (settings_.closed_loop) human_.retime([&reach](double& b, double& e) { reach.to_schedule_time(b, e); });
  colliding_.clear();
  const CheckStatus checked = checker_.check(human_, robot_, event_.collision, settings_.closed_loop ? &colliding_ : nullptr);
  if (settings_.closed_loop && checked == CheckStatus::Ok && event_.collision.collision) contact_on_wall_clock(reach);
  if (checked == CheckStatus::Ok && event_.collision.collision && near_robot != nullptr) name_contact_as_full_sweep(reach);
  event_.collision.colliding_voxels = 0;  // not the full sweep's after the cut: no event carries it (MonitorEvent::collision)
  event_.timing.check_ms = ms_since(t_check);
  if (checked != CheckStatus::Ok) {  // the constructor made both grids one: cannot happen; never read as clear
    stop_because_sweep_failed();
    event_.timing.total_ms = ms_since(start);
    return event_;
  }
  if (event_.collision.collision) {
    react_to_contact(t);
  } else if (new_body_) {
    // A new body, on this frame or the last accepted one: its motion is unknown (its velocity
    // starts from zero), so it cannot clear the robot until two of its frames have been accepted.
    command(0.0, true, VerdictReason::NotOneBody);
  } else if (recovering_) {
    // The first accepted frame after a blind stretch: its sweep starts from a stale pose and
    // velocity, so it may not clear the robot on its own; the next frame can.
    command(0.0, true, VerdictReason::NoData);
  } else {
    command(1.0, false, VerdictReason::NoCollision);
  }
  recovering_ = false;
  new_body_ = !event_.continuity.same_body;  // the jump frame itself: the next one stops too
  event_.timing.total_ms = ms_since(start);
  return event_;
}

const char* to_string(Verdict v) noexcept {
  switch (v) {
    case Verdict::Clear: return "clear";
    case Verdict::Slow: return "slow";
    case Verdict::Stop: return "stop";
  }
  return "stop";
}

const char* to_string(VerdictReason r) noexcept {
  switch (r) {
    case VerdictReason::NoCollision: return "no collision predicted";
    case VerdictReason::CollisionPredicted: return "collision predicted";
    case VerdictReason::NoData: return "no data";
    case VerdictReason::HeldAfterRejection: return "frame rejected, previous verdict held";
    case VerdictReason::TimeNotIncreasing: return "frame time not increasing, dropped";
    case VerdictReason::SweepFailed: return "sweep failed";
    case VerdictReason::NotOneBody: return "frames cannot be one body";
    case VerdictReason::Resuming: return "resuming";
    case VerdictReason::NoRobotState: return "no robot state";
    case VerdictReason::RobotOffSchedule: return "robot off schedule";
    case VerdictReason::TooManyPeople: return "too many people";
  }
  return "unknown";
}

}  // namespace sweepwatch
