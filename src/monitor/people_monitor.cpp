#include "sweepwatch/monitor/people_monitor.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sweepwatch {
namespace {

const PeopleSettings& checked(const PeopleSettings& s) {
  if (s.max_people < 1 || s.max_people > kMaxPeople)
    throw std::invalid_argument("max_people " + std::to_string(s.max_people) + " must lie in [1, " + std::to_string(kMaxPeople) + "]");
  if (!(s.anchor_sigma_m > 0.0) || !std::isfinite(s.anchor_sigma_m)) throw std::invalid_argument("anchor_sigma_m must be > 0");
  if (!(s.max_trunk_speed_mps > 0.0) || !std::isfinite(s.max_trunk_speed_mps)) throw std::invalid_argument("max_trunk_speed_mps must be > 0");
  if (!(s.anchor_gate > 0.0) || !std::isfinite(s.anchor_gate)) throw std::invalid_argument("anchor_gate must be > 0");
  if (!(s.leave_distance_m > 0.0)) throw std::invalid_argument("leave_distance_m must be > 0");
  return s;
}

// The smaller speed scale is more severe; at equal scales the more severe verdict.
bool more_severe(const PersonVerdict& a, const PersonVerdict& b) noexcept {
  if (a.speed_scale != b.speed_scale) return a.speed_scale < b.speed_scale;
  return static_cast<int>(a.verdict) > static_cast<int>(b.verdict);
}

bool associable(const SkeletonFrame& f) noexcept {
  return f[Joint::Neck].observed() && (f[Joint::LHip].observed() || f[Joint::RHip].observed());
}

}  // namespace

PersonVerdict person_verdict(const MonitorEvent& e, double time, double stale_timeout_s) noexcept {
  const double age = (time - e.time) + e.since_accepted_s;
  if (!(age <= stale_timeout_s)) return {};
  return {e.verdict, e.reason, e.speed_scale};
}

PeopleMonitor::PeopleMonitor(const PeopleSettings& people, const MonitorSettings& monitor, const SweptVolume& robot,
                             const RobotModel* robot_model)
    : settings_(checked(people)), stale_timeout_s_(monitor.stale_timeout_s) {
  if (robot_model != nullptr) robot_base_ = robot_model->T_world_base.translation();
  monitors_.reserve(settings_.max_people);
  for (std::size_t i = 0; i < settings_.max_people; ++i) monitors_.emplace_back(monitor, robot, robot_model);
  slots_.assign(settings_.max_people, Slot{});
  slots_[0].in_use = settings_.max_people == 1;  // the single-person form: that person is always expected
  cost_.assign(kMaxSkeletonsPerFrame * settings_.max_people, 0.0);
  associations_.assign(kMaxSkeletonsPerFrame, Association{});
  person_taken_.assign(settings_.max_people, false);
}

void PeopleMonitor::observe_robot(const RobotState& state) noexcept {
  for (Monitor& m : monitors_) m.observe_robot(state);
}

void PeopleMonitor::lose_robot_state(VerdictReason why) noexcept {
  for (Monitor& m : monitors_) m.lose_robot_state(why);
}

// The gate (docs/DESIGN.md 6.10): anchor j of the skeleton against the same anchor at the person's
// last sighting, d² / S with S = σ² + (v_max·Δt)² per axis (the trunk may have moved that far
// since); consistent when ≤ anchor_gate. Two consistent anchors at least (one wild anchor may be
// off). The cost is the mean over the anchors of the Gaussian's negative log-likelihood up to a
// constant, min(d²/S, gate) + 3 ln(S/σ²): without the log term a person unseen for long (large S)
// would be cheaper for a nearby skeleton than that skeleton's own person seen a frame ago.
// S = σ² + (v_max·|Δt|)² per axis: |Δt|, since a late camera's skeleton may be older than the
// anchor's sighting.
double PeopleMonitor::anchor_variance(double anchor_time, double t) const noexcept {
  const double reach = settings_.max_trunk_speed_mps * std::abs(t - anchor_time);
  return settings_.anchor_sigma_m * settings_.anchor_sigma_m + reach * reach;
}

