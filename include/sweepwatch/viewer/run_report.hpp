#pragma once
/// \file
/// A finished run as one self-contained HTML file: the viewer's page and script with the run's
/// data inlined — the 3D view scrubbable along time, the timing and verdict plots. Opens from
/// disk in a browser without a server or a network.

#include <filesystem>
#include <vector>

#include "sweepwatch/viewer/frame_snapshot.hpp"

namespace sweepwatch::viewer {

struct RunReportOptions {
  /// A full snapshot (sweep, curves) is kept at most this often in run time, and at every change
  /// of verdict; the plots keep every event.
  double keyframe_period_s = 0.2;
  SnapshotLimits limits{.sweep_cell_voxels = 4, .max_sweep_cells = 3000, .max_collision_points = 1500,
                        .robot_cell_voxels = 4, .max_robot_cells = 60000};
};

/// Collects a run for the report (not a hot-path object: it allocates as it goes).
class RunRecorder {
 public:
  RunRecorder(const Scenario& scenario, const SweptVolume& robot_sweep, const RunReportOptions& options = {});

  /// After every event of the replay (one person).
  void record(const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input);
  /// Several people (SnapshotBuilder::several_people): after each person's event, that person's
  /// index, event, monitor and the frame as delivered (nullptr for a tick); with one person the
  /// same as record().
  void record_person(std::size_t person, const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input);
  /// Several people: after each cycle's people's events, the cell's event and the people it
  /// expects. A keyframe holds every expected person; it is kept at the keyframe period, at every
  /// change of the cell's verdict and at every change of a person's verdict (or of who is
  /// expected). With one person nothing.
  void record_cell(const CellEvent& cell, PeopleSet expected);

  /// Writes the report. Throws std::runtime_error naming the file when it cannot be written.
  void write(const std::filesystem::path& html) const;

  [[nodiscard]] std::size_t keyframes() const noexcept { return keyframes_.size(); }

 private:
  RunReportOptions options_;
  SceneInfo scene_;
  SnapshotBuilder builder_;
  FrameSnapshot scratch_;  // captured into, then copied without its raw sweep
  CompletionWorkspace workspace_;  // the keyframes are completed in
  std::vector<FrameSnapshot> keyframes_;
  std::vector<HistoryRecord> history_;
  double last_keyframe_time_ = -1e300;
  Verdict last_verdict_ = Verdict::Stop;
  std::uint64_t frames_ = 0;
  std::uint64_t rejected_ = 0;
};

}  // namespace sweepwatch::viewer
