// The monitor never waits on the viewer: Monitor::process and the feed's hand-over timed over a
// bundled scenario while the viewer serves nobody, browsers polling as the page does (frame every
// 100 ms, history every 400 ms), or connections that send half a request and stall.

#include <atomic>
#include <thread>

#include "bench_support.hpp"
#include "sweepwatch/monitor/replay.hpp"
#include "sweepwatch/viewer/viewer_server.hpp"

// After Eigen: <resolv.h>, which cpp-httplib pulls in, defines a macro `_res` that Eigen uses as a name.
#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace sweepwatch::bench {
namespace {

void BM_MonitorWithViewer(benchmark::State& state) {
  // polling < 0: watched (one look at the start) but nobody reads: the capture's own cost.
  const auto polling = static_cast<int>(state.range(0));
  const auto stalled = static_cast<int>(state.range(1));
  static const Scenario scenario = load_scenario(std::string(SWEEPWATCH_SCENARIO_DIR) + "/task2-hammering-in-front-collision.yaml");
  static const SweptVolume robot = sweep_schedule(scenario);
  viewer::LiveFeedOptions options;
  options.idle_after_s = 60.0;  // one look keeps it watched for the run
  viewer::LiveFeed feed(scenario, robot, options);
  const viewer::ViewerServer server(feed, {"127.0.0.1", 0});
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> frames_served{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < polling; ++c)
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
  for (int c = 0; c < stalled; ++c)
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
  if (polling != 0) {
    viewer::FrameSnapshot snap;
    feed.latest(0, snap);  // somebody looks from the start
  }
  Latency process, publish;
  for (auto _ : state) {
    Monitor monitor(scenario.monitor, robot);
    const auto wall0 = std::chrono::steady_clock::now();
    const double t0 = scenario.camera.frames.front().timestamp;
    for (const SkeletonFrame& f : scenario.camera.frames) {
      // At the camera's pace: browsers see a live run, not a burst.
      std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(0.25 * (f.timestamp - t0)));
      process.start();
      const MonitorEvent& e = monitor.process(f);
      process.stop();
      publish.start();
      feed.publish(e, monitor, &f);
      publish.stop();
    }
  }
  stop = true;
  for (std::thread& t : clients) t.join();
  process.publish(state);
  publish.publish(state, "publish_");
  const viewer::FeedStats stats = feed.stats();
  state.counters["snapshots"] = static_cast<double>(stats.published);
  state.counters["skipped"] = static_cast<double>(stats.skipped);
  state.counters["frames_served"] = static_cast<double>(frames_served.load());
  state.counters["requests"] = static_cast<double>(server.requests());
}
BENCHMARK(BM_MonitorWithViewer)
    ->ArgNames({"polling", "stalled"})
    ->Args({0, 0})
    ->Args({-1, 0})
    ->Args({1, 0})
    ->Args({4, 0})
    ->Args({0, 4})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace sweepwatch::bench
