// sweepwatch play SCENARIO --to udp://ADDR:PORT | dds[:DOMAIN]: plays a scenario into a live cell in real time —
// its camera frames, every person's skeleton in each (through the tracker simulator when the
// scenario has one), and before each frame the robot's joint state, both stamped on the shared
// clock (the first frame's stamp is the schedule's time 0 for a cell whose clock starts at the
// first robot state). The robot runs its
// plan, or with --robot-follows obeys the verdicts it hears there as `run`'s simulated robot does
// (the closed loop over the network).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>

#include "command.hpp"
#include "dds_options.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/dds/dds_transport.hpp"
#include "sweepwatch/live/udp_transport.hpp"
#include "sweepwatch/net/live_endpoint.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/robot/schedule_clock.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "verdict_input.hpp"

namespace sweepwatch::app {
namespace {

struct PlayArgs {
  std::string scenario;
  std::string to;
  double lead_s = 0.2;
  double robot_until_s = std::numeric_limits<double>::infinity();
  double discovery_s = 10.0;
  double delivery_s = 5.0;
  std::string only;  // "cameras" or "robot": play one host's part of the cell (empty: both)
  std::vector<std::uint32_t> cameras;  // play only these cameras' frames (empty: every camera's)
  std::optional<double> start_at_s;    // the shared clock's time of the first frame (several hosts agree on it)
  std::string follows;  // where the verdicts arrive (empty: the robot runs its plan)
  DdsNetworkArgs dds;
};

using SteadyClock = std::chrono::steady_clock;

SteadyClock::duration seconds(double s) { return std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(s)); }

// The played robot of --robot-follows: `run`'s closed loop (scenario/replay.cpp) over the network.
// It waits at rest at the first frame's schedule time, then follows each verdict's speed scale
// from the moment of the frame (or heartbeat) it answers until the next verdict's, at the
// stopping profile's deceleration and the governor's ramp (ScheduleClock). Verdicts are heard
// between frames; before sending the next joint state it waits, at most one camera period past
// the state's due time, for the answer to the last frame sent. A verdict heard after the robot's
// clock passed its moment takes effect from the clock's time (it cannot undo a state sent).
class FollowingRobot {
 public:
  FollowingRobot(const Scenario& s, std::unique_ptr<VerdictInput> verdicts)
      : schedule_(s.schedule),
        t0_(s.camera.frames.front().timestamp),
        period_s_(1.0 / s.camera_rate_hz),
        clock_(robot_clock_limits(s.monitor.reaction), t0_, t0_, 0.0),
        verdicts_(std::move(verdicts)) {}

  /// Hears verdicts until `due`, and on until the answer to the frame sent at scenario time
  /// `answered_t` came (a verdict of that time; at most one camera period past `due`).
  void hear_until(SteadyClock::time_point due, double answered_t) {
    awaited_t_ = answered_t;
    answered_ = !std::isfinite(answered_t);  // before the first frame nothing is awaited
    const auto limit = due + seconds(period_s_);
    for (auto now = SteadyClock::now(); now < limit; now = SteadyClock::now()) {
      if (now >= due && answered_) return;
      const double wait = std::chrono::duration<double>((now < due ? due : limit) - now).count();
      VerdictMessage m;
      DatagramRejection reason = DatagramRejection::BadJson;
      switch (verdicts_->poll(wait, m, reason)) {
        case InputPoll::Message: take(m); break;
        case InputPoll::Rejected: ++rejected_; break;
        case InputPoll::Idle: break;
      }
    }
    if (!answered_) ++unanswered_;  // not in time: the robot goes on with the last command
  }

  /// The robot's state at scenario time t: the clock advanced through the commands in force
  /// until then, each from its verdict's moment.
  [[nodiscard]] RobotState state_at(double t) {
    std::size_t used = 0;
    for (; used < pending_.size() && pending_[used].t <= t; ++used) {
      clock_.advance_to(pending_[used].t, commanded_);  // the old command held until this one's moment
      commanded_ = pending_[used].scale;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(used));
    clock_.advance_to(t, commanded_);
    return following_robot_state(schedule_, t, clock_.schedule_time(), clock_.speed_scale());
  }

  [[nodiscard]] std::uint64_t heard() const noexcept { return count_; }
  [[nodiscard]] std::uint64_t rejected() const noexcept { return rejected_; }
  [[nodiscard]] std::uint64_t unanswered() const noexcept { return unanswered_; }
  [[nodiscard]] double schedule_time() const noexcept { return clock_.schedule_time(); }

