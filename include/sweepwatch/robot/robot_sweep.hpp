#pragma once
/// \file
/// The robot's boundary curves and its swept volume over a task (§4, offline part): every link
/// is a tube of its radius around its path, drawn as rings no farther apart than the grid
/// spacing, each ring a closed curve of points no farther apart than the grid spacing, and both
/// ends of every tube closed by concentric rings down to its axis. The rings
/// of consecutive poses are swept by the same routine as the human (sweep.hpp).

#include <cstddef>
#include <vector>

#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/sweep/curve_set.hpp"
#include "sweepwatch/sweep/sweep.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"

namespace sweepwatch {

/// Label of a robot curve segment: the 0-based body index (body 0 = link 1 of the paper).
constexpr std::uint32_t robot_label(std::size_t body) noexcept { return static_cast<std::uint32_t>(body); }

/// Precomputed ring layout of one robot for one grid spacing (the model half of a model/data
/// split: build it once, then fill caller-owned curve sets per pose without allocation).
class RobotCurveBuilder {
 public:
  RobotCurveBuilder(const RobotModel& model, double spacing_m);

  /// A curve set with this robot's layout (allocates; call once per buffer).
  [[nodiscard]] CurveSet make_curve_set() const { return layout_; }
  /// World positions of every ring point at joint angles q. Allocation-free.
  void build(const JointVector& q, CurveSet& out) const noexcept;

  [[nodiscard]] const RobotModel& model() const noexcept { return model_; }
  [[nodiscard]] std::size_t ring_count() const noexcept { return layout_.curves.size(); }
  [[nodiscard]] std::size_t point_count() const noexcept { return local_.size(); }

 private:
  RobotModel model_;
  std::vector<Eigen::Vector3d> local_;  // ring points in their body's frame
  std::vector<std::uint8_t> body_;      // body index of each point
  CurveSet layout_;
};

struct RobotSweepOptions {
  /// Poses are taken from the trajectory's waypoints, skipping those that move no ring point
  /// farther than this from the last pose used (0: the grid spacing).
  double max_step_m = 0.0;
};

struct RobotSweepStats {
  std::size_t waypoints = 0;
  std::size_t poses_swept = 0;
};

/// Sweeps a task's trajectory into `out` (which sets the grid spacing; it is not cleared), times
/// on the monitor's clock: task.start_time_s + (t − trajectory.start()). No caps: a link's ends
/// lie inside its neighbours' tubes. Releases the volume's spare capacity at the end.
SweepStatus sweep_robot_task(const RobotCurveBuilder& builder, const RobotTask& task, const RobotSweepOptions& options,
                             SweptVolume& out, RobotSweepStats* stats = nullptr);

}  // namespace sweepwatch
