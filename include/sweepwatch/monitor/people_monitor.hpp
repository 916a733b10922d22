#pragma once
/// \file
/// Several people in one cell (issue 13; docs/DESIGN.md 6.10): one Monitor per person, the
/// skeletons of each camera frame associated to people by a gate on their trunk anchors (neck and
/// hips), and the cell's verdict the most severe of every expected person's. Workspaces (the
/// monitors, the cost matrix) are sized at construction for PeopleSettings::max_people: the
/// per-frame calls allocate nothing and throw nothing.

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "sweepwatch/monitor/monitor.hpp"

namespace sweepwatch {

/// Range of PeopleSettings::max_people (each person has its own monitor and its workspaces).
inline constexpr std::size_t kMaxPeople = 8;
/// At most this many skeletons of one camera frame are associated; more are counted as overflow.
inline constexpr std::size_t kMaxSkeletonsPerFrame = 16;

struct PeopleSettings {
  /// 1: no association, every skeleton is the one person's (the single-person monitor as before:
  /// its continuity judge decides whether two frames can be one body). 2..kMaxPeople: people are
  /// told apart by the gate below, each gets its own Monitor.
  std::size_t max_people = 1;
  /// σ of a trunk anchor's position between two sightings of one person (tracker noise, the
  /// cameras' calibration, the trunk's sway), m, per axis.
  double anchor_sigma_m = 0.05;
  /// The fastest a trunk moves between two sightings (ISO 13855's walking speed K = 1.6 m/s): the
  /// gate widens by this times the time since the person was last seen.
  double max_trunk_speed_mps = 1.6;
  /// An anchor is consistent with a person when d² / (σ² + (v·Δt)²) ≤ this: the χ²₃ 99.9 % point.
  double anchor_gate = 16.27;
  /// A person not seen for the stale timeout whose last sighting's neck was farther than this
  /// (horizontally) from the robot's base has left the cell and no longer counts. Infinite (the
  /// default): a person once seen is expected for good, so one hidden from every camera keeps
  /// the cell at `no data` (a watchdog that cannot see must not say clear).
  double leave_distance_m = std::numeric_limits<double>::infinity();
};

/// What became of one skeleton of a camera frame.
struct Association {
  static constexpr std::int32_t kNone = -1;
  std::int32_t person = kNone;  ///< the person it was given to; kNone: overflow or unassociable
  double cost = 0.0;            ///< its association cost (PeopleMonitor's gate: a negative log-likelihood); 0 for a new person
  bool started = false;         ///< it started a new person
  bool overflow = false;        ///< no person matched and none was free (or more than kMaxSkeletonsPerFrame)
  bool unassociable = false;    ///< its neck or both hips were not observed
};

/// The cell's verdict after one cycle (a camera frame or a tick).
struct CellEvent {
  double time = 0.0;
  std::uint64_t sequence = 0;  ///< 0, 1, 2, ... over the cell's events
  bool has_frame = false;      ///< false for a tick
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  double speed_scale = 0.0;
  /// The person whose verdict is the cell's (the smallest speed scale; ties: the more severe
  /// verdict, then the lower index); kNone when no person is expected or people overflowed.
  std::int32_t person = Association::kNone;
  std::uint32_t people = 0;        ///< people expected now
  std::uint64_t overflow = 0;      ///< skeletons no person could take, since the start
  std::uint64_t unassociable = 0;  ///< skeletons without neck or hips, since the start
};

/// The verdict a person gives the cell (docs/DESIGN.md 6.10).
struct PersonVerdict {
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  double speed_scale = 0.0;
};

/// What a person whose monitor's last event is `last` gives the cell at `time`: that event's
/// verdict, or stop for `no data` once the person's last accepted frame is older than the stale
/// timeout (a person not seen this cycle). The most severe of these is the cell's verdict.
[[nodiscard]] PersonVerdict person_verdict(const MonitorEvent& last, double time, double stale_timeout_s) noexcept;

/// The cell watchdog over several people.
class PeopleMonitor {
 public:
  /// Builds max_people monitors of `monitor` over `robot` (and the robot's model, as Monitor).
  /// Throws std::invalid_argument for max_people outside [1, kMaxPeople], non-positive σ, speed or
  /// gate, and as Monitor does.
  PeopleMonitor(const PeopleSettings& people, const MonitorSettings& monitor, const SweptVolume& robot,
                const RobotModel* robot_model = nullptr);

