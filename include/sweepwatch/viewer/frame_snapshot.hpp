#pragma once
/// \file
/// What the viewer shows of one monitor event, and of the run as a whole: plain data, copied out
/// of the monitor's thread so that serving it never touches the monitor.

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/viewer/display_cloud.hpp"

namespace sweepwatch::viewer {

/// Everything about the run that does not change per frame.
struct SceneInfo {
  std::string scenario;
  /// Tells one run from another (µs since the epoch at its start): a page watching `demo` sees
  /// the scenario change, and versions and sequence numbers start again.
  std::uint64_t run_id = 0;
  double grid_spacing_m = 0.0;
  double camera_rate_hz = 0.0;
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  double reaction_time_s = 0.0;   ///< T_r (monitor.reaction)
  double stopping_time_s = 0.0;   ///< the robot's stop at its reference speed (robot.stopping)
  double resume_after_s = 0.0;
  double prediction_shift_s = 0.0;
  std::string prediction;  ///< "paper", "none", "constant-velocity"
  std::string robot;       ///< robot model name
  std::array<double, kRobotDof> link_radius_m{};  ///< the links' own radii (without the margin)
  double robot_margin_m = 0.0;
  DisplayCloud robot_sweep;  ///< the whole schedule's sweep (with the margin), coarsened
};

/// How much of a frame the viewer copies.
struct SnapshotLimits {
  int sweep_cell_voxels = 2;                ///< human sweep cells: this many voxels a side
  std::size_t max_sweep_cells = 30000;      ///< ... at most this many
  /// Cell sizes tried (sweep_cell_voxels, one voxel more, …) until the whole sweep fits
  /// max_sweep_cells; the last is shown truncated when even it does not.
  int sweep_cell_tries = 3;
  std::size_t max_collision_points = 4000;  ///< colliding human voxels listed
  int robot_cell_voxels = 3;                ///< robot sweep cells (SceneInfo::robot_sweep)
  std::size_t max_robot_cells = 150000;
};

/// One joint as sensed and as repaired (world, m; NaN where absent).
struct JointView {
  Eigen::Vector3f sensed = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  Eigen::Vector3f position = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  JointStatus status = JointStatus::Missing;  ///< after repair
  Joint mapped_to = Joint::Neck;
};

/// A straight piece of a robot link at the event's time (world, m).
struct RobotSegment {
  Eigen::Vector3f a = Eigen::Vector3f::Zero();
  Eigen::Vector3f b = Eigen::Vector3f::Zero();
  std::uint8_t link = 0;  ///< 0-based
};

/// One monitor event as the viewer shows it.
struct FrameSnapshot {
  std::uint64_t sequence = 0;
  double time = 0.0;  ///< s, monitor clock
  bool has_frame = false;
  bool accepted = false;
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  double time_to_contact_s = std::numeric_limits<double>::infinity();
  double speed_scale = 0.0;  ///< the commanded speed scale (MonitorEvent::speed_scale)
  double window_begin_s = 0.0;
  double window_end_s = 0.0;
  CollisionResult collision{};
  std::array<JointView, kJointCount> joints{};
  CurveSet curves;            ///< boundary curves of the newest accepted frame
  CurveSet predicted_curves;  ///< of the predicted pose (constant-velocity mode), else empty
  CurveSet window_from;  ///< the swept window's poses (Monitor::last_window()), with their labels
  CurveSet window_to;
  SweepOptions sweep_options{};
  double sweep_spacing_m = 0.0;  ///< 0: nothing captured
  DisplayCloud human_sweep;                        ///< the whole window's sweep, made by complete()
  std::vector<Eigen::Vector3f> collision_points;  ///< centres of colliding human voxels (complete())
  std::vector<RobotSegment> robot;
  FrameTiming timing{};
  std::uint64_t frames = 0;           ///< camera frames so far
  std::uint64_t frames_rejected = 0;  ///< of which rejected
  /// Several people watched (a PeopleMonitor's cell, docs/DESIGN.md 6.7, "Several people"):
  /// entry p is person p's own snapshot (its verdict, speed scale and reason as the cell counts
  /// it: person_verdict), shown when that person is expected; the scalars above are then the
  /// cell's (verdict, reason, speed_scale; time_to_contact the deciding person's; window the span
  /// of the shown people's; timing the cycle's people's summed), and the per-person fields above
  /// stay empty. Empty with one person: the fields above are that person's, as they always were.
  std::vector<FrameSnapshot> people;
  bool shown = false;  ///< an entry of `people`: the person is expected now
  CellEvent cell{};    ///< several people: the cell's event the snapshot was taken at
};

/// Which people a cell expects now (bit p: person p).
using PeopleSet = std::bitset<kMaxPeople>;

/// The people `monitor` expects now.
[[nodiscard]] PeopleSet expected_people(const PeopleMonitor& monitor) noexcept;

/// One row of the timing and verdict plots (every event, Figs 11–12). Several people: one row per
/// cell event (SnapshotBuilder::end_cycle): the cell's verdict, reason and speed scale, the
/// deciding person's time to contact, the timing of the cycle's people's events summed, accepted
/// when any of their frames was.
struct HistoryRecord {
  std::uint64_t sequence = 0;
  double time = 0.0;
  FrameTiming timing{};
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  bool has_frame = false;
  bool accepted = false;
  double time_to_contact_s = std::numeric_limits<double>::infinity();
  double speed_scale = 0.0;  ///< the commanded speed scale (MonitorEvent::speed_scale)
  std::uint64_t frames_rejected = 0;  ///< cumulative
};


/// The static scene of a scenario: its settings and the robot's sweep, coarsened.
SceneInfo make_scene_info(const Scenario& scenario, const SweptVolume& robot_sweep, const SnapshotLimits& limits = {});

/// What SnapshotBuilder::complete() sweeps, coarsens and checks in, kept from one snapshot to the
/// next: a swept volume per display cell size tried (SnapshotLimits::sweep_cell_tries), one at the
/// monitor's grid for the collision points, the decimator's table and the colliding voxels —
/// grown by the first snapshots, reused after (each volume indexes the window's box densely, as
/// the monitor's does). One per thread that completes; not thread-safe.
class CompletionWorkspace {
 public:
  CompletionWorkspace(double grid_spacing_m, const SnapshotLimits& limits);

