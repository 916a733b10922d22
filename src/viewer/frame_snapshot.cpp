#include "sweepwatch/viewer/frame_snapshot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/sweep/sweep.hpp"

namespace sweepwatch::viewer {
namespace {

constexpr std::size_t kMaxRobotSegments = 32;
// The largest window box complete() indexes densely (8 bytes a cell): the monitor's own bound.
constexpr double kMaxDenseCells = 1 << 22;

// Copies `from` into `to` within to's capacity (a layout never grows past the human curve set's).
void copy_curves(const CurveSet& from, CurveSet& to) noexcept {
  const std::size_t points = std::min({from.points.size(), from.labels.size(), to.points.capacity(), to.labels.capacity()});
  to.points.assign(from.points.begin(), from.points.begin() + static_cast<std::ptrdiff_t>(points));
  to.labels.assign(from.labels.begin(), from.labels.begin() + static_cast<std::ptrdiff_t>(points));
  to.curves.clear();
  for (const Curve& c : from.curves)
    if (c.first + c.count <= points && to.curves.size() < to.curves.capacity()) to.curves.push_back(c);
}

// A person's time to contact as the cell counts it: none once the person's verdict is no longer
// its last event's (stale: person_verdict).
double time_to_contact(const MonitorEvent& last, const PersonVerdict& counted) noexcept {
  if (counted.verdict != last.verdict || counted.reason != last.reason) return std::numeric_limits<double>::infinity();
  return last.time_to_contact_s;
}

}  // namespace

SceneInfo make_scene_info(const Scenario& s, const SweptVolume& robot_sweep, const SnapshotLimits& limits) {
  SceneInfo info;
  info.scenario = s.name;
  info.run_id = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  info.grid_spacing_m = s.monitor.grid_spacing_m;
  info.camera_rate_hz = s.camera_rate_hz;
  info.t_begin_s = s.t_begin;
  info.t_end_s = s.t_end;
  info.reaction_time_s = s.monitor.reaction.reaction_time_s();
  info.stopping_time_s = s.monitor.reaction.stopping.stopping_time_s;
  info.resume_after_s = s.monitor.reaction.resume_after_s;
  info.prediction_shift_s = s.monitor.prediction.shift_s;
  info.prediction = to_string(s.monitor.prediction.mode);
  info.robot = s.robot.name;
  info.link_radius_m = s.robot.link_radius_m;
  info.robot_margin_m = s.robot_margin_m;
  Decimator d(limits.max_robot_cells);
  info.robot_sweep.cells.reserve(limits.max_robot_cells);
  d.decimate(robot_sweep, limits.robot_cell_voxels, robot_sweep.merge_gap(), info.robot_sweep);
  return info;
}

SnapshotBuilder::SnapshotBuilder(const Scenario& s, const SweptVolume& robot_sweep, const SnapshotLimits& limits)
    : limits_(limits),
      robot_(s.robot),
      schedule_(s.schedule),
      robot_sweep_(robot_sweep),
      checker_(s.monitor.grid_spacing_m, s.monitor.collision) {
  checker_.prepare(robot_sweep_);
  stale_timeout_s_ = s.monitor.stale_timeout_s;
  if (s.people.max_people > 1) people_.resize(std::min(s.people.max_people, kMaxPeople));
}

PeopleSet expected_people(const PeopleMonitor& monitor) noexcept {
  PeopleSet out;
  for (std::size_t p = 0; p < monitor.max_people() && p < out.size(); ++p) out[p] = monitor.expected(p);
  return out;
}

void SnapshotBuilder::reserve(FrameSnapshot& snap) const {
  reserve_person(snap);
  snap.robot.reserve(kMaxRobotSegments);
  snap.people.resize(people_.size());
  for (FrameSnapshot& person : snap.people) reserve_person(person);
}

void SnapshotBuilder::reserve_person(FrameSnapshot& snap) {
  const CurveSet layout = make_human_curve_set();
  for (CurveSet* c : {&snap.curves, &snap.predicted_curves, &snap.window_from, &snap.window_to}) {
    c->points.reserve(layout.points.size());
    c->labels.reserve(layout.labels.size());
    c->curves.reserve(layout.curves.size());
  }
}

void SnapshotBuilder::capture(const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input, FrameSnapshot& out) noexcept {
  capture_person(e, m, input, out);
  capture_robot(e.time, m, out);
}

void SnapshotBuilder::capture_person(const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input, FrameSnapshot& out) noexcept {
  out.sequence = e.sequence;
  out.time = e.time;
  out.has_frame = e.has_frame;
  out.accepted = e.frame_accepted;
  out.verdict = e.verdict;
  out.reason = e.reason;
  out.time_to_contact_s = e.time_to_contact_s;
  out.speed_scale = e.speed_scale;
  out.window_begin_s = e.window_begin_s;
  out.window_end_s = e.window_end_s;
  out.collision = e.collision;
  out.timing = e.timing;
  if (input != nullptr) {
    for (Joint j : kAllJoints) {
      JointView& v = out.joints[index(j)];
      v.sensed = (*input)[j].position.cast<float>();
      v.position = e.repaired[j].position.cast<float>();
      v.status = e.repaired[j].status;
      v.mapped_to = e.repaired[j].mapped_to;
    }
  }
  // The sweep and curves are the last accepted frame's: they stand while a rejected frame's
  // verdict holds.
  copy_curves(m.newest_curves(), out.curves);
  if (const CurveSet* predicted = m.predicted_curves()) {
    copy_curves(*predicted, out.predicted_curves);
  } else {
    out.predicted_curves.points.clear();
    out.predicted_curves.curves.clear();
  }
  const Monitor::Window window = m.last_window();
  out.sweep_spacing_m = 0.0;
  if (window.from != nullptr) {
    copy_curves(*window.from, out.window_from);
    copy_curves(*window.to, out.window_to);
    out.sweep_options = m.settings().sweep;
    out.sweep_spacing_m = m.settings().grid_spacing_m;
  }
  out.human_sweep.cells.clear();
  out.collision_points.clear();
}

void SnapshotBuilder::capture_robot(double time, const Monitor& m, FrameSnapshot& out) noexcept {
  out.robot.clear();
  // Where the robot is as the monitor was told (closed loop: behind its plan), else its plan.
  const RobotState* state = m.robot_state();
  forward_kinematics(robot_, state != nullptr ? state->q : joints_at(schedule_, time), pose_);
  for (std::size_t b = 0; b < kRobotDof; ++b) {
    const auto& path = robot_.link_paths[b];
    for (std::size_t p = 0; p + 1 < path.size() && out.robot.size() < kMaxRobotSegments; ++p)
      out.robot.push_back({(pose_.body[b] * path[p]).cast<float>(), (pose_.body[b] * path[p + 1]).cast<float>(),
                           static_cast<std::uint8_t>(b)});
  }
}

void SnapshotBuilder::note_person(std::size_t person, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) noexcept {
  if (person >= people_.size()) return;
  PersonSource& source = people_[person];
  source.monitor = &m;
  if (input != nullptr) {
    source.input = *input;
    source.has_input = true;
  }
  cycle_timing_.filter_repair_ms += e.timing.filter_repair_ms;
  cycle_timing_.curves_ms += e.timing.curves_ms;
  cycle_timing_.sweep_ms += e.timing.sweep_ms;
  cycle_timing_.check_ms += e.timing.check_ms;
  cycle_timing_.total_ms += e.timing.total_ms;
  cycle_timing_.estimator_ms += e.timing.estimator_ms;
  cycle_accepted_ = cycle_accepted_ || e.frame_accepted;
}

void SnapshotBuilder::capture_cell(const CellEvent& cell, PeopleSet expected, FrameSnapshot& out) noexcept {
  out.cell = cell;
  out.sequence = cell.sequence;
  out.time = cell.time;
  out.has_frame = cell.has_frame;
  out.accepted = cycle_accepted_;
  out.verdict = cell.verdict;
  out.reason = cell.reason;
  out.speed_scale = cell.speed_scale;
  out.time_to_contact_s = std::numeric_limits<double>::infinity();
  out.collision = {};
  out.timing = cycle_timing_;
  out.window_begin_s = std::numeric_limits<double>::infinity();
  out.window_end_s = -std::numeric_limits<double>::infinity();
  const Monitor* any = nullptr;
  for (std::size_t p = 0; p < people_.size() && p < out.people.size(); ++p) {
    FrameSnapshot& person = out.people[p];
    const PersonSource& source = people_[p];
    person.shown = expected[p] && source.monitor != nullptr;
    if (!person.shown) continue;
    const Monitor& m = *source.monitor;
    any = &m;
    capture_person(m.last_event(), m, source.has_input ? &source.input : nullptr, person);
    // Its verdict as the cell counts it: a person not seen for the stale timeout is no data.
    const PersonVerdict v = person_verdict(m.last_event(), cell.time, stale_timeout_s_);
    person.verdict = v.verdict;
    person.reason = v.reason;
    person.speed_scale = v.speed_scale;
    person.time_to_contact_s = time_to_contact(m.last_event(), v);
    if (static_cast<std::int32_t>(p) == cell.person) out.time_to_contact_s = person.time_to_contact_s;
    out.window_begin_s = std::min(out.window_begin_s, person.window_begin_s);
    out.window_end_s = std::max(out.window_end_s, person.window_end_s);
  }
  if (any == nullptr) out.window_begin_s = out.window_end_s = cell.time;
  // The people's own fields are in their entries; the cell's snapshot has none of its own.
  out.curves.points.clear();
  out.curves.curves.clear();
  out.predicted_curves.points.clear();
  out.predicted_curves.curves.clear();
  out.sweep_spacing_m = 0.0;
  out.human_sweep.cells.clear();
  out.collision_points.clear();
  out.joints = {};
  if (any != nullptr) {
    capture_robot(cell.time, *any, out);  // every person's monitor is told the same robot
  } else {
    out.robot.clear();
  }
}

HistoryRecord SnapshotBuilder::end_cycle(const CellEvent& cell, std::uint64_t frames_rejected) noexcept {
  HistoryRecord r;
  r.sequence = cell.sequence;
  r.time = cell.time;
  r.timing = cycle_timing_;
  r.verdict = cell.verdict;
  r.reason = cell.reason;
  r.has_frame = cell.has_frame;
  r.accepted = cycle_accepted_;
  r.speed_scale = cell.speed_scale;
  r.frames_rejected = frames_rejected;
  if (cell.person >= 0 && static_cast<std::size_t>(cell.person) < people_.size())
    if (const Monitor* m = people_[static_cast<std::size_t>(cell.person)].monitor; m != nullptr)
      r.time_to_contact_s = time_to_contact(m->last_event(), person_verdict(m->last_event(), cell.time, stale_timeout_s_));
  cycle_timing_ = {};
  cycle_accepted_ = false;
  return r;
}

CompletionWorkspace::CompletionWorkspace(double grid_spacing_m, const SnapshotLimits& limits)
    : fine_(grid_spacing_m), decimator_(limits.max_sweep_cells) {
  const int first = std::max(limits.sweep_cell_voxels, 1);
  for (int cell = first; cell < first + std::max(limits.sweep_cell_tries, 1); ++cell) {
    int sweep = cell;
    while (sweep > 1 && (cell % sweep != 0 || grid_spacing_m * sweep > kMaxGridSpacing_m + 1e-12)) --sweep;
    display_.push_back({SweptVolume(grid_spacing_m * sweep), cell / sweep});
  }
  colliding_.reserve(limits.max_collision_points);
}

namespace {

// Sweeps a snapshot's captured window into `out` (cleared first; its box indexed densely when it
// has at most kMaxDenseCells, as the monitor does: an array lookup instead of a hash probe).
SweepStatus sweep_captured_window(const FrameSnapshot& snap, const SweepFilter* filter, SweptVolume& out) {
  out.clear();
  const CurveSet* poses[2] = {&snap.window_from, &snap.window_to};
  Eigen::Vector3i lo, hi;
  if (curve_box(poses, out.spacing(), lo, hi)) {
    const double cells = (hi - lo + Eigen::Vector3i::Ones()).cast<double>().prod();
    if (cells <= kMaxDenseCells) {
      out.reserve_dense(static_cast<std::size_t>(cells));
      (void)out.set_dense_box(lo, hi);  // within its reservation and empty: cannot refuse (a refusal would only hash)
    }
  }
  return sweep_window(snap.window_from, snap.window_begin_s, snap.window_to, snap.window_end_s, snap.sweep_options, out, filter);
}

}  // namespace

void SnapshotBuilder::complete(FrameSnapshot& snap, CompletionWorkspace& w) const {
  for (FrameSnapshot& person : snap.people)
    if (person.shown) complete(person, w);
  snap.human_sweep.cells.clear();
  snap.human_sweep.source_voxels = 0;
  snap.human_sweep.truncated = false;
  snap.collision_points.clear();
  if (snap.sweep_spacing_m <= 0.0) return;                                  // nothing captured
  if (std::abs(snap.sweep_spacing_m - w.fine_.spacing()) > 1e-12) return;  // not the scenario's grid: nothing to show
  if (snap.reason == VerdictReason::SweepFailed) return;                    // the monitor could not sweep it: none shown
  // The window swept at the display's cell size, the next larger while the cells exceed the
  // budget; a window that does not sweep shows none.
  snap.human_sweep.cells.reserve(limits_.max_sweep_cells);
  for (CompletionWorkspace::DisplayTry& display : w.display_) {
    if (sweep_captured_window(snap, nullptr, display.volume) != SweepStatus::Ok) display.volume.clear();
    w.decimator_.decimate(display.volume, display.factor, 0.0, snap.human_sweep);
    if (!snap.human_sweep.truncated) break;
  }
  if (snap.reason != VerdictReason::CollisionPredicted) return;
  // The colliding voxels on the monitor's grid: only what is near the robot can collide, so only
  // that is swept (the checker is the sweep's filter, as in the monitor's check-driven sweep).
  if (sweep_captured_window(snap, &checker_, w.fine_) != SweepStatus::Ok) return;
  std::vector<VoxelKey>& colliding = w.colliding_;
  colliding.clear();
  CollisionResult r;
  if (checker_.check(w.fine_, robot_sweep_, r, &colliding) != CheckStatus::Ok) return;  // grids differ: no points to show
  snap.collision.colliding_voxels = r.colliding_voxels;  // the event has none (MonitorEvent::collision): the whole window's count
  for (VoxelKey k : colliding) snap.collision_points.push_back(voxel_center(k, snap.sweep_spacing_m).cast<float>());
}

HistoryRecord history_record(const MonitorEvent& e, std::uint64_t frames_rejected) noexcept {
  HistoryRecord r;
  r.sequence = e.sequence;
  r.time = e.time;
  r.timing = e.timing;
  r.verdict = e.verdict;
  r.reason = e.reason;
  r.has_frame = e.has_frame;
  r.accepted = e.frame_accepted;
  r.time_to_contact_s = e.time_to_contact_s;
  r.speed_scale = e.speed_scale;
  r.frames_rejected = frames_rejected;
  return r;
}

}  // namespace sweepwatch::viewer