  /// The robot's state for every person's next cycle (Monitor::observe_robot).
  void observe_robot(const RobotState& state) noexcept;
  /// Monitor::lose_robot_state for every person.
  void lose_robot_state(VerdictReason why = VerdictReason::NoRobotState) noexcept;

  /// One camera frame's skeletons (one camera, one capture time): each associated to a person
  /// (greedy on the gated cost matrix, docs/DESIGN.md 6.10) and processed by that person's
  /// monitor; an unmatched one starts a person while one is free. Then the cell's verdict.
  const CellEvent& process(std::span<const SkeletonFrame> skeletons) noexcept;
  /// A clock tick: every expected person's monitor ticks (Monitor::tick), then the cell's verdict.
  const CellEvent& tick(double now) noexcept;

  [[nodiscard]] const CellEvent& last_event() const noexcept { return cell_; }
  /// The last process()'s skeletons, one entry each in their order.
  [[nodiscard]] std::span<const Association> associations() const noexcept { return {associations_.data(), batch_size_}; }
  /// Person i's monitor (i < max_people).
  [[nodiscard]] const Monitor& person(std::size_t i) const noexcept { return monitors_[i]; }
  /// Whether person i is expected (seen and not left; in the single-person form always person 0).
  [[nodiscard]] bool expected(std::size_t i) const noexcept { return slots_[i].in_use; }
  [[nodiscard]] std::size_t max_people() const noexcept { return monitors_.size(); }
  [[nodiscard]] const PeopleSettings& settings() const noexcept { return settings_; }

 private:
  // The trunk anchors association gates on.
  static constexpr std::array<Joint, 3> kAnchors{Joint::Neck, Joint::LHip, Joint::RHip};
  struct Slot {
    bool in_use = false;
    std::array<Eigen::Vector3d, 3> anchor{};  // at the last sighting (NaN: not seen then)
    std::array<double, 3> anchor_time{};
    double last_seen = 0.0;
  };
  // Mean over the anchors of min(d²/S, gate) + 3 ln(S/σ²), or +inf when fewer than two anchors are consistent.
  [[nodiscard]] double gate_cost(const SkeletonFrame& skeleton, const Slot& slot, double now) const noexcept;
  void remember(Slot& slot, const SkeletonFrame& skeleton) noexcept;
  // The gate's variance of an anchor sighted at anchor_time, for a skeleton at t.
  [[nodiscard]] double anchor_variance(double anchor_time, double t) const noexcept;
  // Whether any anchor the skeleton has lies within some expected person's gate (alone).
  [[nodiscard]] bool anyone_near(const SkeletonFrame& skeleton) const noexcept;
  void release_people_who_left(double now) noexcept;
  void adopt_the_one_person(const MonitorEvent& e) noexcept;
  void decide(double time, bool has_frame) noexcept;

  PeopleSettings settings_;
  double stale_timeout_s_ = 0.0;
  Eigen::Vector3d robot_base_ = Eigen::Vector3d::Zero();
  std::vector<Monitor> monitors_;
  std::vector<Slot> slots_;
  std::vector<double> cost_;               // kMaxSkeletonsPerFrame × max_people, row-major
  std::vector<Association> associations_;  // kMaxSkeletonsPerFrame
  std::vector<bool> person_taken_;         // this frame
  std::size_t batch_size_ = 0;
  double last_overflow_time_ = -std::numeric_limits<double>::infinity();
  double last_unwatched_time_ = -std::numeric_limits<double>::infinity();  // an unassociable skeleton near nobody
  double now_ = -std::numeric_limits<double>::infinity();
  std::uint64_t sequence_ = 0;
  CellEvent cell_;
};

}  // namespace sweepwatch
