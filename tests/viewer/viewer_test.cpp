// The viewer's data path: coarsening sweeps for display (against brute force), the live feed's
// hand-over (versions, history ring), the JSON the page reads, and the self-contained report.

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/viewer/live_feed.hpp"
#include "sweepwatch/viewer/run_report.hpp"
#include "sweepwatch/viewer/scene_json.hpp"
#include "sweepwatch/viewer/viewer_server.hpp"
#include "swept_fixtures.hpp"
#include "test_support.hpp"

// After Eigen: <resolv.h>, which cpp-httplib pulls in, defines a macro `_res` that Eigen uses as a name.
#include <httplib.h>
#include "sequenced_draws.hpp"

namespace sweepwatch::viewer {
namespace {

std::filesystem::path scenario_file(const std::string& name) {
  return std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / (name + ".yaml");
}

int floor_div(int a, int b) { return static_cast<int>(std::floor(static_cast<double>(a) / b)); }

ViewerOptions loopback(int port = 0) { return {.host = "127.0.0.1", .port = port}; }

using TestClock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// A raw TCP connection to the viewer on 127.0.0.1 from the loopback address `source`: another
// address of 127.0.0.0/8 stands for another client of the per-client bound.
class RawClient {
 public:
  RawClient(int port, const char* source) : fd_(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0)) {
    sockaddr_in from{};
    from.sin_family = AF_INET;
    if (fd_ < 0 || ::inet_pton(AF_INET, source, &from.sin_addr) != 1 || ::bind(fd_, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0) return;
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&to), sizeof to) == 0;
  }
  ~RawClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  [[nodiscard]] bool connected() const { return connected_; }
  void send(std::string_view bytes) const { (void)::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL); }
  /// Reads what the server sends for at most `timeout`; true once the server has ended the
  /// connection (recv 0, or an error: then errno_at_close() says which).
  bool closed_within(std::chrono::milliseconds timeout) {
    const auto until = TestClock::now() + timeout;
    for (int i = 0; i < 100000 && !closed_; ++i) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - TestClock::now()).count();
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(std::max<long long>(0, left))) <= 0) return false;
      char buf[4096];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        received_.append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
        errno_at_close_ = n == 0 ? 0 : errno;
        closed_ = true;
        closed_at_ = TestClock::now();
      }
    }
    return closed_;
  }
  [[nodiscard]] bool closed() const { return closed_; }
  [[nodiscard]] int errno_at_close() const { return errno_at_close_; }
  [[nodiscard]] TestClock::time_point closed_at() const { return closed_at_; }
  [[nodiscard]] const std::string& received() const { return received_; }

 private:
  int fd_;
  bool connected_ = false;
  bool closed_ = false;
  int errno_at_close_ = 0;
  TestClock::time_point closed_at_{};
  std::string received_;
};

double seconds_between(TestClock::time_point a, TestClock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// Waits (at most 5 s) until `done(server.connections())`.
template <class Pred>
bool wait_for_stats(const ViewerServer& server, Pred done) {
  for (int i = 0; i < 500; ++i) {
    if (done(server.connections())) return true;
    std::this_thread::sleep_for(10ms);
  }
  return done(server.connections());
}

TEST(Decimator, EmptyVolumeGivesNoCells) {
  const SweptVolume empty(0.01);
  Decimator d(100);
  DisplayCloud out;
  d.decimate(empty, 3, 0.0, out);
  EXPECT_TRUE(out.cells.empty());
  EXPECT_FALSE(out.truncated);
  EXPECT_EQ(out.source_voxels, 0U);
  EXPECT_DOUBLE_EQ(out.cell_m, 0.03);
}

TEST(Decimator, IdenticalIntervalsOfOneCellBecomeOneEntry) {
  SweptVolume v(0.01);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) v.add_interval(pack_voxel(i - 2, j, k), {1.0, 1.5, 7});  // cell (-1, 0, 0) at factor 2
  Decimator d(100);
  DisplayCloud out;
  d.decimate(v, 2, 0.0, out);
  ASSERT_EQ(out.cells.size(), 1U);
  EXPECT_EQ(out.cells[0].i, -1);
  EXPECT_EQ(out.cells[0].j, 0);
  EXPECT_FLOAT_EQ(out.cells[0].t_begin, 1.0F);
  EXPECT_FLOAT_EQ(out.cells[0].t_end, 1.5F);
}

