// The live path's own cost: send-to-verdict latency over loopback UDP — a skeleton datagram sent,
// decoded, run through the monitor by a `watch` loop in its own thread, its verdict published and
// received — beside the monitor's own cycle on the same frames. The frames are the bundled
// task3-stays-in-the-way-collision scenario's (its cell: scenarios/cells/), each sent once the
// previous one's verdict is back, with the robot's planned joint state before it; alone, and beside
// a flood of malformed datagrams (10,000 per second).

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/live/cell_watch.hpp"
#include "sweepwatch/live/udp_transport.hpp"
#include "sweepwatch/net/joint_state_message.hpp"
#include "sweepwatch/net/skeleton_datagram.hpp"
#include "sweepwatch/net/verdict_datagram.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch::bench {
namespace {

// Malformed datagrams of the kinds the flood test sends (tests/live/live_loopback_test.cpp), in turn.
std::vector<std::string> malformed_datagrams() {
  const std::string nulls17 = "null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null";
  return {"{\"t\":1.0,\"joints\":[",
          "{\"t\":1.0,\"camera\":0,\"joints\":[" + nulls17 + "],\"seq\":5}",
          "{\"t\":1.0,\"camera\":0,\"joints\":[[NaN,0,0,1]," + nulls17 + "],\"seq\":5}",
          std::string(kMaxDatagramBytes + 100, ' '),
          "[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]",
          "{\"t\":1.0,\"seq\":1,\"positions\":[1,2,3],\"velocities\":[0,0,0,0,0,0]}"};
}

// Arg flood: 0 alone, 1 beside 10,000 malformed datagrams per second from a third thread.
void BM_LiveSendToVerdictUdp(benchmark::State& state) {
  const bool flood = state.range(0) != 0;
  static const Scenario scenario = load_scenario(std::string(SWEEPWATCH_SCENARIO_DIR) + "/task3-stays-in-the-way-collision.yaml");
  static Cell cell = load_cell(std::string(SWEEPWATCH_SCENARIO_DIR) + "/cells/task3-stays-in-the-way.cell.yaml");
  static const SweptVolume robot = sweep_cell_schedule(cell);
  Latency send_to_verdict, monitor_cycle, transport;
  std::size_t frames = 0;
  std::uint64_t rejected = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const UdpSocket receiver(UdpEndpoint{0x7F000001, 0});
    const UdpSocket sender(UdpEndpoint{0x7F000001, 0});
    UdpLiveInput input(UdpEndpoint{0x7F000001, 0});
    UdpVerdictOutput output({receiver.local()});
    CellWatch watch(cell, robot);  // the cell's clock: the first robot state is schedule time 0
    std::atomic<bool> stop{false};
    std::atomic<double> last_cycle_ms{0.0};
    // The `watch` command's loop (apps/command_watch.cpp), in a thread of its own.
    std::thread watcher([&] {
      InboundMessage m;
      while (!stop.load(std::memory_order_relaxed)) {
        const double now = shared_clock_now_s();
        if (!(now < watch.next_heartbeat_s())) {
          (void)output.publish(watch.heartbeat(now));
          continue;
        }
        double arrival = 0.0;
        DatagramRejection reason{};
        const InputPoll got = input.poll(std::min(0.01, watch.next_heartbeat_s() - now), m, arrival, reason);
        if (got == InputPoll::Rejected) watch.on_rejected(reason);
        if (got != InputPoll::Message) continue;
        if (const MonitorEvent* e = watch.on_message(m, arrival)) {
          last_cycle_ms.store(e->timing.total_ms);
          (void)output.publish(*e);
        }
      }
    });
    std::thread flooder;
    if (flood)
      flooder = std::thread([&] {
        const UdpSocket from(UdpEndpoint{0x7F000001, 0});
        const std::vector<std::string> bad = malformed_datagrams();
        const auto start = std::chrono::steady_clock::now();
        for (std::uint64_t i = 0; i < 600000 && !stop.load(std::memory_order_relaxed); ++i) {  // at most 60 s
          std::this_thread::sleep_until(start + std::chrono::microseconds(100 * i));
          (void)from.send_to(bad[i % bad.size()], input.local());
        }
      });
    state.ResumeTiming();
    std::array<char, kMaxDatagramBytes> buffer{};
    std::uint64_t seq = 0;
    const double epoch = shared_clock_now_s();  // sent faster than their real time, the frames are never late
    for (const SkeletonFrame& f : scenario.camera.frames) {
      const RobotState planned = planned_robot_state(scenario.schedule, f.timestamp);
      SkeletonFrame stamped = f;
      stamped.timestamp = epoch + f.timestamp;
      const std::string js = encode_joint_state_datagram({stamped.timestamp, planned.q, planned.qdot}, ++seq);
      const std::string frame = encode_skeleton_datagram(stamped, seq);
      (void)sender.send_to(js, input.local());
      const auto sent = std::chrono::steady_clock::now();
      (void)sender.send_to(frame, input.local());
      bool heard = false;  // the verdict of this frame (heartbeats in between are skipped), within 5 s
      while (!heard && std::chrono::steady_clock::now() - sent < std::chrono::seconds(5) && receiver.wait_readable(0.1)) {
        std::size_t n = 0;
        UdpEndpoint from;
        VerdictMessage v;
        if (receiver.receive(buffer, n, from) == ReceiveStatus::Datagram &&
            !decode_verdict_datagram(std::string_view(buffer.data(), n), v).has_value() && std::abs(v.time_s - f.timestamp) < 1e-5)
          heard = true;
      }
      if (!heard) {
        state.SkipWithError("no verdict within 5 s");
        break;
      }
      const double total_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sent).count();
      const double cycle_us = 1e3 * last_cycle_ms.load();
      send_to_verdict.add(total_us);
      monitor_cycle.add(cycle_us);
      transport.add(total_us - cycle_us);  // what the live path adds to the monitor's own cycle
      ++frames;
    }
    state.PauseTiming();
    stop = true;
    watcher.join();
    if (flooder.joinable()) flooder.join();
    rejected += watch.counts().rejected.total();
    state.ResumeTiming();
  }
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["dropped"] = static_cast<double>(rejected);
  send_to_verdict.publish(state);
  monitor_cycle.publish(state, "monitor_");
  transport.publish(state, "transport_");
}
BENCHMARK(BM_LiveSendToVerdictUdp)->ArgName("flood")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace sweepwatch::bench
