// The live path's datagram work on one skeleton frame, as the sender and `watch` do it
// (BENCHMARKS.md, "Where the UDP path's time goes on one host"): writing its datagram with the
// sender's kept SkeletonDatagramWriter and with a writer made per call
// (encode_skeleton_datagram), and decoding it (decode_inbound_datagram). The frames are the
// bundled task3-stays-in-the-way-collision scenario's 150, stamped on the shared clock as
// BM_LiveSendToVerdict sends them; each iteration is one frame, in turn.

#include <algorithm>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "sweepwatch/live/live_transport.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/net/skeleton_datagram.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch::bench {
namespace {

const std::vector<SkeletonFrame>& stamped_frames() {
  static const std::vector<SkeletonFrame> frames = [] {
    const Scenario s = load_scenario(std::string(SWEEPWATCH_SCENARIO_DIR) + "/task3-stays-in-the-way-collision.yaml");
    std::vector<SkeletonFrame> out = s.camera.frames;
    const double epoch = shared_clock_now_s();
    for (SkeletonFrame& f : out) f.timestamp += epoch;
    return out;
  }();
  return frames;
}

void BM_SkeletonDatagramWrite(benchmark::State& state) {
  const std::vector<SkeletonFrame>& frames = stamped_frames();
  SkeletonDatagramWriter writer;
  std::size_t i = 0;
  std::uint64_t seq = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(writer.write(frames[i], ++seq).size());
    i = i + 1 == frames.size() ? 0 : i + 1;
  }
}
BENCHMARK(BM_SkeletonDatagramWrite)->Unit(benchmark::kMicrosecond);

void BM_SkeletonDatagramEncodePerCall(benchmark::State& state) {
  const std::vector<SkeletonFrame>& frames = stamped_frames();
  std::size_t i = 0;
  std::uint64_t seq = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(encode_skeleton_datagram(frames[i], ++seq).size());
    i = i + 1 == frames.size() ? 0 : i + 1;
  }
}
BENCHMARK(BM_SkeletonDatagramEncodePerCall)->Unit(benchmark::kMicrosecond);

void BM_DecodeInboundDatagram(benchmark::State& state) {
  std::vector<std::string> datagrams;
  std::uint64_t seq = 0;
  for (const SkeletonFrame& f : stamped_frames()) datagrams.push_back(encode_skeleton_datagram(f, ++seq));
  InboundMessage message;
  std::size_t i = 0;
  for (auto _ : state) {
    if (decode_inbound_datagram(datagrams[i], message)) {
      state.SkipWithError("a datagram of the scenario was refused");
      break;
    }
    benchmark::DoNotOptimize(message.frame.timestamp);
    i = i + 1 == datagrams.size() ? 0 : i + 1;
  }
  std::vector<std::size_t> sizes;
  for (const std::string& d : datagrams) sizes.push_back(d.size());
  std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
  state.counters["median_bytes"] = static_cast<double>(sizes[sizes.size() / 2]);
}
BENCHMARK(BM_DecodeInboundDatagram)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sweepwatch::bench
