// The live path's own cost: send-to-verdict latency over loopback UDP and over DDS — a skeleton
// frame sent, decoded, run through the monitor by a `watch` loop in its own thread, its verdict
// published and received — beside the monitor's own cycle on the same frames. The frames are the bundled
// task3-stays-in-the-way-collision scenario's (its cell: scenarios/cells/), each sent once the
// previous one's verdict is back, with the robot's planned joint state before it; alone, and beside
// a flood of malformed datagrams (10,000 per second).

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "sweepwatch/dds/dds_transport.hpp"
#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/live/cell_watch.hpp"
#include "sweepwatch/live/udp_transport.hpp"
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

// One transport's four ends: the monitor's input and verdict output, the sender's and the
// robot's ends (opened before the timing).
struct LiveLink {
  std::unique_ptr<LiveInput> input;
  std::unique_ptr<VerdictOutput> output;
  std::unique_ptr<LiveSender> sender;
  std::unique_ptr<VerdictInput> verdicts;
  UdpEndpoint flood_target{};  ///< UDP: where the flood goes
};

LiveLink udp_link() {
  LiveLink link;
  auto input = std::make_unique<UdpLiveInput>(UdpEndpoint{0x7F000001, 0});
  auto verdicts = std::make_unique<UdpVerdictInput>(UdpEndpoint{0x7F000001, 0});
  link.flood_target = input->local();
  link.sender = std::make_unique<UdpLiveSender>(input->local());
  link.output = std::make_unique<UdpVerdictOutput>(std::vector<UdpEndpoint>{verdicts->local()});
  link.input = std::move(input);
  link.verdicts = std::move(verdicts);
  return link;
}

constexpr std::uint32_t kBenchDdsDomain = 160;  // a domain of its own: no test meets it

LiveLink dds_link() {
  LiveLink link;
  link.input = std::make_unique<DdsLiveInput>(kBenchDdsDomain, DdsNetwork{});
  link.output = std::make_unique<DdsVerdictOutput>(kBenchDdsDomain, DdsNetwork{});
  link.sender = std::make_unique<DdsLiveSender>(kBenchDdsDomain, DdsNetwork{});
  link.verdicts = std::make_unique<DdsVerdictInput>(kBenchDdsDomain, DdsNetwork{});
  return link;
}

// The scenario's frames through `link` to a `watch` loop in a thread of its own, each sent once
// the previous one's verdict is back; `flood`: beside 10,000 malformed datagrams per second to
// the link's UDP input.
void send_to_verdict(benchmark::State& state, LiveLink& link, bool flood) {
  static const Scenario scenario = load_scenario(std::string(SWEEPWATCH_SCENARIO_DIR) + "/task3-stays-in-the-way-collision.yaml");
  static const Cell cell = load_cell(std::string(SWEEPWATCH_SCENARIO_DIR) + "/cells/task3-stays-in-the-way.cell.yaml");
  static const SweptVolume robot = sweep_cell_schedule(cell);
  Latency send_to_verdict, monitor_cycle, transport;
  std::size_t frames = 0;
  std::uint64_t rejected = 0;
  for (auto _ : state) {
    state.PauseTiming();
    CellWatch watch(cell, robot);  // the cell's clock: the first robot state is schedule time 0
    std::atomic<bool> stop{false};
    std::atomic<double> last_cycle_ms{0.0};
    // The `watch` command's loop (apps/command_watch.cpp), in a thread of its own.
    std::thread watcher([&] {
      InboundMessage m;
      while (!stop.load(std::memory_order_relaxed)) {
        const double now = shared_clock_now_s();
        if (!(now < watch.next_heartbeat_s())) {
          (void)link.output->publish(watch.heartbeat(now));
          continue;
        }
        double arrival = 0.0;
        DatagramRejection reason{};
        const InputPoll got = link.input->poll(std::min(0.01, watch.next_heartbeat_s() - now), m, arrival, reason);
        if (got == InputPoll::Rejected) watch.on_rejected(reason);
        if (got != InputPoll::Message) continue;
        if (const MonitorEvent* e = watch.on_message(m, arrival)) {
          last_cycle_ms.store(e->timing.total_ms);
          (void)link.output->publish(*e);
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
          (void)from.send_to(bad[i % bad.size()], link.flood_target);
        }
      });
    // Both ways open before the clock runs: the monitor's readers found (DDS discovery) and its
    // first heartbeat heard, within 10 s each.
    VerdictMessage v;
    DatagramRejection reason{};
    bool open_both_ways = link.sender->wait_for_receiver(10.0);
    for (int i = 0; open_both_ways && i < 100 && link.verdicts->poll(0.1, v, reason) != InputPoll::Message; ++i) open_both_ways = i < 99;
    for (int i = 0; i < 1000 && link.verdicts->poll(0.0, v, reason) != InputPoll::Idle; ++i) {
    }  // what an earlier run left queued
    if (!open_both_ways) {
      stop = true;
      watcher.join();
      if (flooder.joinable()) flooder.join();
      state.SkipWithError("the link did not open within 10 s");
      break;
    }
    state.ResumeTiming();
    std::uint64_t seq = 0;
    const double epoch = shared_clock_now_s();  // sent faster than their real time, the frames are never late
    for (const SkeletonFrame& f : scenario.camera.frames) {
      const RobotState planned = planned_robot_state(scenario.schedule, f.timestamp);
      SkeletonFrame stamped = f;
      stamped.timestamp = epoch + f.timestamp;
      (void)link.sender->send(JointStateMessage{stamped.timestamp, planned.q, planned.qdot}, ++seq);
      const auto sent = std::chrono::steady_clock::now();  // from the call that sends the frame (it encodes it)
      (void)link.sender->send(stamped, seq);
      bool heard = false;  // the verdict of this frame (heartbeats in between are skipped), within 5 s
      while (!heard && std::chrono::steady_clock::now() - sent < std::chrono::seconds(5)) {
        const InputPoll got = link.verdicts->poll(0.1, v, reason);
        heard = got == InputPoll::Message && std::abs(v.time_s - f.timestamp) < 1e-5;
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

// Each iteration plays the scenario's 150 frames once, through a `watch` loop of its own; the
// percentiles are over a repetition's kPlays plays (2,700 frames: the p99 is the 27th-worst; at
// 900 frames a repetition its 9th-worst swung by up to a third between repetitions of one quiet
// sitting, at 300 the 3rd-worst by several times: BENCHMARKS.md, issue 14).
constexpr int kPlays = 18;

// Arg flood: 0 alone, 1 beside 10,000 malformed datagrams per second from a third thread.
void BM_LiveSendToVerdictUdp(benchmark::State& state) {
  LiveLink link = udp_link();
  send_to_verdict(state, link, state.range(0) != 0);
}
BENCHMARK(BM_LiveSendToVerdictUdp)->ArgName("flood")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(kPlays);

// The same over Fast DDS on loopback (SkeletonFrame, JointState and Verdict topics, ROS 2 QoS).
// One link for the process: Fast DDS numbers a process's participants on, and discovery on
// loopback reaches the first kDdsParticipantsPerHost of them (dds/dds_participant.hpp).
void BM_LiveSendToVerdictDds(benchmark::State& state) {
  static LiveLink link = dds_link();
  send_to_verdict(state, link, false);
}
BENCHMARK(BM_LiveSendToVerdictDds)->Unit(benchmark::kMillisecond)->Iterations(kPlays);

}  // namespace
}  // namespace sweepwatch::bench
