// sweepwatch listen --from udp://ADDR:PORT | dds[:DOMAIN]: the robot-side reference adapter. Prints every verdict
// with its speed scale, and reports stop by itself when two heartbeat periods pass without one
// (the watchdog or the network is gone: a robot must not run on the last verdict it heard).
// README "Live cell" maps it to a UR controller and a ROS 2 driver.

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "dds_options.hpp"
#include "stop_signal.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "verdict_input.hpp"

namespace sweepwatch::app {
namespace {

struct ListenArgs {
  std::string from;
  double heartbeat_s = 1.0 / 27.0;
  DdsNetworkArgs dds;
};

void print_verdict(const VerdictMessage& m) {
  std::cout << "verdict seq=" << m.sequence << " t=" << format_fixed(m.time_s, 3) << " " << to_string(m.verdict)
            << " speed_scale=" << format_fixed(m.speed_scale, 3) << " reason=\"" << to_string(m.reason) << "\"";
  if (m.link > 0)
    std::cout << " time_to_contact=" << format_fixed(m.time_to_contact_s, 3) << " body_part=" << m.body_part << " link=" << m.link;
  std::cout << std::endl;
}

int listen(const ListenArgs& a) {
  install_stop_signal_handlers();  // first: a signal while the input opens (DDS discovery) is a clean shutdown too
  LiveEndpoint from;
  const std::unique_ptr<VerdictInput> input = open_verdict_input(a.from, "--from", a.dds, from);
  std::cerr << "listening on " << to_string(from) << ", heartbeat " << format_fixed(1e3 * a.heartbeat_s, 1) << " ms" << std::endl;
  const double limit = 2.0 * a.heartbeat_s;  // two missed heartbeats
  double last_heard = shared_clock_now_s();  // silent from the start counts as missed too
  bool silent = false;
  bool have_sequence = false;
  std::uint64_t last_sequence = 0;
  std::uint64_t verdicts = 0, dropped = 0, losses = 0;
  while (!stop_requested()) {
    const double now = shared_clock_now_s();
    if (!silent && now - last_heard > limit) {
      silent = true;
      ++losses;
      std::cout << "stop speed_scale=0.000 reason=\"no verdict for " << format_fixed(1e3 * (now - last_heard), 1)
                << " ms (two heartbeats missed)\"" << std::endl;
    }
    const double wait = silent ? 0.1 : last_heard + limit - now;
    VerdictMessage m;
    DatagramRejection reason = DatagramRejection::BadJson;
    const InputPoll got = input->poll(wait < 0.0 ? 0.0 : wait, m, reason);
    if (got == InputPoll::Idle) continue;
    // A verdict older than the last one heard (reordered on the way) must not undo a newer stop.
    if (got == InputPoll::Rejected || (have_sequence && m.sequence < last_sequence)) {
      ++dropped;
      continue;
    }
    have_sequence = true;
    last_sequence = m.sequence;
    last_heard = shared_clock_now_s();
    silent = false;
    ++verdicts;
    print_verdict(m);
  }
  std::cout << "listened: " << verdicts << " verdicts, " << dropped << " dropped, " << losses << " heartbeat losses" << std::endl;
  return 0;
}

}  // namespace

Command add_listen_command(CLI::App& program) {
  auto a = std::make_shared<ListenArgs>();
  CLI::App* cmd = program.add_subcommand("listen", "robot-side reference adapter: print verdicts and speed scales, stop when heartbeats stop");
  cmd->add_option("--from", a->from, "where to receive verdicts: udp://ADDR:PORT, dds or dds:DOMAIN")->required();
  cmd->add_option("--heartbeat", a->heartbeat_s, "the cell's heartbeat period, s (its fastest camera's period); two missed mean stop")
      ->check(CLI::Range(0.001, 10.0))
      ->capture_default_str();
  a->dds.add_to(*cmd);
  return {cmd, [a] { return listen(*a); }};
}

}  // namespace sweepwatch::app