double PeopleMonitor::gate_cost(const SkeletonFrame& skeleton, const Slot& slot, double now) const noexcept {
  double sum = 0.0;
  int consistent = 0;
  int compared = 0;
  for (std::size_t j = 0; j < kAnchors.size(); ++j) {
    const JointState& z = skeleton[kAnchors[j]];
    if (!z.observed() || !slot.anchor[j].allFinite()) continue;
    const double S = anchor_variance(slot.anchor_time[j], now);
    const double d2 = (z.position - slot.anchor[j]).squaredNorm() / S;
    ++compared;
    if (d2 <= settings_.anchor_gate) ++consistent;
    sum += std::min(d2, settings_.anchor_gate) + 3.0 * std::log(S / (settings_.anchor_sigma_m * settings_.anchor_sigma_m));
  }
  if (consistent < 2) return std::numeric_limits<double>::infinity();
  return sum / compared;
}

void PeopleMonitor::remember(Slot& slot, const SkeletonFrame& skeleton) noexcept {
  for (std::size_t j = 0; j < kAnchors.size(); ++j) {
    const JointState& z = skeleton[kAnchors[j]];
    // An unseen anchor keeps its older sighting, with its time (the gate widens); a late camera's
    // older skeleton does not move a newer one back.
    if (!z.observed() || (slot.anchor[j].allFinite() && skeleton.timestamp < slot.anchor_time[j])) continue;
    slot.anchor[j] = z.position;
    slot.anchor_time[j] = skeleton.timestamp;
  }
  slot.last_seen = std::max(slot.last_seen, skeleton.timestamp);
}

bool PeopleMonitor::anyone_near(const SkeletonFrame& skeleton) const noexcept {
  for (const Slot& slot : slots_) {
    if (!slot.in_use) continue;
    for (std::size_t j = 0; j < kAnchors.size(); ++j) {
      const JointState& z = skeleton[kAnchors[j]];
      if (!z.observed() || !slot.anchor[j].allFinite()) continue;
      if ((z.position - slot.anchor[j]).squaredNorm() / anchor_variance(slot.anchor_time[j], skeleton.timestamp) <= settings_.anchor_gate)
        return true;
    }
  }
  return false;
}

void PeopleMonitor::release_people_who_left(double now) noexcept {
  if (!std::isfinite(settings_.leave_distance_m)) return;
  for (std::size_t p = 0; p < slots_.size(); ++p) {
    Slot& s = slots_[p];
    if (!s.in_use || now - s.last_seen <= stale_timeout_s_ || !s.anchor[0].allFinite()) continue;
    if ((s.anchor[0] - robot_base_).head<2>().norm() > settings_.leave_distance_m) s.in_use = false;
  }
}