TEST(Decimator, BudgetTruncatesAndSaysSo) {
  SweptVolume v(0.01);
  for (int i = 0; i < 50; ++i) v.add_interval(pack_voxel(10 * i, 0, 0), {0.0, 1.0, 0});
  Decimator d(10);
  DisplayCloud out;
  d.decimate(v, 1, 0.0, out);
  EXPECT_EQ(out.cells.size(), 10U);
  EXPECT_TRUE(out.truncated);
  EXPECT_EQ(out.source_voxels, 50U);
}

// Brute force: per cell, the union of its voxels' intervals must equal the union of its entries,
// sampled finely in time, and entries of one cell must not overlap.
TEST(Decimator, AgreesWithBruteForceOnRandomSweeps) {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> c(-12, 12);
  std::uniform_real_distribution<double> t(0.0, 4.0), len(0.05, 0.6);
  for (int factor : {1, 2, 3, 5}) {
    SweptVolume v(0.01);
    for (int n = 0; n < 600; ++n) {
      const double t0 = t(rng);
      const Eigen::Vector3i voxel = test::draw3(c, rng);
      v.add_interval(pack_voxel(voxel.x(), voxel.y(), voxel.z()), {t0, t0 + len(rng), 0});
    }
    Decimator d(100000);
    DisplayCloud out;
    d.decimate(v, factor, 0.0, out);
    ASSERT_FALSE(out.truncated);
    using Cell = std::array<int, 3>;
    std::map<Cell, std::vector<std::pair<double, double>>> want, got;
    v.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
      const Eigen::Vector3i p = unpack_voxel(k);
      const Cell cell{floor_div(p.x(), factor), floor_div(p.y(), factor), floor_div(p.z(), factor)};
      for (auto i = head; i != SweptVolume::kNone; i = v.node(i).next) want[cell].emplace_back(v.node(i).interval.t_begin, v.node(i).interval.t_end);
    });
    for (const DisplayCell& e : out.cells) got[{e.i, e.j, e.k}].emplace_back(e.t_begin, e.t_end);
    ASSERT_EQ(got.size(), want.size()) << "factor " << factor;
    for (const auto& [cell, intervals] : want) {
      const auto& entries = got.at(cell);
      for (std::size_t a = 0; a < entries.size(); ++a)
        for (std::size_t b = a + 1; b < entries.size(); ++b)
          EXPECT_TRUE(entries[a].second < entries[b].first || entries[b].second < entries[a].first) << "overlapping entries";
      for (double s = 0.0; s < 5.0; s += 0.01) {
        const auto inside = [s](const auto& list) {
          for (const auto& [b, e] : list)
            if (s >= b + 1e-5 && s <= e - 1e-5) return 1;
          for (const auto& [b, e] : list)
            if (s >= b - 1e-5 && s <= e + 1e-5) return 2;  // on a boundary: float rounding decides
          return 0;
        };
        const int w = inside(intervals), g = inside(entries);
        if (w != 2 && g != 2) {
          ASSERT_EQ(w, g) << "factor " << factor << " t " << s;
        }
      }
    }
  }
}

class LiveFeedTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { swept_ = std::make_unique<test::SweptScenario>(scenario_file("fig7-still-robot-touched")); }
  static void TearDownTestSuite() { swept_.reset(); }
  static inline std::unique_ptr<test::SweptScenario> swept_;
};

