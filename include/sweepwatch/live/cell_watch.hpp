#pragma once
/// \file
/// The monitor of a live cell (`sweepwatch watch`): decoded messages from a LiveInput in, one
/// verdict per judged camera frame and per heartbeat out. It puts the senders' stamps on the
/// monitor's clock (Cell::epoch_s, or the first robot state's stamp, is its 0), finds from each
/// joint state where the robot is on its schedule and at what scale it advances
/// (ScheduleTracker) and runs the monitor closed loop on that (MonitorSettings::closed_loop: every
/// schedule time the robot can reach, so a robot behind its plan is judged where it is), moves
/// each frame from its camera's frame to the world, drops what must not reach the monitor
/// (unknown cameras, repeated or reordered sequence numbers, frames and states older than the
/// stale timeout on arrival) counting each by reason, measures every source's clock offset
/// (arrival − stamp), puts a joint state whose joints are named into the robot's joint order (an
/// unknown or a left-out name: dropped and counted), and stops with `robot off schedule` when the joints are farther than the
/// cell's tolerance from the schedule and with `no robot state` when the controller falls silent
/// for Cell::robot_state_timeout_s.
///
/// The monitor is a PeopleMonitor of Cell::people, as `run`'s (scenario/replay.cpp): with one
/// person every skeleton goes to it at once; with several, the skeletons of one camera frame (one
/// camera, one stamp; each arrives in its own message) are gathered and judged together — the
/// association's cost matrix spans them, as run's — and the verdict published is the cell's (the
/// most severe person's). The senders' person (track) ids only key the sequence numbers: people
/// are told apart by where they are, not by ids a camera gave. Allocation-free per message once
/// built.

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/net/clock_offset.hpp"
#include "sweepwatch/net/datagram_rejection.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/net/sequence_gate.hpp"
#include "sweepwatch/robot/schedule_tracker.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

struct CellWatchCounts {
  std::uint64_t frames = 0;        ///< skeleton frames given to the monitor (a person's, or none: unassociated)
  std::uint64_t robot_states = 0;  ///< joint states accepted (on or off the schedule)
  std::uint64_t robot_states_off_schedule = 0;  ///< joint states off the schedule (each a stop)
  std::uint64_t heartbeats = 0;    ///< verdicts published without a frame (clock ticks)
  RejectionCounts rejected;
};

/// One camera's frames (CellWatch::camera_counts(), in the cell's order of cameras).
struct CellCameraCounts {
  std::uint64_t frames = 0;    ///< given to the monitor
  std::uint64_t accepted = 0;  ///< passed the bone-length filter (§3.2) and the repair (§3.4)
  std::uint64_t filtered = 0;  ///< refused by the filter, the repair or the one-body check (the verdict held)
  /// Several people: given to nobody, for want of a neck or hips to associate or of a free
  /// person (too many people: the cell stops).
  std::uint64_t unassociated = 0;
  /// Captured before the newest frame by more than the estimator's max_lag_s (or, without the
  /// estimator, not after it): refused by the monitor, `time not increasing`.
  std::uint64_t too_old = 0;
  /// Dropped before the monitor: late (older than the stale timeout on arrival), repeated or
  /// reordered sequence numbers, before the schedule's clock was known.
  RejectionCounts rejected;
};

/// One camera's joints in the joint estimators (CellWatch::fused_joints()).
struct FusedJoints {
  std::uint64_t fused = 0;  ///< accepted: updated a running joint (JointEstimator's CameraCounts)
  std::uint64_t gated = 0;  ///< wild points outside the Mahalanobis gate
};

class CellWatch {
 public:
  /// `robot`: the cell's schedule sweep (sweep_cell_schedule); both must outlive the watch.
  CellWatch(const Cell& cell, const SweptVolume& robot);

  /// A message that arrived at `arrival_s` (shared clock). When it completes a camera frame (or,
  /// being another frame's skeleton or a newer robot state, ends the one gathered), that frame is
  /// judged and its verdict returned (to publish); otherwise nullptr.
  [[nodiscard]] const MonitorEvent* on_message(const InboundMessage& message, double arrival_s) noexcept;
  /// Something the transport dropped before decoding finished.
  void on_rejected(DatagramRejection reason) noexcept { counts_.rejected.count(reason); }

  /// When the camera frame being gathered (several people) is to be judged (shared clock): at
  /// once when complete, else Cell::frame_gather_s after its first skeleton arrived; +inf when
  /// none is gathered.
  [[nodiscard]] double gathered_due_s() const noexcept;
  /// Judges the camera frame being gathered at `now_s`: its verdict; nullptr when none is.
  [[nodiscard]] const MonitorEvent* judge_gathered(double now_s) noexcept;

  /// When the next heartbeat is due (shared clock): one camera period after the last verdict, and
  /// not before the frame being gathered is judged (its verdict, at most Cell::frame_gather_s
  /// later, is the one due).
  [[nodiscard]] double next_heartbeat_s() const noexcept;
  /// A verdict without a frame at `now_s` (a monitor tick on the schedule clock): `no data` once
  /// the last accepted frame is older than the stale timeout, `no robot state` once the last
  /// robot state is older than its timeout. Before the first robot state (schedule clock
  /// unknown): stop with `no robot state`, time 0 and sequence 0; then until the first frame,
  /// stop with `no data` at the tick's time, sequence 0: both without touching the monitor. A
  /// camera frame still gathered is judged first (judge_gathered; its verdict is not returned).
  [[nodiscard]] const MonitorEvent& heartbeat(double now_s) noexcept;