 private:
  friend class SnapshotBuilder;
  // Display cell c = grid × (sweep_cell_voxels + i): swept at grid × s, s the largest divisor of
  // c / grid within the volume's largest spacing (kMaxGridSpacing_m), then grouped by c / (grid × s).
  struct DisplayTry {
    SweptVolume volume;
    int factor = 1;
  };
  std::vector<DisplayTry> display_;
  SweptVolume fine_;                  // the monitor's grid
  Decimator decimator_;
  std::vector<VoxelKey> colliding_;
};

/// Fills snapshots from monitor events in two steps: capture() on the monitor's thread copies
/// what the event and monitor hold (scalars, joints, curves, the swept window's poses, the
/// robot's pose) — cheap, and allocation-free into a snapshot sized by reserve(); complete() on
/// any other thread (in a CompletionWorkspace of its own) sweeps the whole window at the
/// display's cell size (the monitor's check-driven sweep holds only the part near the robot) and
/// lists the collision points (the expensive part, kept off the monitor's thread). `robot_sweep`
/// must outlive the builder.
class SnapshotBuilder {
 public:
  SnapshotBuilder(const Scenario& scenario, const SweptVolume& robot_sweep, const SnapshotLimits& limits = {});

  /// `input` is the frame as the camera delivered it (nullptr for a tick). Counters
  /// (frames, frames_rejected) are the caller's. Allocation-free into a reserved snapshot.
  void capture(const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input, FrameSnapshot& out) noexcept;
  /// Fills human_sweep and collision_points from the captured window (with several people, each
  /// shown person's) in `workspace`: human_sweep is the window swept at the display's cell size
  /// (the limits' cell, or the next larger that holds the whole sweep within max_sweep_cells),
  /// not the monitor's grid coarsened (docs/DESIGN.md 6.7: the same cells but for ~2 % at the
  /// body's edge, at a twentieth of the work); the collision points are the monitor's grid's
  /// colliding voxels, swept only near the robot (the check-driven sweep, 6.3). Thread-safe with
  /// one workspace per thread (const).
  void complete(FrameSnapshot& snapshot, CompletionWorkspace& workspace) const;

  /// Sizes a snapshot's buffers to the limits (so that capturing into it allocates nothing);
  /// with several people, one entry of FrameSnapshot::people per person.
  void reserve(FrameSnapshot& snapshot) const;

  /// Whether the scenario watches several people (Scenario::people.max_people > 1: the events
  /// carry a person and a cell's line follows each cycle). Then the calls below apply.
  [[nodiscard]] bool several_people() const noexcept { return !people_.empty(); }
  /// Several people, monitor thread: person p's event of this cycle, with its monitor (which the
  /// event is the last of, and which must outlive the builder's use) and the frame as the camera
  /// delivered it (nullptr for a tick: the person's last delivered frame stays what is shown).
  /// A person beyond max_people is ignored. Allocation-free.
  void note_person(std::size_t person, const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input) noexcept;
  /// Several people: the cell's snapshot after a cycle: every person in `expected` that was noted
  /// captured into its entry of out.people (as capture() does for one), the cell's scalars at the
  /// top, the robot once. Allocation-free into a reserved snapshot.
  void capture_cell(const CellEvent& cell, PeopleSet expected, FrameSnapshot& out) noexcept;
  /// Several people: the history row of the cycle that `cell` closes (see HistoryRecord), and the
  /// start of the next cycle.
  [[nodiscard]] HistoryRecord end_cycle(const CellEvent& cell, std::uint64_t frames_rejected) noexcept;

  [[nodiscard]] const SnapshotLimits& limits() const noexcept { return limits_; }

 private:
  // What a person's snapshot is captured from (several people).
  struct PersonSource {
    const Monitor* monitor = nullptr;  // nullptr: not noted yet
    SkeletonFrame input{};             // the last frame delivered
    bool has_input = false;
  };
  static void reserve_person(FrameSnapshot& snapshot);
  void capture_person(const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input, FrameSnapshot& out) noexcept;
  void capture_robot(double time, const Monitor& m, FrameSnapshot& out) noexcept;

  SnapshotLimits limits_;
  double stale_timeout_s_ = 0.0;
  std::vector<PersonSource> people_;  // max_people entries with several people, else empty
  FrameTiming cycle_timing_{};        // this cycle's people's, summed
  bool cycle_accepted_ = false;
  RobotModel robot_;
  TaskSchedule schedule_;
  const SweptVolume& robot_sweep_;
  CollisionChecker checker_;
  RobotPose pose_;
};

/// The history row of an event.
HistoryRecord history_record(const MonitorEvent& event, std::uint64_t frames_rejected) noexcept;

}  // namespace sweepwatch::viewer
