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
      monitor_(closed_loop(cell.monitor), robot, &cell.robot),
      tracker_(cell.schedule, cell.schedule_end_s, cell.robot_place),
      camera_offsets_(cell.cameras.size()),
      camera_counts_(cell.cameras.size()) {
  if (cell.epoch_s) epoch_s_ = *cell.epoch_s;
  monitor_.lose_robot_state();  // until the first state arrives
  blind_ = monitor_.last_event();
  blind_.time = 0.0;
  blind_.verdict = Verdict::Stop;
  blind_.speed_scale = 0.0;
  blind_.reason = VerdictReason::NoRobotState;
}

double CellWatch::schedule_time(double shared_s) const noexcept { return std::isnan(epoch_s_) ? 0.0 : shared_s - epoch_s_; }

void CellWatch::check_robot_state(double now_s) noexcept {
  if (now_s - last_robot_arrival_s_ > cell_.robot_state_timeout_s) monitor_.lose_robot_state();
}

const MonitorEvent* CellWatch::on_message(const InboundMessage& m, double arrival_s) noexcept {
  if (m.kind == InboundKind::JointState) {
    on_robot_state(m, arrival_s);
    return nullptr;
  }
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

void CellWatch::on_robot_state(const InboundMessage& m, double arrival_s) noexcept {
  if (const auto r = in_robot_order(m.joints)) {
    counts_.rejected.count(*r);
    return;
  }
  if (const auto r = robot_gate_.admit(0, m.sequence)) {
    counts_.rejected.count(*r);
    return;
  }
  robot_offset_.add(arrival_s, m.joints.stamp_s);
  if (arrival_s - m.joints.stamp_s > cell_.monitor.stale_timeout_s) {
    counts_.rejected.count(DatagramRejection::Late);
    return;
  }
  if (std::isnan(epoch_s_)) epoch_s_ = m.joints.stamp_s;  // the first state is schedule time 0
  last_robot_arrival_s_ = arrival_s;
  ++counts_.robot_states;
  if (tracker_.locate(schedule_time(m.joints.stamp_s), q_, qdot_, robot_state_) == ScheduleFix::OffSchedule) {
    ++counts_.robot_states_off_schedule;
    monitor_.lose_robot_state(VerdictReason::RobotOffSchedule);
    return;
  }
  // At the plan's end the robot's sweep ends: where it goes next is not planned, so it is judged
  // nowhere — a stop, as off its schedule (a controller that goes on reporting its last pose
  // would otherwise keep the timeout from ever firing).
  if (robot_state_.schedule_time_s >= cell_.schedule_end_s) {
    ++counts_.robot_states_off_schedule;
    monitor_.lose_robot_state(VerdictReason::RobotOffSchedule);
    return;
  }
  monitor_.observe_robot(robot_state_);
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
  const std::uint64_t source = (std::uint64_t{m.frame.camera_id} << 32) | m.frame.person_id;
  if (const auto r = frame_gate_.admit(source, m.sequence)) return reject(*r);
  camera_offsets_[index].add(arrival_s, m.frame.timestamp);
  // Older than the stale timeout already: it could only speak of a moment the watchdog has to
  // treat as blind. Dropped, so it never gives clear.
  if (arrival_s - m.frame.timestamp > cell_.monitor.stale_timeout_s) return reject(DatagramRejection::Late);
  if (std::isnan(epoch_s_)) return reject(DatagramRejection::BeforeClock);
  check_robot_state(arrival_s);
  frame_ = m.frame;
  frame_.transform(cam->T_world_camera);
  frame_.timestamp = schedule_time(m.frame.timestamp);
  ++counts_.frames;
  ++counts.frames;
  last_publish_s_ = arrival_s;
  // With several cameras the estimator fuses each camera's accepted frames at their own times
  // (Monitor::process); its gate judges each joint (JointEstimator's per-camera counts).
  // Monitor::process's contract: a frame not after the newest (less the estimator's max_lag_s)
  // is refused unseen.
  const bool fusing = cell_.monitor.prediction.mode == PredictionMode::Estimator;
  const bool too_old = !(frame_.timestamp > newest_frame_s_ - (fusing ? cell_.monitor.estimator.max_lag_s : 0.0));
  const MonitorEvent& e = monitor_.process(frame_);
  if (too_old) {
    ++counts.too_old;
  } else {
    newest_frame_s_ = std::max(newest_frame_s_, frame_.timestamp);
    ++(e.frame_accepted ? counts.accepted : counts.filtered);
  }
  return &e;
}

const MonitorEvent& CellWatch::heartbeat(double now_s) noexcept {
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
  return monitor_.tick(schedule_time(now_s));
}

const MonitorEvent& CellWatch::final_stop(double now_s) noexcept {
  blind_ = monitor_.last_event();
  blind_.sequence = monitor_.last_event().sequence + 1;  // ≥ 1: after the blind stops' sequence 0 too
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