TEST_F(LiveFeedTest, HistoryKeepsTheNewestRowsInOrderAndSnapshotsFollowTheRateOnlyWhileWatched) {
  LiveFeedOptions o;
  o.history_capacity = 8;
  LiveFeed feed(swept_->scenario, swept_->robot, o);
  Monitor monitor(swept_->scenario.monitor, swept_->robot);
  FrameSnapshot snap;
  // Nobody has looked yet: a snapshot only where the verdict changes (from the initial stop).
  std::uint64_t changes = 0;
  Verdict last = Verdict::Stop;
  for (std::size_t i = 0; i < 5; ++i) {
    const MonitorEvent& e = monitor.process(swept_->scenario.camera.frames[i]);
    changes += e.verdict != last ? 1 : 0;
    last = e.verdict;
    feed.publish(e, monitor, &swept_->scenario.camera.frames[i]);
  }
  EXPECT_EQ(feed.stats().published, changes);
  EXPECT_LE(changes, 2U);
  feed.latest(0, snap);  // ... and now somebody looks
  for (std::size_t i = 5; i < 20; ++i) feed.publish(monitor.process(swept_->scenario.camera.frames[i]), monitor, &swept_->scenario.camera.frames[i]);
  const std::uint64_t v = feed.latest(0, snap);
  ASSERT_GT(v, 0U);
  EXPECT_GE(snap.sequence, 5U);  // built after somebody looked, at most every snapshot_period_s
  EXPECT_LE(snap.sequence, 19U);
  EXPECT_EQ(snap.frames, snap.sequence + 1);  // no ticks: every event is a frame
  EXPECT_EQ(feed.latest(v, snap), 0U);  // nothing newer
  std::vector<HistoryRecord> rows;
  feed.history(0, rows);
  ASSERT_EQ(rows.size(), 8U);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].sequence, 12U + i);
  feed.history(17, rows);
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_EQ(rows.front().sequence, 17U);
  const FeedStats stats = feed.stats();
  EXPECT_EQ(stats.skipped, 0U);
  EXPECT_GE(stats.published, 1U);
}

TEST_F(LiveFeedTest, JsonHoldsWhatThePageDraws) {
  LiveFeed feed(swept_->scenario, swept_->robot);
  FrameSnapshot snap;
  feed.latest(0, snap);  // watched from the start
  Monitor monitor(swept_->scenario.monitor, swept_->robot);
  bool saw_collision = false;
  for (const SkeletonFrame& f : swept_->scenario.camera.frames) {
    SkeletonFrame input = f;
    input.clear(Joint::LEar);  // a joint the camera did not deliver: null as sensed, repaired after
    const MonitorEvent& e = monitor.process(input);
    feed.publish(e, monitor, &input);
    if (e.reason != VerdictReason::CollisionPredicted) continue;
    const std::uint64_t v = feed.latest(0, snap);
    if (v == 0 || snap.reason != VerdictReason::CollisionPredicted) continue;
    const nlohmann::json j = nlohmann::json::parse(snapshot_json(snap, v, feed.scene().run_id));
    EXPECT_EQ(j["run"], feed.scene().run_id);
    ASSERT_EQ(j["joints"].size(), kJointCount);
    EXPECT_TRUE(j["joints"][index(Joint::LEar)]["sensed"].is_null());
    EXPECT_EQ(j["joints"][index(Joint::LEar)]["status"], "repaired");
    EXPECT_FALSE(j["joints"][index(Joint::Neck)]["sensed"].is_null());
    ASSERT_FALSE(j["collision"].is_null());
    EXPECT_EQ(j["collision"]["points"].size(), 3 * snap.collision_points.size());
    EXPECT_GT(snap.collision_points.size(), 0U);
    EXPECT_EQ(j["human_sweep"]["cells"].size(), 5 * snap.human_sweep.cells.size());
    EXPECT_EQ(j["robot"].size(), snap.robot.size());
    EXPECT_EQ(j["verdict"], to_string(snap.verdict));
    // The colliding points lie on the human sweep.
    SweptVolume full(monitor.settings().grid_spacing_m);
    ASSERT_EQ(monitor.full_human_sweep(full), SweepStatus::Ok);
    for (const Eigen::Vector3f& p : snap.collision_points) {
      VoxelKey k = 0;
      ASSERT_TRUE(voxel_of(p.cast<double>(), full.spacing(), k));
      EXPECT_NE(full.first(k), SweptVolume::kNone);
    }
    // The event carries no colliding voxel count (the monitor's sweep stops at the earliest
    // contact); the page's is the whole window's: the full sweep's, checked here.
    EXPECT_EQ(e.collision.colliding_voxels, 0U);
    CollisionChecker checker(monitor.settings().grid_spacing_m, monitor.settings().collision);
    CollisionResult whole;
    ASSERT_EQ(checker.check(full, swept_->robot, whole), CheckStatus::Ok);
    EXPECT_GT(whole.colliding_voxels, 0U);
    EXPECT_EQ(j["collision"]["voxels"], whole.colliding_voxels);
    saw_collision = true;
    break;
  }
  EXPECT_TRUE(saw_collision);
  const nlohmann::json scene = nlohmann::json::parse(scene_json(feed.scene()));
  EXPECT_EQ(scene["joints"].size(), kJointCount);
  EXPECT_EQ(scene["bones"].size(), kJointCount - 1);
  EXPECT_EQ(scene["robot_sweep"]["cells"].size(), 5 * feed.scene().robot_sweep.cells.size());
  EXPECT_GT(feed.scene().robot_sweep.cells.size(), 0U);
}