  /// The last verdict, published as `watch` shuts down: stop with `no data` (nothing will be seen
  /// any more) at `now_s`, numbered after every verdict before it, so that a receiver is told to
  /// stop before the heartbeats end rather than left to notice their silence. Nothing after it.
  [[nodiscard]] const MonitorEvent& final_stop(double now_s) noexcept;

  /// Whether `e` (returned by this watch) is a cycle of the people's monitor, a judged camera
  /// frame or a tick (its events: write_cycle_events(people(), cell_event())), rather than one of the watch's
  /// own stops (before the clock or the first frame is known, and the final stop).
  [[nodiscard]] bool from_the_monitor(const MonitorEvent& e) const noexcept { return &e != &blind_; }

  [[nodiscard]] const CellWatchCounts& counts() const noexcept { return counts_; }
  /// Sequence numbers the frames' sources and the robot skipped (SequenceGate::skipped()).
  [[nodiscard]] std::uint64_t frames_skipped() const noexcept { return frame_gate_.skipped(); }
  [[nodiscard]] std::uint64_t robot_states_skipped() const noexcept { return robot_gate_.skipped(); }
  /// Per camera, in the cell's order.
  [[nodiscard]] const std::vector<ClockOffsetMeter>& camera_offsets() const noexcept { return camera_offsets_; }
  /// Per camera, in the cell's order; the joints the estimators fused and gated: fused_joints().
  [[nodiscard]] const std::vector<CellCameraCounts>& camera_counts() const noexcept { return camera_counts_; }
  [[nodiscard]] const ClockOffsetMeter& robot_offset() const noexcept { return robot_offset_; }
  /// The shared clock's time of schedule time 0; NaN until known.
  [[nodiscard]] double epoch_s() const noexcept { return epoch_s_; }
  /// The people's monitors (their association, every person's monitor, the cell's verdict).
  [[nodiscard]] const PeopleMonitor& people() const noexcept { return people_; }
  /// The cell's last cycle as published: people().last_event(), but a frame's at the time the
  /// frame was captured (as the one person's events; PeopleMonitor's own is its clock, which a
  /// heartbeat may have moved past the frame).
  [[nodiscard]] const CellEvent& cell_event() const noexcept { return cell_event_; }
  /// Person 0's monitor: the one person's with Cell::people.max_people 1.
  [[nodiscard]] const Monitor& monitor() const noexcept { return people_.person(0); }
  /// The joints the people's estimators took from camera `id`, summed over the people
  /// (PredictionMode::Estimator; zeros otherwise).
  [[nodiscard]] FusedJoints fused_joints(std::uint32_t id) const noexcept;
  /// Where the last joint state was found on the schedule (ScheduleTracker::last_match()).
  [[nodiscard]] const ScheduleTracker& robot_place() const noexcept { return tracker_; }
  /// The skeletons of the camera frame judged last, moved to the world and onto the schedule
  /// clock, in the order people().associations() gives their people: the input of the event
  /// on_message() returned for them (what the viewer shows as sensed).
  [[nodiscard]] std::span<const SkeletonFrame> judged_frames() const noexcept { return judged_; }
  /// The first of judged_frames() (one person's frame); an empty frame before any was judged.
  [[nodiscard]] const SkeletonFrame& last_frame() const noexcept { return judged_.empty() ? no_frame_ : judged_.front(); }

 private:
  [[nodiscard]] double schedule_time(double shared_s) const noexcept;
  void check_robot_state(double now_s) noexcept;
  const MonitorEvent* on_frame(const InboundMessage& m, double arrival_s) noexcept;
  const MonitorEvent* on_robot_state(const InboundMessage& m, double arrival_s) noexcept;
  // The gathered camera frame through the people's monitor, its per-camera counts, its verdict.
  const MonitorEvent& judge(double now_s) noexcept;
  // The cell's verdict as the event published: the one person's own, or with several the
  // deciding person's event carrying the cell's verdict, time and number. A frame's at the time
  // it was captured (`captured_s`, schedule clock); NaN: a tick.
  const MonitorEvent& cell_verdict(double captured_s) noexcept;
  [[nodiscard]] std::optional<DatagramRejection> in_robot_order(const JointStateMessage& m) noexcept;

  const Cell& cell_;
  PeopleMonitor people_;
  ScheduleTracker tracker_;
  RobotState robot_state_{};
  JointVector q_ = JointVector::Zero();     // the last joint state in the robot's order
  JointVector qdot_ = JointVector::Zero();
  SequenceGate frame_gate_;
  SequenceGate robot_gate_;
  std::vector<ClockOffsetMeter> camera_offsets_;
  std::vector<CellCameraCounts> camera_counts_;
  ClockOffsetMeter robot_offset_;
  // The camera frame being gathered: its skeletons in the world, on the schedule clock (one
  // alone with one person), its camera's index, its stamp as sent, when its first arrived.
  std::vector<SkeletonFrame> gathered_;
  std::vector<SkeletonFrame> judged_;  // the frame judged last (gathered_ swapped in; both reserved)
  SkeletonFrame no_frame_{};
  std::size_t gathered_camera_ = 0;
  double gathered_stamp_s_ = 0.0;
  double gathered_since_s_ = 0.0;
  MonitorEvent blind_{};
  MonitorEvent verdict_{};  // the cell's verdict with several people (cell_verdict())
  CellEvent cell_event_{};  // the cell's last cycle as published
  CellWatchCounts counts_;
  double epoch_s_ = std::numeric_limits<double>::quiet_NaN();
  double last_robot_arrival_s_ = -std::numeric_limits<double>::infinity();
  double last_publish_s_ = -std::numeric_limits<double>::infinity();
  std::vector<double> newest_frame_s_;  // per person, schedule time
};

}  // namespace sweepwatch
