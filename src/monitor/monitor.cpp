#include "sweepwatch/monitor/monitor.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "sweepwatch/human/boundary_curves.hpp"

namespace sweepwatch {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) noexcept {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Workspace for a human sweep: at 10 mm two poses with caps take ~32 k voxels, a walker
// predicted 0.5 s ahead up to ~140 k; room for 256 k, scaled with the grid (area ∝ 1/h²).
// The dense index of the human sweep: 2^22 cells (32 MiB), a 1.6 m cube at 10 mm — a person and
// half a second of motion. A larger box (a finer grid, a faster person) falls back to hashing.
constexpr std::size_t kDenseCells = std::size_t{1} << 22;

std::size_t expected_voxels(double spacing) noexcept {
  const double scale = (0.01 / spacing) * (0.01 / spacing);
  return static_cast<std::size_t>(262144.0 * std::max(1.0, scale));
}

}  // namespace

Monitor::Monitor(const MonitorSettings& settings, const SweptVolume& robot)
    : settings_(settings),
      robot_(robot),
      checker_(settings.grid_spacing_m, settings.collision),
      human_(settings.grid_spacing_m),
      previous_(make_human_curve_set()),
      current_(make_human_curve_set()),
      predicted_(make_human_curve_set()) {
  last_seen_.fill(-std::numeric_limits<double>::infinity());
  near_checked_at_.fill(std::numeric_limits<double>::quiet_NaN());
  if (std::abs(robot.spacing() - settings.grid_spacing_m) > 1e-12)
    throw std::invalid_argument("robot sweep grid " + std::to_string(robot.spacing()) + " m differs from the monitor grid " +
                                std::to_string(settings.grid_spacing_m) + " m");
  if (!(settings.stale_timeout_s > 0.0)) throw std::invalid_argument("stale timeout must be > 0 s");
  if (settings.prediction != PredictionMode::None && !(settings.prediction_shift_s > 0.0))
    throw std::invalid_argument("prediction shift must be > 0 s");
  if (!(settings.max_prediction_speed_mps > 0.0)) throw std::invalid_argument("maximum prediction speed must be > 0 m/s");
  if (!(settings.stop_horizon_s >= 0.0)) throw std::invalid_argument("stop horizon must be >= 0 s");
  if (!(settings.carry_hidden_s >= 0.0)) throw std::invalid_argument("carry time must be >= 0 s");
  const std::size_t n = expected_voxels(settings.grid_spacing_m);
  human_.reserve(n, n);
  human_.reserve_dense(kDenseCells);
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
  event_.time_to_contact_s = std::numeric_limits<double>::infinity();
  event_.timing = FrameTiming{};
  event_.since_accepted_s = time - last_accepted_time_;
}

// Without a fresh accepted frame: the previous verdict holds within the timeout (with
// `held_reason`); after it the monitor cannot see, and says stop.
void Monitor::apply_staleness(VerdictReason held_reason) noexcept {
  if (event_.since_accepted_s > settings_.stale_timeout_s) {
    event_.verdict = Verdict::Stop;
    event_.reason = VerdictReason::NoData;
    recovering_ = have_previous_;  // the first frame after seeing again must not clear alone
  } else {
    event_.verdict = last_verdict_;
    event_.reason = held_reason;
  }
  last_verdict_ = event_.verdict;
  last_reason_ = event_.reason;
}

