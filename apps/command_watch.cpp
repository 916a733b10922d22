// sweepwatch watch CELL: guards a live cell — skeleton frames and joint states in over UDP or DDS,
// a verdict out for every frame and at least every camera period (the heartbeat), until SIGINT or
// SIGTERM; then a last verdict, stop, is published, the events are flushed, the sockets closed
// and a summary printed (exit 0).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "command.hpp"
#include "live_view.hpp"
#include "stop_signal.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/live/cell_watch.hpp"
#include "sweepwatch/dds/dds_transport.hpp"
#include "sweepwatch/live/udp_transport.hpp"
#include "sweepwatch/robot/tolerance_reach.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "viewer_options.hpp"

namespace sweepwatch::app {
namespace {

constexpr int kMaxDrainedAtStop = 10000;
constexpr double kFinalStopDelivery_s = 1.0;  // bounded: a receiver that is gone cannot hold the shutdown

struct WatchArgs {
  std::string cell;
  std::string events;  // JSON Lines, every published verdict
  std::string input;   // overrides the cell's input
  std::vector<std::string> outputs;  // override the cell's outputs
  std::string robot_sweep;
  CellViewerArgs viewer;  // the cell's viewer, overridden on the command line
};

LiveEndpoint endpoint_option(const std::string& text, const char* option) {
  LiveEndpoint e;
  std::string problem;
  if (!parse_live_endpoint(text, e, problem)) throw InputError(text, 0, option, problem);
  return e;
}

struct Transport {
  std::unique_ptr<LiveInput> input;
  std::vector<std::unique_ptr<VerdictOutput>> outputs;
  const UdpLiveInput* udp_input = nullptr;  ///< for the kernel's drop count
};

Transport open_transport(const Cell& cell) {
  Transport t;
  if (cell.input.transport == LiveTransport::Dds) {
    t.input = std::make_unique<DdsLiveInput>(cell.input.dds_domain, cell.dds, cell.allowed_senders);
  } else {
    auto udp = std::make_unique<UdpLiveInput>(cell.input.udp, cell.allowed_senders);
    t.udp_input = udp.get();
    t.input = std::move(udp);
  }
  std::vector<UdpEndpoint> udp_outputs;
  for (const LiveEndpoint& o : cell.outputs)
    if (o.transport == LiveTransport::Udp) udp_outputs.push_back(o.udp);
  // One DDS output on the cell's one domain (the verdict, stop and speed scale topics).
  const std::optional<std::uint32_t> domain = cell.dds_domain();
  if (domain && std::any_of(cell.outputs.begin(), cell.outputs.end(), [](const LiveEndpoint& o) { return o.transport == LiveTransport::Dds; }))
    t.outputs.push_back(std::make_unique<DdsVerdictOutput>(*domain, cell.dds));
  if (!udp_outputs.empty()) t.outputs.push_back(std::make_unique<UdpVerdictOutput>(std::move(udp_outputs)));
  return t;
}

std::string offset_text(const ClockOffsetMeter& m) {
  if (m.count() == 0) return "no samples";
  return "min " + format_fixed(1e3 * m.min(), 3) + " ms, mean " + format_fixed(1e3 * m.mean(), 3) + " ms, max " +
         format_fixed(1e3 * m.max(), 3) + " ms over " + std::to_string(m.count());
}

void print_summary(std::ostream& out, const Cell& cell, const CellWatch& w, std::uint32_t kernel_drops) {
  const CellWatchCounts& c = w.counts();
  out << cell.name << ": " << c.frames << " frames, " << c.robot_states << " robot states, " << c.heartbeats << " heartbeats, "
      << c.rejected.total() << " dropped\n";
  for (int r = 0; r < kDatagramRejectionCount; ++r) {
    const auto reason = static_cast<DatagramRejection>(r);
    if (c.rejected[reason] > 0) out << "  dropped, " << to_string(reason) << ": " << c.rejected[reason] << "\n";
  }
  out << "  robot states off schedule: " << c.robot_states_off_schedule << "\n";
  out << "  lost in the kernel (receive buffer full): " << kernel_drops << "\n";
  out << "  sequence numbers skipped (lost on the way or in DDS's history): " << w.frames_skipped() << " frames, "
      << w.robot_states_skipped() << " robot states\n";
  const bool fusing = w.monitor().estimator() != nullptr;
  const bool several = w.people().max_people() > 1;
  if (several) {
    const CellEvent& cycle = w.people().last_event();
    out << "  people: " << cycle.people << " expected at the end (at most " << w.people().max_people() << "), " << cycle.overflow
        << " skeletons beyond them (too many people), " << cycle.unassociable << " without a neck or hips to associate\n";
  }
  for (std::size_t i = 0; i < cell.cameras.size(); ++i) {
    const std::uint32_t id = cell.cameras[i].id;
    const CellCameraCounts& k = w.camera_counts()[i];
    out << "  camera " << id << ": " << k.frames << " frames, " << k.accepted << " accepted, " << k.filtered << " refused by the filter, "
        << k.too_old << " too old for the monitor, " << k.rejected[DatagramRejection::Late] << " late";
    for (int r = 0; r < kDatagramRejectionCount; ++r) {
      const auto reason = static_cast<DatagramRejection>(r);
      if (reason != DatagramRejection::Late && k.rejected[reason] > 0) out << ", " << k.rejected[reason] << " " << to_string(reason);
    }
    if (several) out << ", " << k.unassociated << " given to nobody";
    if (fusing) {
      const FusedJoints joints = w.fused_joints(id);
      out << "; joints " << joints.fused << " fused, " << joints.gated << " gated";
    }
    out << "\n";
    out << "  clock offset (arrival - stamp), camera " << id << ": " << offset_text(w.camera_offsets()[i]) << "\n";
  }
  out << "  clock offset (arrival - stamp), robot: " << offset_text(w.robot_offset()) << "\n";
}

int watch(const WatchArgs& a) {
  // First: a signal during the start-up (the robot sweep takes seconds) is the same clean shutdown
  // after it, not the default action's death half way through writing the sweep cache.
  install_stop_signal_handlers();
  Cell cell = load_cell(a.cell);
  if (!a.input.empty()) cell.input = endpoint_option(a.input, "--input");
  if (!a.outputs.empty()) {
    cell.outputs.clear();
    for (const std::string& o : a.outputs) cell.outputs.push_back(endpoint_option(o, "--output"));
  }
  if (const std::optional<std::uint32_t> domain = cell.dds_domain())
    for (const LiveEndpoint& o : cell.outputs)
      if (o.transport == LiveTransport::Dds && o.dds_domain != *domain)
        throw InputError(to_string(o), 0, "--output", "a cell uses one DDS domain (dds:" + std::to_string(*domain) + " already)");
  // The live sweep is the plan's: only the margin covers a robot accepted up to the tolerance off it.
  if (const double moved = tolerance_displacement_bound_m(cell.robot, cell.schedule, cell.robot_place.tolerance_rad);
      !(moved < cell.robot_margin_m))
    throw InputError(cell.file.string(), cell.tolerance_line, "robot_place.tolerance",
                     format_fixed(cell.robot_place.tolerance_rad, 3) + " rad may move the robot's links up to " + format_fixed(moved, 3) +
                         " m off its plan (a proven bound over the schedule), not less than robot.margin " +
                         format_fixed(cell.robot_margin_m, 3) + " m, which alone covers it: set a smaller tolerance or a larger margin");
  std::ofstream events;
  if (!a.events.empty()) {
    events.open(a.events);
    if (!events) throw InputError(a.events, 0, "--events", "cannot open for writing");
  }
  const SweptVolume robot = sweep_cell_schedule(cell, a.robot_sweep);
  spdlog::info("cell {}: robot sweep {} voxels, {} cameras", cell.name, robot.voxel_count(), cell.cameras.size());
  CellWatch w(cell, robot);
  // The live viewer (the cell's `viewer:`, or --viewer), fed every published verdict as run's is.
  const Scenario scene = cell_as_scenario(cell);
  std::optional<LiveView> view;
  if (const std::optional<ViewerArgs> v = cell_viewer(a.viewer, cell.viewer))
    view.emplace(std::make_unique<viewer::LiveFeed>(scene, robot), *v);
  Transport transport = open_transport(cell);
  std::cerr << "watching " << (transport.udp_input ? to_string(transport.udp_input->local()) : to_string(cell.input)) << ", verdicts to";
  for (const LiveEndpoint& o : cell.outputs) std::cerr << " " << to_string(o);
  std::cerr << std::endl;

  // Every verdict published is the cell's; the events file holds what `run` writes for each cycle
  // (with several people every person's event and the cell's line), and watch's own stops.
  // watch's own stop with several people: a cell line, nobody's.
  const auto own_cell_line = [&](const MonitorEvent& e) {
    CellEvent c = w.cell_event();
    c.time = e.time;
    c.sequence = e.sequence;
    c.has_frame = false;
    c.verdict = e.verdict;
    c.reason = e.reason;
    c.speed_scale = e.speed_scale;
    c.person = Association::kNone;
    return c;
  };
  const auto record = [&](const MonitorEvent& e) {
    if (!events.is_open()) return;
    if (w.from_the_monitor(e)) {
      write_cycle_events(events, w.people(), w.cell_event());
    } else if (w.people().max_people() == 1) {
      events << format_event(e) << '\n';
    } else {
      events << format_cell_event(own_cell_line(e)) << '\n';
    }
  };
  // The viewer gets what `run` gives it: each person's event of the cycle (with the skeleton that
  // person was given, on a frame), then the cell's verdict.
  const auto show = [&](const MonitorEvent& e) {
    const PeopleMonitor& people = w.people();
    if (people.max_people() == 1) {
      view->publish(0, e, w.monitor(), e.has_frame ? &w.last_frame() : nullptr);
      return;
    }
    if (!w.from_the_monitor(e)) {
      view->publish_cell(own_cell_line(e), people);
      return;
    }
    if (people.last_event().has_frame) {
      const std::span<const SkeletonFrame> frames = w.judged_frames();
      const std::span<const Association> associated = people.associations();
      for (std::size_t i = 0; i < frames.size() && i < associated.size(); ++i) {
        if (associated[i].person == Association::kNone) continue;
        const auto p = static_cast<std::size_t>(associated[i].person);
        view->publish(p, people.person(p).last_event(), people.person(p), &frames[i]);
      }
    } else {
      for (std::size_t p = 0; p < people.max_people(); ++p)
        if (people.expected(p)) view->publish(p, people.person(p).last_event(), people.person(p), nullptr);
    }
    view->publish_cell(w.cell_event(), people);
  };
  const auto publish = [&](const MonitorEvent& e) {
    for (const auto& output : transport.outputs) (void)output->publish(e);  // a lost verdict is repeated by the next heartbeat
    record(e);
    if (view) show(e);
  };
  InboundMessage message;
  // One message (or none within `timeout_s`) through the watch; false when none came.
  const auto receive = [&](double timeout_s) {
    double arrival = 0.0;
    DatagramRejection reason = DatagramRejection::BadJson;
    switch (transport.input->poll(timeout_s, message, arrival, reason)) {
      case InputPoll::Message:
        if (const MonitorEvent* e = w.on_message(message, arrival)) publish(*e);
        return true;
      case InputPoll::Rejected: w.on_rejected(reason); return true;
      case InputPoll::Idle: return false;
    }
    return false;
  };
  while (!stop_requested()) {
    const double now = shared_clock_now_s();
    // A camera frame gathered (several people) is judged when complete or its time is up (the
    // heartbeat waits for it).
    if (!(now < w.gathered_due_s())) {
      if (const MonitorEvent* e = w.judge_gathered(now)) publish(*e);
      continue;
    }
    const double due = w.next_heartbeat_s();
    if (!(now < due)) {
      publish(w.heartbeat(now));
      continue;
    }
    (void)receive(std::min(due, w.gathered_due_s()) - now);  // idle or not, the loop goes on to what is due next
  }
  // What had arrived when the stop came is judged and published too (bounded: a flood cannot
  // hold the shutdown).
  for (int drained = 0; drained < kMaxDrainedAtStop && receive(0.0); ++drained) {
  }
  if (const MonitorEvent* e = w.judge_gathered(shared_clock_now_s())) publish(*e);
  // The last word is an explicit stop: a receiver must not be left to infer it from the silence.
  publish(w.final_stop(shared_clock_now_s()));
  if (view) view->flush();
  for (const auto& output : transport.outputs)
    if (!output->wait_until_delivered(kFinalStopDelivery_s)) spdlog::warn("watch: the last stop was not acknowledged by every receiver");
  events.flush();
  print_summary(std::cout, cell, w, transport.udp_input ? transport.udp_input->kernel_drops() : 0);
  std::cout.flush();
  return 0;
}

}  // namespace

Command add_watch_command(CLI::App& program) {
  auto a = std::make_shared<WatchArgs>();
  CLI::App* cmd = program.add_subcommand("watch", "guard a live cell: skeletons and joint states in over UDP or DDS, verdicts out, until SIGINT/SIGTERM");
  cmd->add_option("CELL", a->cell, "cell file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--events", a->events, "write every published verdict as JSON Lines to this file");
  cmd->add_option("--input", a->input, "listen here instead of the cell's input (udp://ADDR:PORT, dds or dds:DOMAIN)");
  cmd->add_option("--output", a->outputs, "send verdicts here instead of the cell's outputs (udp://ADDR:PORT, dds or dds:DOMAIN; repeatable)");
  cmd->add_option("--robot-sweep", a->robot_sweep, "robot sweep cache: loaded when it matches the cell, written when absent, refused otherwise");
  add_cell_viewer_options(*cmd, a->viewer);
  return {cmd, [a] { return watch(*a); }};
}

}  // namespace sweepwatch::app