TEST_F(LiveFeedTest, ReportIsOneSelfContainedFile) {
  test::TempDir dir;
  RunRecorder recorder(swept_->scenario, swept_->robot);
  ReplayOptions o;
  o.on_event = [&](const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) { recorder.record(e, m, input); };
  replay(swept_->scenario, swept_->robot, o);
  EXPECT_GT(recorder.keyframes(), 10U);
  recorder.write(dir / "run.html");
  const std::string html = test::read_file(dir / "run.html");
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0U);
  EXPECT_EQ(html.find("<script src="), std::string::npos) << "the script must be inlined";
  std::size_t opened = 0, closed = 0;
  for (std::size_t at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1)) ++opened;
  for (std::size_t at = html.find("</script>"); at != std::string::npos; at = html.find("</script>", at + 1)) ++closed;
  EXPECT_EQ(opened, 2U);  // the data and the bundle; nothing inside them closes a script early
  EXPECT_EQ(closed, 2U);
  EXPECT_NE(html.find("window.SWEEPWATCH_REPORT = {\"scene\":"), std::string::npos);
  EXPECT_THROW(recorder.write(dir / "no-such-folder" / "run.html"), std::runtime_error);
}

TEST_F(LiveFeedTest, ServerRefusesAPortInUse) {
  LiveFeed feed(swept_->scenario, swept_->robot);
  const ViewerServer first(feed, loopback());
  ASSERT_GT(first.port(), 0);
  EXPECT_EQ(first.url(), "http://127.0.0.1:" + std::to_string(first.port()) + "/");
  EXPECT_THROW(ViewerServer(feed, loopback(first.port())), std::runtime_error);
  EXPECT_THROW(ViewerServer(feed, {.host = "203.0.113.1", .port = 0}), std::runtime_error);  // not an address of this machine
}

// A page that knew another run (the previous scenario of a demo) gets this run's frame whatever
// version it asks after; a page of this run gets nothing new until there is something new.
TEST_F(LiveFeedTest, FrameRouteTellsRunsApart) {
  LiveFeed feed(swept_->scenario, swept_->robot);
  FrameSnapshot snap;
  feed.latest(0, snap);  // watched
  Monitor monitor(swept_->scenario.monitor, swept_->robot);
  for (std::size_t i = 0; i < 10; ++i) feed.publish(monitor.process(swept_->scenario.camera.frames[i]), monitor, &swept_->scenario.camera.frames[i]);
  const ViewerServer server(feed, loopback());
  httplib::Client client("127.0.0.1", server.port());
  const std::string run = std::to_string(feed.scene().run_id);
  const auto first = client.Get("/api/frame?after=0&run=" + run);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200);
  const nlohmann::json j = nlohmann::json::parse(first->body);
  const std::string version = std::to_string(j["version"].get<std::uint64_t>());
  const auto same = client.Get("/api/frame?after=" + version + "&run=" + run);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->status, 204);
  const auto other = client.Get("/api/frame?after=" + version + "&run=12345");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 200);
  const auto bad = client.Get("/api/frame?after=1&run=-3");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(bad->body, "run: not an unsigned integer\n");
  const auto history = client.Get("/api/history?from=100000&run=12345");
  ASSERT_TRUE(history);
  EXPECT_EQ(nlohmann::json::parse(history->body)["seq"].size(), 10U);  // another run's "from" does not count
}