const CellEvent& PeopleMonitor::process(std::span<const SkeletonFrame> skeletons) noexcept {
  batch_size_ = std::min(skeletons.size(), kMaxSkeletonsPerFrame);
  double time = now_;
  for (const SkeletonFrame& f : skeletons)
    if (std::isfinite(f.timestamp)) time = std::max(time, f.timestamp);
  now_ = time;
  for (std::size_t i = batch_size_; i < skeletons.size(); ++i) {  // beyond the workspace: counted, the cell stops
    ++cell_.overflow;
    last_overflow_time_ = now_;
  }
  if (settings_.max_people == 1) {  // no association: the one person's, in order
    for (std::size_t i = 0; i < batch_size_; ++i) {
      associations_[i] = Association{.person = 0};
      (void)monitors_[0].process(skeletons[i]);
    }
    adopt_the_one_person(monitors_[0].last_event());
    return cell_;
  }
  release_people_who_left(now_);
  const std::size_t P = settings_.max_people;
  for (std::size_t i = 0; i < batch_size_; ++i) {
    associations_[i] = Association{};
    associations_[i].unassociable = !associable(skeletons[i]);
    for (std::size_t p = 0; p < P; ++p)
      cost_[i * P + p] = associations_[i].unassociable || !slots_[p].in_use ? std::numeric_limits<double>::infinity()
                                                                            : gate_cost(skeletons[i], slots_[p], skeletons[i].timestamp);
  }
  // Greedy: the cheapest gated pair first, each skeleton and each person at most once.
  std::fill(person_taken_.begin(), person_taken_.end(), false);
  for (;;) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0;
    std::size_t bp = 0;
    for (std::size_t i = 0; i < batch_size_; ++i) {
      if (associations_[i].person != Association::kNone) continue;
      for (std::size_t p = 0; p < P; ++p)
        if (!person_taken_[p] && cost_[i * P + p] < best) {
          best = cost_[i * P + p];
          bi = i;
          bp = p;
        }
    }
    if (!std::isfinite(best)) break;
    associations_[bi].person = static_cast<std::int32_t>(bp);
    associations_[bi].cost = best;
    person_taken_[bp] = true;
  }
  // Unmatched skeletons start people while a slot is free; beyond that they are counted.
  for (std::size_t i = 0; i < batch_size_; ++i) {
    Association& a = associations_[i];
    if (a.person != Association::kNone) continue;
    if (a.unassociable) {
      // Counted and given to nobody. One that no expected person's gate takes on any anchor it
      // has is a body nobody watches: the cell stops, as for overflow (docs/DESIGN.md 6.10).
      ++cell_.unassociable;
      if (!anyone_near(skeletons[i])) last_unwatched_time_ = now_;
      continue;
    }
    std::size_t p = 0;
    while (p < P && slots_[p].in_use) ++p;
    if (p == P) {
      a.overflow = true;
      ++cell_.overflow;
      last_overflow_time_ = now_;
      continue;
    }
    slots_[p] = Slot{};
    slots_[p].in_use = true;
    slots_[p].anchor.fill(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    a.person = static_cast<std::int32_t>(p);
    a.started = true;
    person_taken_[p] = true;
  }
  for (std::size_t i = 0; i < batch_size_; ++i) {
    const Association& a = associations_[i];
    if (a.person == Association::kNone) continue;
    remember(slots_[static_cast<std::size_t>(a.person)], skeletons[i]);
    (void)monitors_[static_cast<std::size_t>(a.person)].process(skeletons[i]);
  }
  decide(now_, true);
  return cell_;
}

const CellEvent& PeopleMonitor::tick(double now) noexcept {
  batch_size_ = 0;
  if (std::isfinite(now)) now_ = std::max(now_, now);
  if (settings_.max_people == 1) {
    adopt_the_one_person(monitors_[0].tick(now));
    return cell_;
  }
  release_people_who_left(now_);
  for (std::size_t p = 0; p < slots_.size(); ++p)
    if (slots_[p].in_use) (void)monitors_[p].tick(now_);
  decide(now_, false);
  return cell_;
}

// The one-person form: the cell says what that person's monitor said.
void PeopleMonitor::adopt_the_one_person(const MonitorEvent& e) noexcept {
  cell_.time = e.time;
  cell_.sequence = sequence_++;
  cell_.has_frame = e.has_frame;
  cell_.verdict = e.verdict;
  cell_.reason = e.reason;
  cell_.speed_scale = e.speed_scale;
  cell_.person = 0;
  cell_.people = 1;
}

// The most severe rule (docs/DESIGN.md 6.10): the smallest speed scale of every expected person;
// `no data` with nobody expected, and a stop while skeletons overflowed within the stale timeout.
void PeopleMonitor::decide(double time, bool has_frame) noexcept {
  cell_.time = time;
  cell_.sequence = sequence_++;
  cell_.has_frame = has_frame;
  cell_.person = Association::kNone;
  cell_.people = 0;
  PersonVerdict cell;  // Stop, NoData: nobody expected
  for (std::size_t p = 0; p < slots_.size(); ++p) {
    if (!slots_[p].in_use) continue;
    const PersonVerdict v = person_verdict(monitors_[p].last_event(), time, stale_timeout_s_);
    if (cell_.people++ == 0 || more_severe(v, cell)) {
      cell = v;
      cell_.person = static_cast<std::int32_t>(p);
    }
  }
  if (time - last_unwatched_time_ <= stale_timeout_s_) {  // a body nobody watches: not seen
    cell = {Verdict::Stop, VerdictReason::NoData, 0.0};
    cell_.person = Association::kNone;
  }
  if (time - last_overflow_time_ <= stale_timeout_s_) {
    cell = {Verdict::Stop, VerdictReason::TooManyPeople, 0.0};
    cell_.person = Association::kNone;
  }
  cell_.verdict = cell.verdict;
  cell_.reason = cell.reason;
  cell_.speed_scale = cell.speed_scale;
}

}  // namespace sweepwatch
