#pragma once
/// \file
/// Replaying a scenario through the monitor: the robot's sweep computed once (offline), the
/// camera frames fed in order (with clock ticks across gaps, so that missing data turns into a
/// stop), events written as JSON Lines, per-frame timings as CSV and their Table II summary
/// (`scenario/timing_summary.hpp`).

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/robot/robot_sweep_cache.hpp"
#include "sweepwatch/robot/schedule_clock.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/scenario/timing_summary.hpp"

namespace sweepwatch {

/// The robot's sweep over the scenario's whole schedule, on the monitor's grid, every link
/// radius grown by the scenario's robot margin. Robot volumes
/// merge intervals closer than `merge_gap_s` (a link that comes back to a voxel that soon
/// holds it throughout).
SweptVolume sweep_schedule(const Scenario& scenario, double merge_gap_s = 0.1);

/// The robot model the scenario's sweep is built with (link radii grown by the margin).
RobotModel swept_robot_model(const Scenario& scenario);

/// The cache key of the scenario's schedule sweep: its swept robot model, schedule, grid and
/// `merge_gap_s`.
RobotSweepKey schedule_sweep_key(const Scenario& scenario, double merge_gap_s = 0.1);

/// The robot sweep of a scenario through a cache file: loaded when `cache` holds the sweep of
/// exactly this robot, schedule, grid and margin; computed and saved when the file does not
/// exist. A file that exists but was made for something else (or is corrupt) is refused with
/// InputError: recompute it with `sweepwatch sweep-robot --scenario` (or delete it).
SweptVolume cached_schedule_sweep(const Scenario& scenario, const std::filesystem::path& cache, double merge_gap_s = 0.1);

/// The voxels of `volume` occupied at some time in [t0, t1], with those intervals (for looking at
/// one moment of a long robot sweep).
SweptVolume slice_in_time(const SweptVolume& volume, double t0, double t1);

struct ReplaySummary {
  std::string scenario;
  std::size_t frames = 0;
  std::size_t frames_accepted = 0;
  std::map<std::string, std::size_t> rejected_by_reason;
  std::size_t joints_repaired = 0;
  /// monitor.plausibility: per-joint: joints dropped from accepted frames as the ends of
  /// out-of-tolerance segments, and as the joints beyond them along their limb.
  std::size_t wild_joints_dropped = 0;
  std::size_t joints_dropped_beyond = 0;
  std::size_t events = 0;
  std::size_t stops = 0;
  std::size_t slows = 0;
  std::optional<double> first_stop_s;         ///< first Stop for a predicted collision
  std::optional<double> first_slow_s;         ///< first Slow
  std::optional<double> first_predicted_contact_s;  ///< the contact time that first stop predicted
  std::optional<double> first_no_data_stop_s;
  TimingSummary timing;
  /// Closed loop: the simulated robot's schedule time over the run (empty in the open loop, where
  /// it is the monitor's time).
  ScheduleTimeline robot_clock;
};

/// Called for every event of a replay with the monitor and the frame as the camera delivered it
/// (nullptr for a clock tick). With several people, for each person's event with that person's
/// monitor.
using EventCallback = std::function<void(const MonitorEvent&, const Monitor&, const SkeletonFrame* input)>;
/// The same as EventCallback with the person's index (the events' "person"; 0 with one person).
using PersonEventCallback = std::function<void(std::size_t person, const MonitorEvent&, const Monitor&, const SkeletonFrame* input)>;
/// Called after every cycle (a camera frame's skeletons, or a tick) with the cell's verdict: with
/// one person that person's verdict, with several the most severe (people_monitor.hpp).
using CellEventCallback = std::function<void(const CellEvent&, const PeopleMonitor&)>;

struct ReplayOptions {
  bool realtime = false;               ///< sleep so that frames arrive at their recorded times
  /// The simulated robot follows the monitor (docs/DESIGN.md 6.6, "Closed loop"): it waits at rest
  /// at the start of its schedule, then advances at the commanded speed scale (ScheduleClock),
  /// and the monitor is given its actual state and told so (MonitorSettings::closed_loop). False:
  /// it runs its plan whatever the monitor says (open loop).
  bool closed_loop = false;
  /// Closed loop: the monitor knows that the simulated robot takes each command at once, so it is
  /// reached only under the commands the governor can still give (MonitorSettings::
  /// robot_obeys_verdicts). False: it is checked against any command, as `watch` checks a measured
  /// robot (`run --measured-robot`: the verdicts of `watch` with `play --robot-follows`).
  bool robot_obeys_verdicts = true;
  std::ostream* events = nullptr;      ///< JSON Lines events (README.md "Events")
  std::ostream* timing_csv = nullptr;  ///< per-frame milliseconds per submodule
  /// Called for every event (after it is written), e.g. for progress, a viewer or to save a sweep.
  EventCallback on_event;
  /// Called for every event (after on_event) with its person's index, e.g. for a viewer of several people.
  PersonEventCallback on_person_event;
  /// Called for every cell verdict (after its person events), e.g. for an evaluation.
  CellEventCallback on_cell_event;
};

/// Runs the scenario's camera frames through a monitor over `robot`: one Monitor for the one-person
/// form, a PeopleMonitor of Scenario::people for several (each camera frame's skeletons together).
ReplaySummary replay(const Scenario& scenario, const SweptVolume& robot, const ReplayOptions& options = {});

/// One event as a JSON line (no newline). Deterministic: the same event gives the same bytes, so
/// timings are not in it (they go to the timing CSV). With `person` (several people watched), its
/// "person" key follows "camera".
std::string format_event(const MonitorEvent& event, std::int32_t person = Association::kNone);

/// The cell's verdict as a JSON line (kind "cell"; several people watched, README.md "Events").
std::string format_cell_event(const CellEvent& event);

/// The lines of the PeopleMonitor cycle just run (a camera frame's skeletons or a tick), as `run`
/// and `watch` write them (README.md "Events"): the event of every person the frame's skeletons
/// went to, in their order (a tick: of every expected person), each with its person when several
/// are watched; then, with several, the cell's line `cell` (people.last_event(), or as `watch`
/// published it).
void write_cycle_events(std::ostream& out, const PeopleMonitor& people, const CellEvent& cell);

}  // namespace sweepwatch