TEST(ViewerOptions, OutOfRangeNamesTheField) {
  const auto message = [](ViewerOptions o) {
    try {
      validate(o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(loopback()), "accepted");
  ViewerOptions o = loopback();
  o.read_timeout_s = 0.0;
  EXPECT_NE(message(o).find("read_timeout_s"), std::string::npos) << message(o);
  o = loopback();
  o.idle_timeout_s = 1e300;
  EXPECT_NE(message(o).find("idle_timeout_s"), std::string::npos) << message(o);
  o = loopback();
  o.write_timeout_s = std::nan("");
  EXPECT_NE(message(o).find("write_timeout_s"), std::string::npos) << message(o);
  o = loopback();
  o.max_connections_per_client = 0;
  EXPECT_NE(message(o).find("max_connections_per_client"), std::string::npos) << message(o);
  o = loopback();
  o.threads = 1;
  EXPECT_NE(message(o).find("threads"), std::string::npos) << message(o);
}

// A feed with a frame to serve (a watched run's first frames) and a server over it.
class ServerLimitsTest : public LiveFeedTest {
 protected:
  void SetUp() override {
    feed_ = std::make_unique<LiveFeed>(swept_->scenario, swept_->robot);
    FrameSnapshot snap;
    feed_->latest(0, snap);  // watched
    Monitor monitor(swept_->scenario.monitor, swept_->robot);
    for (std::size_t i = 0; i < 5; ++i) feed_->publish(monitor.process(swept_->scenario.camera.frames[i]), monitor, &swept_->scenario.camera.frames[i]);
  }
  std::unique_ptr<LiveFeed> feed_;
};

// Eight sockets of one other client dribble a request one byte per 250 ms. The per-client bound
// (4) closes the four beyond it at once; the page, from 127.0.0.1, is answered while the other
// four are held; those four are closed by the read timeout, not before, with an orderly end.
TEST_F(ServerLimitsTest, SlowClientsCannotStarveThePageAndAreClosedAfterTheReadTimeout) {
  ViewerOptions o = loopback();
  o.read_timeout_s = 3.0;
  o.idle_timeout_s = 3.0;
  o.max_connections_per_client = 4;
  o.threads = 16;
  const ViewerServer server(*feed_, o);
  const std::string request = "GET /api/frame HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  const auto t_first = TestClock::now();
  std::vector<std::unique_ptr<RawClient>> slow;
  for (int i = 0; i < 8; ++i) {
    slow.push_back(std::make_unique<RawClient>(server.port(), "127.0.0.2"));
    ASSERT_TRUE(slow.back()->connected()) << "cannot connect from 127.0.0.2";
    slow.back()->send(request.substr(0, 1));
  }
  ASSERT_TRUE(wait_for_stats(server, [](const ConnectionStats& c) { return c.accepted + c.refused_per_client == 8; }));
  EXPECT_EQ(server.connections().accepted, 4U);
  EXPECT_EQ(server.connections().refused_per_client, 4U);

  // The page's poll, from another address, while the four are held.
  httplib::Client page("127.0.0.1", server.port());
  page.set_read_timeout(std::chrono::duration<double>(o.read_timeout_s));
  const auto asked = page.Get("/api/frame?after=0");
  const double answered_after_s = seconds_between(t_first, TestClock::now());
  ASSERT_TRUE(asked);
  EXPECT_EQ(asked->status, 200);
  EXPECT_LT(answered_after_s, o.read_timeout_s) << "answered only once the slow clients could have been let go";
  EXPECT_EQ(server.connections().timed_out, 0U);

  // Keep dribbling until the server has ended every slow connection (bounded: 10 s past the timeout).
  const auto give_up = t_first + std::chrono::duration<double>(o.read_timeout_s + 10.0);
  std::size_t byte = 1;
  for (int round = 0; round < 200 && TestClock::now() < give_up; ++round, ++byte) {
    std::size_t open = 0;
    for (const auto& c : slow)
      if (!c->closed_within(0ms)) {
        c->send(request.substr(std::min(byte, request.size() - 1), 1));
        ++open;
      }
    if (open == 0) break;
    std::this_thread::sleep_for(250ms);
  }
  int refused = 0, timed_out = 0;
  for (const auto& c : slow) {
    ASSERT_TRUE(c->closed()) << "a slow connection is still open " << o.read_timeout_s + 10.0 << " s on";
    EXPECT_EQ(c->errno_at_close(), 0) << "recv did not return 0: " << std::strerror(c->errno_at_close());
    if (c->received().rfind("HTTP/1.1 503", 0) == 0) {
      ++refused;
    } else {
      ++timed_out;
      EXPECT_EQ(c->received(), "");  // closed mid-request: no answer
      EXPECT_GE(seconds_between(t_first, c->closed_at()), o.read_timeout_s) << "closed before the read timeout";
    }
  }
  EXPECT_EQ(refused, 4);
  EXPECT_EQ(timed_out, 4);
  EXPECT_EQ(server.connections().timed_out, 4U);
  EXPECT_TRUE(wait_for_stats(server, [](const ConnectionStats& c) { return c.open == 0; }));
}

// A connection that sends nothing, and one idle after an answer, are closed after the idle timeout.
TEST_F(ServerLimitsTest, IdleConnectionsAreClosedAfterTheIdleTimeout) {
  ViewerOptions o = loopback();
  o.idle_timeout_s = 0.5;
  const ViewerServer server(*feed_, o);
  const auto t0 = TestClock::now();
  RawClient silent(server.port(), "127.0.0.1");
  RawClient served(server.port(), "127.0.0.1");
  ASSERT_TRUE(silent.connected() && served.connected());
  served.send("GET /api/scene HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  const auto bound = std::chrono::milliseconds(static_cast<int>(1000 * o.idle_timeout_s) + 10000);
  ASSERT_TRUE(silent.closed_within(bound));
  ASSERT_TRUE(served.closed_within(bound));
  EXPECT_EQ(silent.errno_at_close(), 0);
  EXPECT_EQ(served.errno_at_close(), 0);
  EXPECT_EQ(silent.received(), "");
  EXPECT_EQ(served.received().rfind("HTTP/1.1 200 OK\r\n", 0), 0U) << served.received().substr(0, 200);
  EXPECT_GE(seconds_between(t0, silent.closed_at()), o.idle_timeout_s);
  EXPECT_GE(seconds_between(t0, served.closed_at()), o.idle_timeout_s);
  EXPECT_EQ(server.connections().timed_out, 0U);  // idle is not a timeout of a request
}

// With every thread holding a connection, the next one is closed at once (503) and counted, and
// the server serves again when they are gone.
TEST_F(ServerLimitsTest, AConnectionBeyondTheThreadsIsClosedAtOnce) {
  ViewerOptions o = loopback();
  o.threads = 2;
  o.idle_timeout_s = 30.0;
  const ViewerServer server(*feed_, o);
  {
    RawClient a(server.port(), "127.0.0.1"), b(server.port(), "127.0.0.1");
    ASSERT_TRUE(a.connected() && b.connected());
    ASSERT_TRUE(wait_for_stats(server, [](const ConnectionStats& c) { return c.open == 2; }));
    RawClient third(server.port(), "127.0.0.1");
    ASSERT_TRUE(third.connected());
    ASSERT_TRUE(third.closed_within(std::chrono::milliseconds(static_cast<int>(1000 * o.idle_timeout_s / 2))))
        << "not closed well before the idle timeout";
    EXPECT_EQ(third.received().rfind("HTTP/1.1 503", 0), 0U) << third.received();
    EXPECT_EQ(server.connections().refused_busy, 1U);
  }
  ASSERT_TRUE(wait_for_stats(server, [](const ConnectionStats& c) { return c.open == 0; }));
  httplib::Client page("127.0.0.1", server.port());
  const auto r = page.Get("/api/frame");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

// 200 ranges of the whole script were 200 copies (115 MB); now the whole body once. One range
// is still served as that range.
TEST_F(ServerLimitsTest, ManyRangesGetTheWholeScriptOnceAndOneRangeItsBytes) {
  const ViewerServer server(*feed_, loopback());
  const std::string_view script = viewer_script();
  ASSERT_GT(script.size(), 100U);
  httplib::Client client("127.0.0.1", server.port());
  std::string ranges = "bytes=0-";
  for (int i = 1; i < 200; ++i) ranges += ",0-";
  std::string body;
  const auto many = client.Get("/viewer.js", {{"Range", ranges}}, [&](const char* data, std::size_t n) {
    body.append(data, n);
    return body.size() <= script.size();  // more than one body's worth: stop reading
  });
  ASSERT_TRUE(many) << "more than " << script.size() << " bytes, or no answer";
  EXPECT_EQ(many->status, 200);
  EXPECT_EQ(body.size(), script.size());
  EXPECT_TRUE(body == script);
  const auto one = client.Get("/viewer.js", {{"Range", "bytes=10-109"}});
  ASSERT_TRUE(one);
  EXPECT_EQ(one->status, 206);
  EXPECT_EQ(one->body, script.substr(10, 100));
  EXPECT_EQ(one->get_header_value("Content-Range"), "bytes 10-109/" + std::to_string(script.size()));
}

}  // namespace
}  // namespace sweepwatch::viewer