 private:
  // The verdict's time is the monitor's (0 at the first joint state, sent with the first frame);
  // the stamps pass through the shared clock's seconds since 1970 (about 1e-7 s apart).
  static constexpr double kSameTime_s = 1e-6;

  void take(const VerdictMessage& m) {
    if (heard_ && m.sequence < last_sequence_) return;  // older than one already obeyed (a heartbeat repeats its number)
    heard_ = true;
    last_sequence_ = m.sequence;
    ++count_;
    const double t = t0_ + m.time_s;
    // A newer verdict replaces what older ones said from its moment on: a heartbeat published
    // just before a frame was judged may carry a later time and the older command.
    while (!pending_.empty() && pending_.back().t >= t) pending_.pop_back();
    if (pending_.size() < kMaxPending) {
      pending_.push_back({t, m.speed_scale});
    } else {  // full (a flood of verdicts between two states): the last holds the slower of the two
      pending_.back().scale = std::min(pending_.back().scale, m.speed_scale);
    }
    // The frame's own verdict has its time (a heartbeat's is another: it is not what is awaited).
    if (std::abs(t - awaited_t_) <= kSameTime_s) answered_ = true;
  }

  struct Command {
    double t;      // scenario time from which it holds
    double scale;  // the verdict's speed scale
  };
  static constexpr std::size_t kMaxPending = 1024;  // verdicts between two joint states (bounded)

  const TaskSchedule& schedule_;
  double t0_;
  double period_s_;
  ScheduleClock clock_;
  std::unique_ptr<VerdictInput> verdicts_;
  double commanded_ = 0.0;
  std::vector<Command> pending_;  // by time: heard, not yet reached by the robot's clock
  bool heard_ = false;
  std::uint64_t last_sequence_ = 0;
  double awaited_t_ = -std::numeric_limits<double>::infinity();
  bool answered_ = true;
  std::uint64_t count_ = 0, rejected_ = 0, unanswered_ = 0;
};

std::unique_ptr<LiveSender> open_sender(const LiveEndpoint& to, const DdsNetworkArgs& dds) {
  if (to.transport == LiveTransport::Dds) return std::make_unique<DdsLiveSender>(to.dds_domain, dds.network());
  return std::make_unique<UdpLiveSender>(to.udp);
}

int play(const PlayArgs& a) {
  const Scenario s = load_scenario(a.scenario);
  LiveEndpoint to;
  std::string problem;
  if (!parse_live_endpoint(a.to, to, problem)) throw InputError(a.to, 0, "--to", problem);
  const std::unique_ptr<LiveSender> sender = open_sender(to, a.dds);
  std::optional<FollowingRobot> robot;
  if (!a.follows.empty()) {
    LiveEndpoint from;
    robot.emplace(s, open_verdict_input(a.follows, "--robot-follows", a.dds, from));
    std::cerr << "the robot follows the verdicts on " << to_string(from) << std::endl;
  }
  // Over DDS the monitor's readers have to be discovered first: what is written before is lost.
  if (!sender->wait_for_receiver(a.discovery_s)) {
    std::cerr << "play: no monitor found on " << to_string(to) << " within " << a.discovery_s << " s" << std::endl;
    return 1;
  }
  // Every camera's frames in order of arrival (a scenario with several cameras), else the one
  // camera's as they are captured: what `run` gives its monitor, in the same order.
  std::vector<CameraDelivery> deliveries = s.camera_deliveries;
  if (deliveries.empty())
    for (const SkeletonFrame& f : s.camera.frames) deliveries.push_back({f.timestamp, f});
  const double t0 = s.camera.frames.front().timestamp;
  // The scenario's time t is sent as stamp epoch + t, due at the same moment on the steady clock.
  const double now = shared_clock_now_s();
  const double epoch = a.start_at_s ? *a.start_at_s - t0 : now + a.lead_s;
  if (!(epoch + t0 >= now)) throw InputError(std::to_string(*a.start_at_s), 0, "--start-at", "is in the past");
  const auto steady0 = SteadyClock::now() + seconds(epoch + t0 - now);
  const auto played = [&](std::uint32_t camera) {
    return a.only != "robot" && (a.cameras.empty() || std::find(a.cameras.begin(), a.cameras.end(), camera) != a.cameras.end());
  };
  std::cerr << "playing " << s.name << " (" << deliveries.size() << " frames of " << std::max<std::size_t>(1, s.cameras.size())
            << " cameras at " << s.camera_rate_hz << " Hz) to " << to_string(to) << std::endl;
  // Each (camera, person) numbers its own frames (SkeletonFrame.msg: one sequence per source).
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t> frame_seq;
  std::uint64_t frames_sent = 0;
  std::uint64_t state_seq = 0;
  std::size_t failed = 0;
  double last_sent = -std::numeric_limits<double>::infinity();
  double newest = -std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d < deliveries.size();) {
    const SkeletonFrame& f = deliveries[d].frame;
    // One camera frame: the skeletons of every person that camera saw in one image, delivered
    // together (`run` judges them together, and `watch` gathers them). They go out back to back
    // after one joint state, and the following robot waits for the frame's verdict only after
    // the last of them.
    std::size_t next = d + 1;
    while (next < deliveries.size() && deliveries[next].frame.camera_id == f.camera_id && deliveries[next].frame.timestamp == f.timestamp &&
           deliveries[next].arrival_s == deliveries[d].arrival_s)
      ++next;
    const auto due = steady0 + seconds(deliveries[d].arrival_s - t0);
    if (robot) {
      robot->hear_until(due, last_sent);
    } else {
      std::this_thread::sleep_until(due);
    }
    // The robot where `run`'s is when the monitor takes this frame: at the newest time seen (a
    // late camera's frame does not turn the clock back).
    newest = std::max(newest, f.timestamp);
    if (newest - t0 <= a.robot_until_s && a.only != "cameras") {
      const RobotState r = robot ? robot->state_at(newest) : planned_robot_state(s.schedule, newest);
      JointStateMessage state{epoch + newest, r.q, r.qdot};
      failed += sender->send(state, ++state_seq) ? 0 : 1;
    }
    last_sent = f.timestamp;  // its verdict is the next state's to wait for (a camera host sends the frame)
    for (; d < next; ++d) {
      if (!played(f.camera_id)) continue;
      SkeletonFrame stamped = deliveries[d].frame;
      stamped.timestamp = epoch + stamped.timestamp;
      failed += sender->send(stamped, ++frame_seq[{stamped.camera_id, stamped.person_id}]) ? 0 : 1;
      ++frames_sent;
    }
  }
  // Over DDS what a reader missed is resent until it acknowledges: exiting at once would lose it.
  const bool delivered = sender->wait_until_delivered(a.delivery_s);
  std::cout << s.name << ": sent " << frames_sent << " frames and " << state_seq << " robot states to " << to_string(to) << ", "
            << failed << " sends failed" << (delivered ? "" : ", not all acknowledged") << "\n";
  if (robot)
    std::cout << "  the robot followed " << robot->heard() << " verdicts (" << robot->rejected() << " dropped, "
              << robot->unanswered() << " frames unanswered in time), ended at schedule time " << robot->schedule_time() << " s\n";
  if (!delivered) std::cerr << "play: not every frame and robot state was acknowledged within " << a.delivery_s << " s" << std::endl;
  return delivered ? 0 : 1;
}

}  // namespace

