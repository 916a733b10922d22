#include "sweepwatch/live/cell_watch.hpp"

#include <algorithm>
#include <cmath>

namespace sweepwatch {

namespace {

// The measured robot may lag its plan (slowed, paused, following the verdicts): closed loop.
MonitorSettings closed_loop(MonitorSettings s) {
  s.closed_loop = true;
  return s;
}

}  // namespace

CellWatch::CellWatch(const Cell& cell, const SweptVolume& robot)
    : cell_(cell),
      people_(cell.people, closed_loop(cell.monitor), robot, &cell.robot),
      tracker_(cell.schedule, cell.schedule_end_s, cell.robot_place),
      camera_offsets_(cell.cameras.size()),
      camera_counts_(cell.cameras.size()),
      newest_frame_s_(cell.people.max_people, -std::numeric_limits<double>::infinity()) {
  if (cell.epoch_s) epoch_s_ = *cell.epoch_s;
  gathered_.reserve(kMaxSkeletonsPerFrame);
  judged_.reserve(kMaxSkeletonsPerFrame);
  people_.lose_robot_state();  // until the first state arrives
  blind_ = people_.person(0).last_event();
  blind_.time = 0.0;
  blind_.verdict = Verdict::Stop;
  blind_.speed_scale = 0.0;
  blind_.reason = VerdictReason::NoRobotState;
}

double CellWatch::schedule_time(double shared_s) const noexcept { return std::isnan(epoch_s_) ? 0.0 : shared_s - epoch_s_; }

void CellWatch::check_robot_state(double now_s) noexcept {
  if (now_s - last_robot_arrival_s_ > cell_.robot_state_timeout_s) people_.lose_robot_state();
}

const MonitorEvent* CellWatch::on_message(const InboundMessage& m, double arrival_s) noexcept {
  if (m.kind == InboundKind::JointState) return on_robot_state(m, arrival_s);
  return on_frame(m, arrival_s);
}

// A named joint state into the robot's joint order (the cell robot's joints[j].name is joint j).
std::optional<DatagramRejection> CellWatch::in_robot_order(const JointStateMessage& m) noexcept {
  q_ = m.q;
  qdot_ = m.qdot;
  if (!m.named) return std::nullopt;
  std::array<bool, kRobotDof> given{};
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    std::size_t j = 0;
    while (j < kRobotDof && cell_.robot.joints[j].name != m.names[i].view()) ++j;
    if (j == kRobotDof) return DatagramRejection::UnknownJointName;
    if (given[j]) return DatagramRejection::MissingJointName;  // named twice: another is left out
    given[j] = true;
    q_[static_cast<Eigen::Index>(j)] = m.q[static_cast<Eigen::Index>(i)];
    qdot_[static_cast<Eigen::Index>(j)] = m.qdot[static_cast<Eigen::Index>(i)];
  }
  return std::nullopt;
}

const MonitorEvent* CellWatch::on_robot_state(const InboundMessage& m, double arrival_s) noexcept {
  if (const auto r = in_robot_order(m.joints)) {
    counts_.rejected.count(*r);
    return nullptr;
  }
  if (const auto r = robot_gate_.admit(0, m.sequence)) {
    counts_.rejected.count(*r);
    return nullptr;
  }
  robot_offset_.add(arrival_s, m.joints.stamp_s);
  if (arrival_s - m.joints.stamp_s > cell_.monitor.stale_timeout_s) {
    counts_.rejected.count(DatagramRejection::Late);
    return nullptr;
  }
  // A camera frame being gathered is judged with the robot where it was when the frame was
  // captured (run's: the state of the frame's time), not with a newer state.
  const MonitorEvent* judged = !gathered_.empty() && m.joints.stamp_s > gathered_stamp_s_ ? &judge(arrival_s) : nullptr;
  if (std::isnan(epoch_s_)) epoch_s_ = m.joints.stamp_s;  // the first state is schedule time 0
  last_robot_arrival_s_ = arrival_s;
  ++counts_.robot_states;
  if (tracker_.locate(schedule_time(m.joints.stamp_s), q_, qdot_, robot_state_) == ScheduleFix::OffSchedule) {
    ++counts_.robot_states_off_schedule;
    people_.lose_robot_state(VerdictReason::RobotOffSchedule);
    return judged;
  }
  // At the plan's end the robot's sweep ends: where it goes next is not planned, so it is judged
  // nowhere — a stop, as off its schedule (a controller that goes on reporting its last pose
  // would otherwise keep the timeout from ever firing).
  if (robot_state_.schedule_time_s >= cell_.schedule_end_s) {
    ++counts_.robot_states_off_schedule;
    people_.lose_robot_state(VerdictReason::RobotOffSchedule);
    return judged;
  }
  people_.observe_robot(robot_state_);
  return judged;
}