void Monitor::predict_constant_velocity(double t) noexcept {
  predicted_frame_ = event_.repaired;
  if (!have_previous_ || !(t > previous_time_)) return;  // no velocity yet: the pose is held
  const double dt = t - previous_time_;
  const double alpha = 1.0 - std::exp(-dt / std::max(settings_.velocity_time_constant_s, 1e-9));
  const auto smooth = [&](Joint j) {
    const Eigen::Vector3d raw = (event_.repaired[j].position - previous_frame_[j].position) / dt;
    velocity_[index(j)] = have_velocity_ ? Eigen::Vector3d(alpha * raw + (1.0 - alpha) * velocity_[index(j)]) : raw;
  };
  // The trunk is always observed in an accepted frame (repair requires it).
  for (Joint j : {Joint::Neck, Joint::RHip, Joint::LHip}) smooth(j);
  const Eigen::Vector3d trunk_velocity =
      (velocity_[index(Joint::Neck)] + velocity_[index(Joint::RHip)] + velocity_[index(Joint::LHip)]) / 3.0;
  for (Joint j : kAllJoints) {
    if (j == Joint::Neck || j == Joint::RHip || j == Joint::LHip) continue;
    // A joint repaired in either frame, or just reappearing, jumps between its ancestor and its
    // true place: that jump is no velocity. It moves with the body until seen twice again.
    if (event_.repaired[j].observed() && previous_frame_[j].observed()) {
      smooth(j);
    } else {
      velocity_[index(j)] = trunk_velocity;
    }
  }
  have_velocity_ = true;
  const double shift = settings_.prediction_shift_s;
  const double reach = settings_.max_prediction_speed_mps * shift;
  const auto capped = [reach](Eigen::Vector3d d) {
    const double n = d.norm();
    return n > reach ? Eigen::Vector3d(d * (reach / n)) : d;
  };
  const Eigen::Vector3d body_shift = capped(trunk_velocity * shift);
  const double limb_time = std::min(shift, settings_.limb_horizon_s);
  for (Joint j : kAllJoints) {
    const bool trunk = j == Joint::Neck || j == Joint::RHip || j == Joint::LHip;
    predicted_frame_[j].position += trunk ? body_shift : capped(body_shift + (velocity_[index(j)] - trunk_velocity) * limb_time);
  }
}

namespace {
// Every joint but the trunk, each after its parent.
constexpr std::array<Joint, kJointCount - 3> kCarryOrder = {
    Joint::Nose,   Joint::REye,   Joint::LEye,   Joint::REar,   Joint::LEar,  Joint::RShoulder, Joint::LShoulder, Joint::RElbow,
    Joint::LElbow, Joint::RWrist, Joint::LWrist, Joint::RKnee,  Joint::LKnee, Joint::RAnkle,    Joint::LAnkle};
}  // namespace

std::uint8_t Monitor::carry_hidden_joints(double t) noexcept {
  SkeletonFrame& f = event_.repaired;
  if (!(settings_.carry_hidden_s > 0.0)) return 0;
  std::uint8_t carried = 0;
  const auto carry = [&](Joint j, const Eigen::Vector3d& anchor) {
    JointState& s = f[j];
    s.position = anchor + last_offset_[index(j)];
    s.confidence = 0.0F;
    s.status = JointStatus::Repaired;
    s.mapped_to = j;
    ++carried;
  };
  // The trunk first: a hidden hip from the neck, a hidden neck from the hips' midpoint.
  const auto recent = [&](Joint j) {
    const std::size_t i = index(j);
    if (t - last_seen_[i] <= settings_.carry_hidden_s) return true;
    if (settings_.carry_hands_while_hidden && (j == Joint::RWrist || j == Joint::LWrist) &&
        last_seen_[i] > -std::numeric_limits<double>::infinity())
      return true;
    if (!(settings_.carry_near_robot_m > 0.0) || last_seen_[i] == -std::numeric_limits<double>::infinity()) return false;
    if (near_checked_at_[i] != last_seen_[i]) {  // once per disappearance
      vanished_near_robot_[i] = checker_.robot_within(last_position_[i], settings_.carry_near_robot_m);
      near_checked_at_[i] = last_seen_[i];
    }
    return vanished_near_robot_[i];
  };
  if (f[Joint::Neck].observed()) {
    for (Joint hip : {Joint::RHip, Joint::LHip})
      if (f[hip].missing() && recent(hip)) carry(hip, f[Joint::Neck].position);
  } else if (f[Joint::Neck].missing() && f[Joint::RHip].observed() && f[Joint::LHip].observed() && recent(Joint::Neck)) {
    carry(Joint::Neck, 0.5 * (f[Joint::RHip].position + f[Joint::LHip].position));
  }
  if (f[Joint::Neck].missing() || f[Joint::RHip].missing() || f[Joint::LHip].missing()) return carried;
  for (Joint j : kCarryOrder) {
    const JointState& s = f[j];
    const Joint p = *parent(j);
    if (!s.missing() || !f[p].present() || !recent(j)) continue;
    carry(j, f[p].position);
  }
  return carried;
}

