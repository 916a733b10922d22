// The monitor never waits on the viewer: Monitor::process and the feed's hand-over timed over a
// bundled scenario while the viewer serves nobody, browsers polling as the page does (frame every
// 100 ms, history every 400 ms), or connections that send half a request and stall.

#include <atomic>
#include <thread>

#include "bench_support.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/viewer/viewer_server.hpp"

// After Eigen: <resolv.h>, which cpp-httplib pulls in, defines a macro `_res` that Eigen uses as a name.
#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace sweepwatch::bench {
namespace {

// One load on the viewer while the monitor replays the scenario once.
struct ViewerLoad {
  const char* name;
  int polling;  // browsers polling as the page does; < 0: watched (one look at the start), nobody reads
  int stalled;  // connections that sent half a request and hold it
};

// The samples of one load over all rounds.
struct LoadResult {
  Latency process, hand_over;
  std::uint64_t snapshots = 0, skipped = 0, frames_served = 0;
};

void run_load(const ViewerLoad& load, const Scenario& scenario, const SweptVolume& robot, LoadResult& out) {
  viewer::LiveFeedOptions options;
  options.idle_after_s = 60.0;  // one look keeps it watched for the run
  viewer::LiveFeed feed(scenario, robot, options);
  const viewer::ViewerServer server(feed, {"127.0.0.1", 0});
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> frames_served{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < load.polling; ++c)
    clients.emplace_back([&] {
      httplib::Client client("127.0.0.1", server.port());
      std::uint64_t version = 0;
      for (int n = 0; !stop; ++n) {
        if (auto r = client.Get("/api/frame?after=" + std::to_string(version)); r && r->status == 200) {
          frames_served.fetch_add(1);
          version = static_cast<std::uint64_t>(std::atoll(r->body.substr(r->body.find("\"version\":") + 10).c_str()));
        }
        if (n % 4 == 0) client.Get("/api/history?from=0");
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  for (int c = 0; c < load.stalled; ++c)
    clients.emplace_back([&] {
      // A raw socket with half a request line, held until the end.
      const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in addr{};
      addr.sin_family = AF_INET;
      addr.sin_port = htons(static_cast<std::uint16_t>(server.port()));
      addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
        const char half[] = "GET /api/frame HTTP/1.1\r\nHost: 127.0.0.1\r\n";
        (void)::send(fd, half, sizeof half - 1, 0);
      }
      while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ::close(fd);
    });
  if (load.polling != 0) feed.mark_watched();
  Monitor monitor(scenario.monitor, robot);
  const auto wall0 = std::chrono::steady_clock::now();
  const double t0 = scenario.camera.frames.front().timestamp;
  for (const SkeletonFrame& f : scenario.camera.frames) {
    // At 4× the camera's pace: browsers see a live run, not a burst.
    std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(0.25 * (f.timestamp - t0)));
    out.process.start();
    const MonitorEvent& e = monitor.process(f);
    out.process.stop();
    out.hand_over.start();
    feed.publish(e, monitor, &f);
    out.hand_over.stop();
  }
  stop = true;
  for (std::thread& t : clients) t.join();
  const viewer::FeedStats stats = feed.stats();
  out.snapshots += stats.published;
  out.skipped += stats.skipped;
  out.frames_served += frames_served.load();
}

// The loads interleaved over three rounds, so that the VM's drift (up to ~1.6× within minutes,
// the same load measured twice) falls on all of them alike. Counters per load: `<load>_p50_us` …
// for Monitor::process, `<load>_handover_p50_us` … for the hand-over.
void BM_MonitorWithViewer(benchmark::State& state) {
  static const Scenario scenario = load_scenario(std::string(SWEEPWATCH_SCENARIO_DIR) + "/task2-hammering-in-front-collision.yaml");
  static const SweptVolume robot = sweep_schedule(scenario);
  constexpr ViewerLoad kLoads[] = {{"none", 0, 0}, {"watched", -1, 0}, {"polling1", 1, 0}, {"polling4", 4, 0}, {"stalled4", 0, 4}};
  std::vector<LoadResult> results(std::size(kLoads));
  for (auto _ : state)
    for (int round = 0; round < 3; ++round)
      for (std::size_t l = 0; l < std::size(kLoads); ++l) run_load(kLoads[l], scenario, robot, results[l]);
  for (std::size_t l = 0; l < std::size(kLoads); ++l) {
    const std::string name = kLoads[l].name;
    results[l].process.publish(state, name + "_");
    results[l].hand_over.publish(state, name + "_handover_");
    state.counters[name + "_snapshots"] = static_cast<double>(results[l].snapshots);
    state.counters[name + "_skipped"] = static_cast<double>(results[l].skipped);
    state.counters[name + "_frames_served"] = static_cast<double>(results[l].frames_served);
  }
}
BENCHMARK(BM_MonitorWithViewer)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace sweepwatch::bench