const MonitorEvent* CellWatch::on_frame(const InboundMessage& m, double arrival_s) noexcept {
  const CellCamera* cam = nullptr;
  std::size_t index = 0;
  for (; index < cell_.cameras.size(); ++index)
    if (cell_.cameras[index].id == m.frame.camera_id) {
      cam = &cell_.cameras[index];
      break;
    }
  if (cam == nullptr) {
    counts_.rejected.count(DatagramRejection::UnknownCamera);
    return nullptr;
  }
  CellCameraCounts& counts = camera_counts_[index];
  const auto reject = [&](DatagramRejection r) -> const MonitorEvent* {
    counts_.rejected.count(r);
    counts.rejected.count(r);
    return nullptr;
  };
  // The person id is the sender's track: it keys the sequence numbers, never the association.
  const std::uint64_t source = (std::uint64_t{m.frame.camera_id} << 32) | m.frame.person_id;
  if (const auto r = frame_gate_.admit(source, m.sequence)) return reject(*r);
  camera_offsets_[index].add(arrival_s, m.frame.timestamp);
  // Older than the stale timeout already: it could only speak of a moment the watchdog has to
  // treat as blind. Dropped, so it never gives clear.
  if (arrival_s - m.frame.timestamp > cell_.monitor.stale_timeout_s) return reject(DatagramRejection::Late);
  if (std::isnan(epoch_s_)) return reject(DatagramRejection::BeforeClock);
  // Another camera frame's skeleton ends the one gathered (its skeletons are all in: a tracker
  // sends an image's people together), and a full one is judged before it grows further.
  const MonitorEvent* judged = nullptr;
  if (!gathered_.empty() &&
      (index != gathered_camera_ || m.frame.timestamp != gathered_stamp_s_ || gathered_.size() == kMaxSkeletonsPerFrame))
    judged = &judge(arrival_s);
  if (gathered_.empty()) {
    gathered_camera_ = index;
    gathered_stamp_s_ = m.frame.timestamp;
    gathered_since_s_ = arrival_s;
  }
  gathered_.push_back(m.frame);  // within the capacity reserved: never more than kMaxSkeletonsPerFrame
  SkeletonFrame& frame = gathered_.back();
  frame.transform(cam->T_world_camera);
  frame.timestamp = schedule_time(m.frame.timestamp);
  if (judged == nullptr && !(arrival_s < gathered_due_s())) judged = &judge(arrival_s);
  return judged;
}

double CellWatch::gathered_due_s() const noexcept {
  if (gathered_.empty()) return std::numeric_limits<double>::infinity();
  // One person: no gathering. Several: complete with a skeleton for every person expected (with
  // nobody expected yet, any number may come: the gathering's time decides).
  const std::size_t expected = people_.last_event().people;
  if (people_.max_people() == 1 || (expected > 0 && gathered_.size() >= expected)) return -std::numeric_limits<double>::infinity();
  return gathered_since_s_ + cell_.frame_gather_s;
}

double CellWatch::next_heartbeat_s() const noexcept {
  const double due = last_publish_s_ + cell_.heartbeat_period_s;
  return gathered_.empty() ? due : std::max(due, gathered_due_s());
}

const MonitorEvent* CellWatch::judge_gathered(double now_s) noexcept { return gathered_.empty() ? nullptr : &judge(now_s); }