Command add_play_command(CLI::App& program) {
  auto a = std::make_shared<PlayArgs>();
  CLI::App* cmd = program.add_subcommand("play", "play a scenario into a live cell in real time: camera frames and robot joint states over UDP or DDS");
  cmd->add_option("SCENARIO", a->scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--to", a->to, "where the cell listens: udp://ADDR:PORT, dds or dds:DOMAIN")->required();
  cmd->add_option("--lead", a->lead_s, "seconds between start and the first frame")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->add_option("--robot-until", a->robot_until_s, "stop sending joint states this many seconds after the first frame (the frames go on)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--discovery", a->discovery_s, "over DDS: how long to wait for the monitor's readers before giving up, s")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  cmd->add_option("--delivery", a->delivery_s, "over DDS: how long to wait at the end until the monitor acknowledged everything sent, s")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  cmd->add_option("--only", a->only, "send only the camera frames or only the robot's joint states (a camera host's or the robot host's part)")
      ->check(CLI::IsMember({"cameras", "robot"}));
  cmd->add_option("--camera", a->cameras, "send only this camera's frames (a scenario with several cameras: one camera host's part; repeatable)");
  cmd->add_option("--start-at", a->start_at_s,
                  "the shared clock's time (s since 1970) of the first frame, for hosts that play parts of one scenario together (default: now + --lead)");
  cmd->add_option("--robot-follows", a->follows,
                  "the played robot obeys the verdicts heard here (udp://ADDR:PORT, dds or dds:DOMAIN): the closed loop over the network");
  a->dds.add_to(*cmd);
  return {cmd, [a] { return play(*a); }};
}

}  // namespace sweepwatch::app