void Monitor::remember_observed_joints(double t) noexcept {
  const SkeletonFrame& f = event_.repaired;
  for (Joint j : kAllJoints)
    if (f[j].observed()) last_position_[index(j)] = f[j].position;
  if (f[Joint::Neck].observed()) {
    for (Joint hip : {Joint::RHip, Joint::LHip})
      if (f[hip].observed()) {
        last_offset_[index(hip)] = f[hip].position - f[Joint::Neck].position;
        last_seen_[index(hip)] = t;
      }
    if (f[Joint::RHip].observed() && f[Joint::LHip].observed()) {
      last_offset_[index(Joint::Neck)] = f[Joint::Neck].position - 0.5 * (f[Joint::RHip].position + f[Joint::LHip].position);
      last_seen_[index(Joint::Neck)] = t;
    }
  }
  for (Joint j : kCarryOrder) {
    const Joint p = *parent(j);
    if (f[j].observed() && f[p].present()) {
      last_offset_[index(j)] = f[j].position - f[p].position;
      last_seen_[index(j)] = t;
    }
  }
}

const MonitorEvent& Monitor::tick(double now) noexcept {
  begin_event(now, false);
  apply_staleness(last_reason_);
  return event_;
}

const MonitorEvent& Monitor::process(const SkeletonFrame& frame) noexcept {
  const Clock::time_point start = Clock::now();
  const double t = frame.timestamp;
  begin_event(t, true);
  event_.camera_id = frame.camera_id;
  if (!(t > last_frame_time_) || !std::isfinite(t)) {
    event_.since_accepted_s = last_frame_time_ - last_accepted_time_;
    apply_staleness(VerdictReason::TimeNotIncreasing);
    return event_;
  }
  last_frame_time_ = t;

  // Filter (§3.2), carry briefly hidden joints, repair the rest (§3.4).
  event_.repaired = frame;
  event_.clean = CleanResult{};
  event_.clean.filter = check_plausibility(event_.repaired, settings_.profile);
  if (event_.clean.filter.accepted()) {
    const std::uint8_t carried = carry_hidden_joints(t);
    event_.clean.repair = repair(event_.repaired, settings_.profile);
    if (event_.clean.repair.ok()) event_.clean.repair.joints_repaired = static_cast<std::uint8_t>(event_.clean.repair.joints_repaired + carried);
  }
  event_.timing.filter_repair_ms = ms_since(start);
  if (!event_.clean.accepted()) {
    apply_staleness(VerdictReason::HeldAfterRejection);
    event_.timing.total_ms = ms_since(start);
    return event_;
  }

  const Clock::time_point t_curves = Clock::now();
  const CurveStatus curves = build_human_curves(event_.repaired, settings_.profile, current_);
  event_.timing.curves_ms = ms_since(t_curves);
  if (curves != CurveStatus::Ok) {  // cannot happen after a successful repair; never read as "no human"
    event_.reason = last_reason_ = VerdictReason::SweepFailed;
    event_.verdict = last_verdict_ = Verdict::Stop;
    return event_;
  }
  event_.frame_accepted = true;
  remember_observed_joints(t);
  last_accepted_time_ = t;
  event_.since_accepted_s = 0.0;

  // The human sweep: present → prediction (Paper, ConstantVelocity) or previous → newest (None).
  const Clock::time_point t_sweep = Clock::now();
  human_.clear();
  const CurveSet* from = have_previous_ ? &previous_ : &current_;
  const CurveSet* to = &current_;
  double t0 = t;
  double t1 = t + settings_.prediction_shift_s;
  if (settings_.prediction == PredictionMode::None) {
    t0 = have_previous_ ? previous_time_ : t;
    t1 = t;
  } else if (settings_.prediction == PredictionMode::ConstantVelocity) {
    predict_constant_velocity(t);
    build_human_curves(predicted_frame_, settings_.profile, predicted_);
    from = &current_;
    to = &predicted_;
  }
  {
    const CurveSet* sets[2] = {from, to};
    Eigen::Vector3i lo, hi;
    if (curve_box(sets, settings_.grid_spacing_m, lo, hi)) human_.set_dense_box(lo, hi);
  }
  SweepStatus status = SweepStatus::Ok;
  if (t1 > t0) {
    status = sweep_between(*from, t0, *to, t1, settings_.sweep, human_);
    const double mid = 0.5 * (t0 + t1);  // each pose's interior holds for half the window (sweep.hpp)
    if (status == SweepStatus::Ok && settings_.sweep.caps) status = sweep_caps(*from, t0, mid, settings_.sweep, human_);
    if (status == SweepStatus::Ok && settings_.sweep.caps) status = sweep_caps(*to, mid, t1, settings_.sweep, human_);
  } else {  // the first frame in None mode: its pose at its instant
    status = sweep_sequence(std::span<const CurveSet>(&current_, 1), std::span<const double>(&t, 1), settings_.sweep, human_);
  }
  event_.window_begin_s = t0;
  event_.window_end_s = t1;
  event_.timing.sweep_ms = ms_since(t_sweep);
  std::swap(previous_.points, current_.points);
  previous_frame_ = event_.repaired;
  have_previous_ = true;
  previous_time_ = t;
  if (status != SweepStatus::Ok) {
    event_.reason = last_reason_ = VerdictReason::SweepFailed;
    event_.verdict = last_verdict_ = Verdict::Stop;
    event_.timing.total_ms = ms_since(start);
    return event_;
  }

  const Clock::time_point t_check = Clock::now();
  checker_.check(human_, robot_, event_.collision);
  event_.timing.check_ms = ms_since(t_check);
  if (event_.collision.collision) {
    event_.time_to_contact_s = std::max(0.0, event_.collision.time - t);
    event_.reason = VerdictReason::CollisionPredicted;
    event_.verdict = event_.time_to_contact_s <= settings_.stop_horizon_s ? Verdict::Stop : Verdict::Warning;
  } else if (recovering_) {
    // The first accepted frame after a blind stretch: its sweep starts from a stale pose and
    // velocity, so it may not clear the robot on its own; the next frame can.
    event_.reason = VerdictReason::NoData;
    event_.verdict = Verdict::Stop;
  } else {
    event_.reason = VerdictReason::NoCollision;
    event_.verdict = Verdict::Clear;
  }
  recovering_ = false;
  last_verdict_ = event_.verdict;
  last_reason_ = event_.reason;
  event_.timing.total_ms = ms_since(start);
  return event_;
}

const char* to_string(Verdict v) noexcept {
  switch (v) {
    case Verdict::Clear: return "clear";
    case Verdict::Warning: return "warning";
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
  }
  return "unknown";
}

const char* to_string(PredictionMode m) noexcept {
  switch (m) {
    case PredictionMode::Paper: return "paper";
    case PredictionMode::None: return "none";
    case PredictionMode::ConstantVelocity: return "constant-velocity";
  }
  return "unknown";
}

bool prediction_mode_from_name(std::string_view name, PredictionMode& mode) noexcept {
  for (PredictionMode m : {PredictionMode::Paper, PredictionMode::None, PredictionMode::ConstantVelocity}) {
    if (name == to_string(m)) {
      mode = m;
      return true;
    }
  }
  return false;
}

}  // namespace sweepwatch
