// sweepwatch play SCENARIO --to udp://ADDR:PORT | dds[:DOMAIN]: plays a scenario into a live cell in real time —
// its camera frames (through the tracker simulator when the scenario has one) and, before each,
// the robot's planned joint state, both stamped on the shared clock (the first frame's stamp is
// the schedule's time 0 for a cell whose clock starts at the first robot state).

#include <chrono>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>

#include "command.hpp"
#include "dds_options.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/dds/dds_transport.hpp"
#include "sweepwatch/live/udp_transport.hpp"
#include "sweepwatch/net/live_endpoint.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch::app {
namespace {

struct Args {
  std::string scenario;
  std::string to;
  double lead_s = 0.2;
  double robot_until_s = std::numeric_limits<double>::infinity();
  double discovery_s = 10.0;
  double delivery_s = 5.0;
  std::string only;  // "cameras" or "robot": play one host's part of the cell (empty: both)
  DdsNetworkArgs dds;
};

std::unique_ptr<LiveSender> open_sender(const LiveEndpoint& to, const DdsNetworkArgs& dds) {
  if (to.transport == LiveTransport::Dds) return std::make_unique<DdsLiveSender>(to.dds_domain, dds.network());
  return std::make_unique<UdpLiveSender>(to.udp);
}

int play(const Args& a) {
  const Scenario s = load_scenario(a.scenario);
  LiveEndpoint to;
  std::string problem;
  if (!parse_live_endpoint(a.to, to, problem)) throw InputError(a.to, 0, "--to", problem);
  const std::unique_ptr<LiveSender> sender = open_sender(to, a.dds);
  // Over DDS the monitor's readers have to be discovered first: what is written before is lost.
  if (!sender->wait_for_receiver(a.discovery_s)) {
    std::cerr << "play: no monitor found on " << to_string(to) << " within " << a.discovery_s << " s" << std::endl;
    return 1;
  }
  const auto& frames = s.camera.frames;
  const double t0 = frames.front().timestamp;
  // The scenario's time t is sent as stamp epoch + t, due at the same moment on the steady clock.
  const double epoch = shared_clock_now_s() + a.lead_s;
  const auto steady0 = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.lead_s);
  std::cerr << "playing " << s.name << " (" << frames.size() << " frames at " << s.camera_rate_hz << " Hz) to " << to_string(to)
            << std::endl;
  std::uint64_t frame_seq = 0;
  std::uint64_t state_seq = 0;
  std::size_t failed = 0;
  for (const SkeletonFrame& f : frames) {
    std::this_thread::sleep_until(steady0 + std::chrono::duration<double>(f.timestamp - t0));
    if (f.timestamp - t0 <= a.robot_until_s && a.only != "cameras") {
      const RobotState planned = planned_robot_state(s.schedule, f.timestamp);
      JointStateMessage state{epoch + f.timestamp, planned.q, planned.qdot};
      failed += sender->send(state, ++state_seq) ? 0 : 1;
    }
    if (a.only == "robot") continue;
    SkeletonFrame stamped = f;
    stamped.timestamp = epoch + f.timestamp;
    failed += sender->send(stamped, ++frame_seq) ? 0 : 1;
  }
  // Over DDS what a reader missed is resent until it acknowledges: exiting at once would lose it.
  const bool delivered = sender->wait_until_delivered(a.delivery_s);
  std::cout << s.name << ": sent " << frame_seq << " frames and " << state_seq << " robot states to " << to_string(to) << ", "
            << failed << " sends failed" << (delivered ? "" : ", not all acknowledged") << "\n";
  if (!delivered) std::cerr << "play: not every frame and robot state was acknowledged within " << a.delivery_s << " s" << std::endl;
  return delivered ? 0 : 1;
}

}  // namespace

Command add_play_command(CLI::App& program) {
  auto a = std::make_shared<Args>();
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
  a->dds.add_to(*cmd);
  return {cmd, [a] { return play(*a); }};
}

}  // namespace sweepwatch::app
