// The live path across hosts over DDS: network namespaces these tests create — a camera host
// (play), the monitor host (watch), the robot host (listen) — each joined by a veth pair to a
// bridge in a fourth namespace, on 10.214.0.0/24, and removed at the end. DDS discovery goes by
// unicast to the other hosts' addresses (the cell's dds.peers, --dds-peer). Needs root and
// network namespaces (CI runs as root); skipped otherwise. Nothing here sends on the machine's
// own interfaces: every participant is bound to its namespace's veth. One camera host's link can
// run through a wire namespace where lossy_wire delays and loses every Ethernet frame (netem's
// `delay 20ms loss 5%`, which this kernel lacks); the wire process ends with its test.

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "live_programs.hpp"
#include "sweepwatch/live/cell.hpp"

namespace sweepwatch {
namespace {

using namespace live_test;

const std::string kIp = "/usr/sbin/ip";
const std::string kLossyWire = SWEEPWATCH_LOSSY_WIRE;  // tests/live/lossy_wire.cpp

// `ip ARGS...`, its output discarded; true when it exited 0.
bool ip(const std::vector<std::string>& args) {
  std::vector<std::string> text{kIp};
  text.insert(text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const bool spawned = posix_spawn(&pid, kIp.c_str(), &actions, nullptr, argv.data(), environ) == 0;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  return spawned && ::waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// The hosts: namespaces named after this process (two runs cannot meet), removed at destruction
// (a namespace's veth ends and bridge go with it). With `wired` = k, host k's veth does not reach
// the bridge itself: it ends in a "wire" namespace (w0), whose second veth (w1) is the bridge's
// port v<k>; lossy_wire, run there, joins w0 and w1 (LiveAcrossHostsLossyCameraLink).
class Hosts {
 public:
  explicit Hosts(int count = 3, int wired = 0) : tag_(std::to_string(::getpid())) {
    if (!ip({"netns", "add", name("s")})) return;
    made_.push_back(name("s"));
    ok_ = ip({"-n", name("s"), "link", "add", "br0", "type", "bridge"}) && ip({"-n", name("s"), "link", "set", "br0", "up"});
    for (int k = 1; ok_ && k <= count; ++k) {
      const std::string host = name(std::to_string(k));
      const std::string port = std::string("v").append(std::to_string(k));
      ok_ = ip({"netns", "add", host});
      if (ok_) made_.push_back(host);
      if (ok_ && k == wired) {
        ok_ = ip({"netns", "add", wire()});
        if (ok_) made_.push_back(wire());
        ok_ = ok_ && ip({"-n", wire(), "link", "add", "name", "w1", "type", "veth", "peer", "name", port, "netns", name("s")}) &&
              ip({"-n", wire(), "link", "add", "name", "w0", "type", "veth", "peer", "name", "eth0", "netns", host}) &&
              ip({"-n", wire(), "link", "set", "w0", "up"}) && ip({"-n", wire(), "link", "set", "w1", "up"});
      } else {
        ok_ = ok_ && ip({"-n", name("s"), "link", "add", port, "type", "veth", "peer", "name", "eth0", "netns", host});
      }
      ok_ = ok_ && ip({"-n", name("s"), "link", "set", port, "master", "br0", "up"}) &&
            ip({"-n", host, "addr", "add", address(k) + "/24", "dev", "eth0"}) && ip({"-n", host, "link", "set", "eth0", "up"}) &&
            ip({"-n", host, "link", "set", "lo", "up"});
    }
  }
  ~Hosts() {
    for (const std::string& n : made_) (void)ip({"netns", "del", n});
  }
  Hosts(const Hosts&) = delete;
  Hosts& operator=(const Hosts&) = delete;

  [[nodiscard]] bool ok() const { return ok_; }
  /// Host k (1 camera, 2 monitor, 3 robot, 4 a second camera): its namespace's name and address.
  [[nodiscard]] std::string name(const std::string& k) const { return "sw14" + k + "-" + tag_; }
  [[nodiscard]] std::string wire() const { return name("w"); }
  [[nodiscard]] static std::string address(int k) { return "10.214.0." + std::to_string(k); }
  /// What runs a program on host k.
  [[nodiscard]] std::vector<std::string> on(int k) const { return {kIp, "netns", "exec", name(std::to_string(k))}; }

 private:
  std::string tag_;
  std::vector<std::string> made_;
  bool ok_ = false;
};

// The bundled DDS cell on `domain`, on the monitor host's address with the other two as peers
// (its trajectory path made absolute: the copy lives elsewhere).
std::filesystem::path monitor_cell(const std::filesystem::path& dir, int domain) {
  std::string text = read_text(kRepo / "scenarios/cells/task3-stays-in-the-way-dds.cell.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  };
  replace("../../data/", (kRepo / "data").string() + "/");
  replace("dds:0", "dds:" + std::to_string(domain));
  replace("interface: 127.0.0.1\n  peers: [127.0.0.1]",
          "interface: " + Hosts::address(2) + "\n  peers: [" + Hosts::address(1) + ", " + Hosts::address(3) + "]");
  const std::filesystem::path cell = dir / "monitor.cell.yaml";
  std::ofstream(cell) << text;
  return cell;
}

// listen on the robot host, watch on the monitor host (the DDS cell), play on the camera host,
// on a DDS domain of their own; each process bounded in time (live_programs.hpp).
class LiveAcrossHosts : public ::testing::Test {
 protected:
  static constexpr int kDomain = 155;

  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root: it creates network namespaces and veth pairs";
    if (!std::filesystem::exists(kIp)) GTEST_SKIP() << kIp << " (iproute2) not found";
    hosts_.emplace();
    if (!hosts_->ok()) GTEST_SKIP() << "could not create the network namespaces and veths (no CAP_NET_ADMIN / CAP_SYS_ADMIN here?)";
    const std::filesystem::path cell = monitor_cell(dir_.path(), kDomain);
    ASSERT_NE(read_text(cell).find("interface: 10.214.0.2"), std::string::npos) << read_text(cell);
    listen_.emplace(std::vector<std::string>{"listen", "--from", domain(), "--dds-interface", Hosts::address(3), "--dds-peer", Hosts::address(2)},
                    dir_ / "listen.out", dir_ / "listen.err", hosts_->on(3));
    ASSERT_TRUE(listen_->wait_for("listening on")) << read_text(dir_ / "listen.err");
    watch_.emplace(std::vector<std::string>{"watch", cell.string(), "--events", (dir_ / "watch.events").string()}, dir_ / "watch.out",
                   dir_ / "watch.err", hosts_->on(2));
    ASSERT_TRUE(watch_->wait_for("watching")) << read_text(dir_ / "watch.err");
    std::vector<std::string> camera{"play", kClear.string(), "--to", domain(), "--dds-interface", Hosts::address(1), "--dds-peer",
                                    Hosts::address(2)};
    if (split_robot()) camera.insert(camera.end(), {"--only", "cameras"});
    play_.emplace(camera, dir_ / "play.out", dir_ / "play.err", hosts_->on(1));
    if (split_robot()) {  // the robot's joint states from the robot host
      robot_.emplace(std::vector<std::string>{"play", kClear.string(), "--to", domain(), "--dds-interface", Hosts::address(3),
                                              "--dds-peer", Hosts::address(2), "--only", "robot"},
                     dir_ / "robot.out", dir_ / "robot.err", hosts_->on(3));
      ASSERT_TRUE(robot_->wait_for("playing")) << read_text(dir_ / "robot.err");
    }
    ASSERT_TRUE(play_->wait_for("playing")) << read_text(dir_ / "play.err");  // play found the monitor across the bridge
  }
  /// The robot host plays the joint states itself (the camera host only the frames).
  [[nodiscard]] virtual bool split_robot() const { return false; }
  static std::string domain() { return "dds:" + std::to_string(kDomain); }

  std::optional<Hosts> hosts_;
  test::TempDir dir_;
  std::optional<Program> listen_;
  std::optional<Program> watch_;
  std::optional<Program> play_;
  std::optional<Program> robot_;
};

// Until `text` appears in `file` (a program's line-flushed output), at most `limit_s`: DDS discovery
// across the bridge can take longer than a fixed wait on a loaded host (the CI saw listen hear
// nothing in 2 s once).
bool appears_within(const std::filesystem::path& file, const std::string& text, double limit_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (read_text(file).find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

TEST_F(LiveAcrossHosts, KillingTheMonitorHostMakesListenStop) {
  // Frames crossed from the camera host to the monitor and verdicts on to the robot host.
  ASSERT_TRUE(appears_within(dir_ / "listen.out", "reason=\"no collision predicted\"", 10.0)) << read_text(dir_ / "listen.out");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  watch_->signal(SIGKILL);  // the monitor host dies
  (void)watch_->wait();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // more than two heartbeats of 37 ms
  listen_->signal(SIGTERM);
  EXPECT_EQ(listen_->wait(), 0);
  (void)play_->wait();
  expect_stop_after_the_last_verdict(read_text(dir_ / "listen.out"));
}

TEST_F(LiveAcrossHosts, CuttingOffTheCameraHostGivesNoDataWithinTheStaleTimeout) {
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  ASSERT_TRUE(ip({"-n", hosts_->name("s"), "link", "set", "v1", "down"}));  // the camera host is gone from the network
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  play_->signal(SIGKILL);
  (void)play_->wait();
  watch_->signal(SIGTERM);
  EXPECT_EQ(watch_->wait(), 0) << read_text(dir_ / "watch.err");
  expect_no_data_within_the_stale_timeout(read_events(dir_ / "watch.events"), load_cell(kRepo / "scenarios/cells/task3-stays-in-the-way-dds.cell.yaml"));
}

// The cell's robot controller on a host of its own: the robot host plays the joint states.
class LiveAcrossHostsRobotApart : public LiveAcrossHosts {
 protected:
  [[nodiscard]] bool split_robot() const override { return true; }
};

TEST_F(LiveAcrossHostsRobotApart, KillingTheRobotHostGivesNoRobotState) {
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  robot_->signal(SIGKILL);  // the robot host dies; the camera host goes on
  (void)robot_->wait();
  EXPECT_EQ(play_->wait(), 0);
  watch_->signal(SIGTERM);
  EXPECT_EQ(watch_->wait(), 0) << read_text(dir_ / "watch.err");
  const std::vector<Json> frames = frames_of(read_events(dir_ / "watch.events"));
  std::size_t lost = frames.size();  // the first frame without a robot state
  for (std::size_t i = 0; i < frames.size() && lost == frames.size(); ++i)
    if (frames[i]["reason"] == "no robot state") lost = i;
  ASSERT_LT(lost, frames.size()) << "no `no robot state` after the robot host died";
  bool judged_with_the_robot = false;  // while its states came, frames were judged
  for (std::size_t i = 0; i < lost; ++i) judged_with_the_robot = judged_with_the_robot || frames[i]["reason"] == "no collision predicted";
  EXPECT_TRUE(judged_with_the_robot);
  for (std::size_t i = lost; i < frames.size(); ++i) {  // and from then on every frame stops
    EXPECT_EQ(frames[i]["verdict"], "stop") << i;
    EXPECT_TRUE(frames[i]["reason"] == "no robot state" || frames[i]["reason"] == "no data") << i << ": " << frames[i]["reason"];
  }
}

// Two camera hosts (1: camera 0, 4: camera 1), the monitor (2, the two-camera cell over DDS, or
// UDP with udp()), the robot host (3: the joint states, and listen); each camera host plays its
// camera's frames of the two-camera scenario, all from one shared-clock start (start_). With
// wired(), camera 1's host reaches the bridge through lossy_wire (20 ms, 5 % each way), started
// before anyone else, so that DDS discovery crosses it too.
class LiveAcrossHostsTwoCameras : public ::testing::Test {
 protected:
  static constexpr const char* kDomain = "dds:156";

  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root: it creates network namespaces and veth pairs";
    if (!std::filesystem::exists(kIp)) GTEST_SKIP() << kIp << " (iproute2) not found";
    hosts_.emplace(4, wired() ? 4 : 0);
    if (!hosts_->ok()) GTEST_SKIP() << "could not create the network namespaces and veths (no CAP_NET_ADMIN / CAP_SYS_ADMIN here?)";
    if (wired()) {
      wire_.emplace(std::vector<std::string>{"--between", "w0", "w1", "--delay", "0.02", "--loss", "0.05", "--seed", "1", "--seconds", "60"},
                    dir_ / "wire.out", dir_ / "wire.err", std::vector<std::string>{kIp, "netns", "exec", hosts_->wire()}, kLossyWire);
      ASSERT_TRUE(wire_->wait_for("wiring")) << read_text(dir_ / "wire.err");
    }
    std::string text = read_text(kTwoCameraCell);
    const auto replace = [&](const std::string& from, const std::string& to) {
      const std::size_t at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    };
    // Far enough ahead for watch's start (4.1 s measured with the machine's load at 11.8 on 2 cores;
    // 6 s ahead was once in the past when play started) and DDS discovery across the bridge (play
    // waits for the monitor first). The schedule's clock starts then (clock.epoch), not at the first
    // robot state: from three hosts the first frame can arrive before the first joint state, and
    // would be dropped.
    const std::string start = start_in(10.0);
    start_ = std::chrono::system_clock::time_point(
        std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(std::stod(start))));
    // Over DDS one domain, each participant on its host's address, the monitor's peers the others.
    // Over UDP the frames and joint states to the monitor host (which takes them from the three
    // others only), the verdicts to the robot host. listen on the robot host either way.
    const std::string input = udp() ? "udp://" + Hosts::address(2) + ":7400" : kDomain;
    const std::string output = udp() ? "udp://" + Hosts::address(3) + ":7401" : kDomain;
    const std::string hosts = Hosts::address(1) + ", " + Hosts::address(3) + ", " + Hosts::address(4);
    replace("../../data/", (kRepo / "data").string() + "/");
    replace("clock: {epoch: first-robot-state}", "clock: {epoch: " + start + "}");
    replace("input: udp://127.0.0.1:7400\nallow: [127.0.0.1]\noutputs: [udp://127.0.0.1:7401]\n",
            "input: " + input + "\noutputs: [" + output + "]\n" +
                (udp() ? "allow: [" + hosts + "]\n" : "dds: {interface: " + Hosts::address(2) + ", peers: [" + hosts + "]}\n"));
    const std::filesystem::path cell = dir_ / "monitor.cell.yaml";
    std::ofstream(cell) << text;
    const auto peer_of = [&](int k) {
      return udp() ? std::vector<std::string>{} : std::vector<std::string>{"--dds-interface", Hosts::address(k), "--dds-peer", Hosts::address(2)};
    };
    const auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
      a.insert(a.end(), b.begin(), b.end());
      return a;
    };
    listen_.emplace(with({"listen", "--from", output}, peer_of(3)), dir_ / "listen.out", dir_ / "listen.err", hosts_->on(3));
    ASSERT_TRUE(listen_->wait_for("listening on")) << read_text(dir_ / "listen.err");
    watch_.emplace(std::vector<std::string>{"watch", cell.string(), "--events", (dir_ / "watch.events").string()}, dir_ / "watch.out",
                   dir_ / "watch.err", hosts_->on(2));
    ASSERT_TRUE(watch_->wait_for("watching")) << read_text(dir_ / "watch.err");
    const std::vector<std::string> play{"play", kTwoCameras.string(), "--to", input, "--start-at", start};
    robot_.emplace(with(with(play, {"--only", "robot"}), peer_of(3)), dir_ / "robot.out", dir_ / "robot.err", hosts_->on(3));
    camera0_.emplace(with(with(play, {"--only", "cameras", "--camera", "0"}), peer_of(1)), dir_ / "camera0.out", dir_ / "camera0.err",
                     hosts_->on(1));
    camera1_.emplace(with(with(play, {"--only", "cameras", "--camera", "1"}), peer_of(4)), dir_ / "camera1.out", dir_ / "camera1.err",
                     hosts_->on(4));
    const std::vector<std::pair<const Program*, std::string>> players{{&*robot_, "robot"}, {&*camera0_, "camera0"}, {&*camera1_, "camera1"}};
    for (const auto& [p, host] : players) ASSERT_TRUE(p->wait_for("playing")) << host << ": " << read_text(dir_ / (host + ".err"));
  }
  /// Camera 1's host behind lossy_wire.
  [[nodiscard]] virtual bool wired() const { return false; }
  /// UDP JSON instead of DDS.
  [[nodiscard]] virtual bool udp() const { return false; }
  /// watch and listen told to stop, once the robot host has played its states.
  void stop_watch_and_listen() {
    EXPECT_EQ(robot_->wait(), 0) << read_text(dir_ / "robot.err");
    watch_->signal(SIGTERM);
    EXPECT_EQ(watch_->wait(), 0) << read_text(dir_ / "watch.err");
    listen_->signal(SIGTERM);
    EXPECT_EQ(listen_->wait(), 0);
  }

  std::optional<Hosts> hosts_;
  test::TempDir dir_;
  std::chrono::system_clock::time_point start_;
  std::optional<Program> wire_;
  std::optional<Program> listen_;
  std::optional<Program> watch_;
  std::optional<Program> robot_;
  std::optional<Program> camera0_;
  std::optional<Program> camera1_;
};

// Camera 1's host is killed 0.8 s in, camera 0's 2 s later.
TEST_F(LiveAcrossHostsTwoCameras, KillingOneCameraHostDegradesToTheOtherAndKillingBothGivesNoData) {
  std::this_thread::sleep_until(start_ + std::chrono::milliseconds(800));
  camera1_->signal(SIGKILL);  // camera 1's host dies
  (void)camera1_->wait();
  std::this_thread::sleep_until(start_ + std::chrono::milliseconds(2800));
  camera0_->signal(SIGKILL);  // and camera 0's
  (void)camera0_->wait();
  stop_watch_and_listen();
  const Cell two = load_cell(kTwoCameraCell);
  const std::vector<Json> watched = read_events(dir_ / "watch.events");
  // The speed scale to 0.05, not the loopback's 1e-3: the joint states come from another host than
  // the frames, so a frame may be judged with the robot state one frame older than run's (0.014
  // apart measured, README "Several cameras").
  expect_the_other_camera_keeps_the_verdicts(watched, run_events(kTwoCameras, dir_.path()), 1, two, 0.05);
  expect_no_data_within_the_stale_timeout(watched, two);
  // The robot host heard the verdicts, watch's stop at its shutdown last.
  expect_the_last_verdict_is_watchs_stop(read_text(dir_ / "listen.out"));
}

// The one line of a program's summary that starts with `label`.
std::string line_of(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
}

// Camera 1's host behind lossy_wire: every Ethernet frame between it and the bridge, both ways
// (frames, joint states and verdicts do not cross it; over DDS also heartbeats, acknowledgements,
// resent messages, discovery; ARP), 20 ms late and lost with probability 0.05 — what the issue's
// `tc netem delay 20ms loss 5%` would do (this kernel has none). The whole scenario is played; the
// oracle is the loopback lossy test's (expect_right_through_a_lossy_link): `run` of the scenario
// with camera 1 20 ms late.
class LiveAcrossHostsLossyCameraLink : public LiveAcrossHostsTwoCameras {
 protected:
  [[nodiscard]] bool wired() const override { return true; }

  void expect_right_through_the_wire() {
    EXPECT_EQ(camera0_->wait(), 0) << read_text(dir_ / "camera0.err");
    EXPECT_EQ(camera1_->wait(), 0) << read_text(dir_ / "camera1.err");
    stop_watch_and_listen();
    wire_->signal(SIGTERM);
    EXPECT_EQ(wire_->wait(), 0) << read_text(dir_ / "wire.err");
    const std::string counts = read_text(dir_ / "wire.out");
    const std::string out = line_of(counts, "w0 -> ");  // from camera 1's host
    const std::string in = line_of(counts, "w1 -> ");   // to it
    ASSERT_FALSE(out.empty() || in.empty()) << counts;
    // It carried the link both ways and dropped frames from the camera host by the draw (seed 1's
    // first 149 draws drop 11, the relay's figure), none for a full queue, none cut short; every
    // send on the far side went.
    EXPECT_GE(figure_after(out, "received "), 149U) << out;  // at least one frame per camera frame
    EXPECT_GT(figure_after(out, "dropped "), 0U) << out;
    EXPECT_GT(figure_after(in, "received "), 0U) << in;
    for (const std::string& d : {out, in}) {
      EXPECT_EQ(figure_after(d, "overflow "), 0U) << d;
      EXPECT_EQ(figure_after(d, "failed "), 0U) << d;
      EXPECT_EQ(figure_after(d, "truncated "), 0U) << d;
    }
    RecordProperty("wire_out", out);
    RecordProperty("wire_in", in);
    // Camera 0's direct link lost nothing: each of its 150 frames judged or, held up by the loaded
    // machine, dropped as late (camera 0: N frames, …, L late) or lost in the DDS reader's history
    // of 10 (among the sequence numbers skipped, which count both cameras).
    const std::string summary = read_text(dir_ / "watch.out");
    const std::string camera0 = line_of(summary, "camera 0: ");
    const std::uint64_t camera0_seen = figure_after(camera0, "camera 0: ") + figure_after(camera0, "too old for the monitor, ");
    EXPECT_LE(camera0_seen, 150U) << summary;
    EXPECT_GE(camera0_seen + figure_after(summary, "(lost on the way or in DDS's history): "), 150U) << summary;
    EXPECT_GT(figure_after(summary, "camera 1: "), 0U) << summary;
    // Delayed: arrival − stamp on the one machine clock is the transit time, and every frame of
    // camera 1 spent at least the wire's 20 ms in it (a lower bound, whatever the load).
    const std::string offset = "clock offset (arrival - stamp), camera 1: min ";
    ASSERT_NE(summary.find(offset), std::string::npos) << summary;
    EXPECT_GE(std::stod(summary.substr(summary.find(offset) + offset.size())), 20.0 - 1e-3) << summary;
    RecordProperty("watch_summary", summary);
    const std::vector<Json> watched = read_events(dir_ / "watch.events");
    expect_right_through_a_lossy_link(watched, run_events(late_camera_scenario(dir_.path()), dir_.path()));
    expect_the_last_verdict_is_watchs_stop(read_text(dir_ / "listen.out"));
  }
};

// Over DDS. The skeleton topic is reliable, keep last 10 (ROS 2's default QoS,
// dds_participant.cpp): a DATA message the wire drops is resent by the writer once the reader's
// ACKNACK (itself 20 ms late and lossy) asks for it, and the reader delivers in order, so a loss
// holds camera 1's later frames back until the repair (up to 0.39 s measured): 5 % loss is
// therefore frames resent late rather than frames lost. A frame that arrives older than the stale
// timeout (0.148 s) is dropped as `late`, never judged; one held back but younger is judged at the
// newest frame's cycle time.
TEST_F(LiveAcrossHostsLossyCameraLink, ADelayedAndLossyDdsLinkKeepsTheVerdictsRight) { expect_right_through_the_wire(); }

// Over UDP JSON: a dropped frame (or one of its IP fragments) is a frame lost, as through
// lossy_relay on loopback; nothing is resent.
class LiveAcrossHostsLossyCameraLinkUdp : public LiveAcrossHostsLossyCameraLink {
 protected:
  [[nodiscard]] bool udp() const override { return true; }
};

TEST_F(LiveAcrossHostsLossyCameraLinkUdp, ADelayedAndLossyUdpLinkKeepsTheVerdictsRight) { expect_right_through_the_wire(); }

}  // namespace
}  // namespace sweepwatch