const MonitorEvent& CellWatch::judge(double now_s) noexcept {
  check_robot_state(now_s);
  CellCameraCounts& counts = camera_counts_[gathered_camera_];
  counts_.frames += gathered_.size();
  counts.frames += gathered_.size();
  last_publish_s_ = now_s;
  (void)people_.process(gathered_);
  // With several cameras the estimator fuses each camera's accepted frames at their own times
  // (Monitor::process); its gate judges each joint (JointEstimator's per-camera counts).
  // Monitor::process's contract: a frame not after the person's newest (less the estimator's
  // max_lag_s) is refused unseen.
  const bool fusing = cell_.monitor.prediction.mode == PredictionMode::Estimator;
  const double lag = fusing ? cell_.monitor.estimator.max_lag_s : 0.0;
  const std::span<const Association> associated = people_.associations();
  for (std::size_t i = 0; i < gathered_.size(); ++i) {
    if (i >= associated.size() || associated[i].person == Association::kNone) {
      ++counts.unassociated;
      continue;
    }
    const auto p = static_cast<std::size_t>(associated[i].person);
    double& newest = newest_frame_s_[p];
    if (!(gathered_[i].timestamp > newest - lag)) {
      ++counts.too_old;
    } else {
      newest = std::max(newest, gathered_[i].timestamp);
      ++(people_.person(p).last_event().frame_accepted ? counts.accepted : counts.filtered);
    }
  }
  double captured = -std::numeric_limits<double>::infinity();
  for (const SkeletonFrame& f : gathered_) captured = std::max(captured, f.timestamp);
  judged_.swap(gathered_);  // both hold kMaxSkeletonsPerFrame: no allocation either way
  gathered_.clear();
  return cell_verdict(captured);
}

const MonitorEvent& CellWatch::cell_verdict(double captured_s) noexcept {
  cell_event_ = people_.last_event();
  // A frame's verdict carries the frame's time, as the one person's monitor's events do; it was
  // decided at the cell's clock (PeopleMonitor: never back, so a heartbeat stamped later than a
  // frame that arrived after it leaves the frame judged at the heartbeat's time: staler, never
  // fresher).
  if (cell_event_.has_frame && std::isfinite(captured_s)) cell_event_.time = captured_s;
  if (people_.max_people() == 1) return people_.person(0).last_event();
  const CellEvent& c = cell_event_;
  if (c.person != Association::kNone) {
    verdict_ = people_.person(static_cast<std::size_t>(c.person)).last_event();
  } else {  // nobody's verdict: too many people, a body nobody watches, nobody expected
    verdict_.collision = CollisionResult{};
    verdict_.time_to_contact_s = std::numeric_limits<double>::infinity();
    verdict_.frame_accepted = false;
  }
  verdict_.time = c.time;
  verdict_.sequence = c.sequence;
  verdict_.has_frame = c.has_frame;
  verdict_.camera_id = cell_.cameras[gathered_camera_].id;
  verdict_.verdict = c.verdict;
  verdict_.reason = c.reason;
  verdict_.speed_scale = c.speed_scale;
  return verdict_;
}

FusedJoints CellWatch::fused_joints(std::uint32_t id) const noexcept {
  FusedJoints sum;
  for (std::size_t p = 0; p < people_.max_people(); ++p) {
    const JointEstimator* e = people_.person(p).estimator();
    if (e == nullptr || id >= e->camera_count()) continue;
    sum.fused += e->counts(id).accepted;
    sum.gated += e->counts(id).gated;
  }
  return sum;
}

const MonitorEvent& CellWatch::heartbeat(double now_s) noexcept {
  (void)judge_gathered(now_s);  // its verdict is superseded by this one, a cycle later
  ++counts_.heartbeats;
  last_publish_s_ = now_s;
  // Before the clock is known the monitor has no time to tick at, and before the first frame a
  // tick would start its reaction's clock early (a `run` of the same frames would then differ;
  // the first robot state and frame arrive together, a heartbeat may fall between them): the
  // stop is said here.
  if (std::isnan(epoch_s_)) return blind_;
  if (counts_.frames == 0) {
    blind_.time = schedule_time(now_s);
    blind_.reason = VerdictReason::NoData;
    return blind_;
  }
  check_robot_state(now_s);
  (void)people_.tick(schedule_time(now_s));
  return cell_verdict(std::numeric_limits<double>::quiet_NaN());
}

const MonitorEvent& CellWatch::final_stop(double now_s) noexcept {
  const bool one = people_.max_people() == 1;
  blind_ = one ? people_.person(0).last_event() : verdict_;
  // ≥ 1: after the blind stops' sequence 0 too
  blind_.sequence = (one ? people_.person(0).last_event().sequence : people_.last_event().sequence) + 1;
  blind_.time = schedule_time(now_s);
  blind_.has_frame = false;
  blind_.frame_accepted = false;
  blind_.verdict = Verdict::Stop;
  blind_.speed_scale = 0.0;
  blind_.reason = VerdictReason::NoData;
  blind_.collision = CollisionResult{};
  blind_.time_to_contact_s = std::numeric_limits<double>::infinity();
  last_publish_s_ = now_s;
  return blind_;
}

}  // namespace sweepwatch
