#pragma once
// The live path's processes for the loopback tests (tests/live/*_loopback_test.cpp): `sweepwatch
// play`, `watch` and `listen` spawned with their output to files, each bounded in time (killed
// after kProcessLimit_s), and `sweepwatch run` as the oracle, over UDP or DDS alike.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweepwatch/live/cell.hpp"
#include "test_support.hpp"

extern char** environ;

namespace sweepwatch::live_test {

inline const std::filesystem::path kRepo = SWEEPWATCH_SOURCE_DIR;
inline const std::string kProgram = SWEEPWATCH_PROGRAM;
inline const std::string kLossyRelay = SWEEPWATCH_LOSSY_RELAY;  // tests/live/lossy_relay.cpp
inline const std::filesystem::path kCell = kRepo / "scenarios/cells/task3-stays-in-the-way.cell.yaml";
inline const std::filesystem::path kCollision = kRepo / "scenarios/task3-stays-in-the-way-collision.yaml";
inline const std::filesystem::path kClear = kRepo / "scenarios/task3-walks-out-of-the-way-clear.yaml";
inline const std::filesystem::path kTwoCameraCell = kRepo / "scenarios/cells/task3-two-cameras.cell.yaml";
inline const std::filesystem::path kTwoCameras = kRepo / "scenarios/cells/task3-stays-in-the-way-two-cameras.yaml";
inline const std::filesystem::path kTwoWalkersCell = kRepo / "scenarios/cells/two-walkers-pass-ur5.cell.yaml";
inline const std::filesystem::path kTwoWalkers = kRepo / "scenarios/people/two-walkers-pass-ur5.yaml";
inline constexpr double kProcessLimit_s = 120.0;

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<Json> read_events(const std::filesystem::path& p) {
  std::vector<Json> events;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) events.push_back(Json::parse(line));
  return events;
}

inline std::vector<Json> frames_of(const std::vector<Json>& events) {
  std::vector<Json> frames;
  for (const Json& e : events)
    if (e["kind"] == "frame") frames.push_back(e);
  return frames;
}

// A scenario's or cell's text for a copy that lives elsewhere: its data paths, written `relative`
// (e.g. "../../data/"), made absolute.
inline std::string with_absolute_data_paths(std::string text, const std::string& relative) {
  const std::string absolute = (kRepo / "data").string() + "/";
  for (std::size_t at = text.find(relative); at != std::string::npos; at = text.find(relative, at + absolute.size()))
    text.replace(at, relative.size(), absolute);
  return text;
}

// A copy at `to` of the bundled scenario or cell `from`, its data paths made absolute (the copy
// lives elsewhere) and each of `edits` (text, replacement) made once (the text must be there).
inline std::filesystem::path edited_copy(const std::filesystem::path& from, const std::filesystem::path& to,
                                         const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read_text(from);
  for (const auto& [was, becomes] : edits) {
    const std::size_t at = text.find(was);
    EXPECT_NE(at, std::string::npos) << was << " not in " << from;
    if (at != std::string::npos) text.replace(at, was.size(), becomes);
  }
  std::ofstream(to) << with_absolute_data_paths(with_absolute_data_paths(text, "../../data/"), "../data/");
  return to;
}

// One `sweepwatch ARGS...` (or another `program`) with standard output and error to files;
// killed at destruction.
class Program {
 public:
  /// With a `prefix` (e.g. {"/usr/sbin/ip", "netns", "exec", "NS"}) the program runs under it.
  Program(const std::vector<std::string>& args, const std::filesystem::path& out, const std::filesystem::path& err,
          const std::vector<std::string>& prefix = {}, const std::string& program = kProgram)
      : err_(err), started_(Clock::now()) {
    std::vector<std::string> argv_text = prefix;
    argv_text.push_back(program);
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, argv_text[0].c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Program() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  [[nodiscard]] bool started() const { return pid_ > 0; }
  /// Waits (bounded) until the program's standard error holds `text`.
  [[nodiscard]] bool wait_for(const std::string& text) const {
    while (std::chrono::duration<double>(Clock::now() - started_).count() < kProcessLimit_s) {
      if (read_text(err_).find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  void signal(int sig) const { ::kill(pid_, sig); }
  [[nodiscard]] pid_t pid() const { return pid_; }
  /// Not exited yet (an exit seen here is kept for wait()).
  [[nodiscard]] bool running() {
    if (status_) return false;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) != pid_) return true;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return false;
  }
  /// The exit status (bounded: killed at the limit, then -1).
  int wait() {
    while (!status_) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      } else if (std::chrono::duration<double>(Clock::now() - started_).count() > kProcessLimit_s) {
        ::kill(pid_, SIGKILL);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    return *status_;
  }

 private:
  pid_t pid_ = -1;
  std::filesystem::path err_;
  Clock::time_point started_;
  std::optional<int> status_;
};

// A line "KEY:  VALUE ..." of /proc/PID/status, its first number (nullopt when the process or the
// key is gone).
inline std::optional<std::uint64_t> proc_status_number(pid_t pid, const std::string& key, int base = 10) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ":", 0) == 0) return std::stoull(line.substr(key.size() + 1), nullptr, base);
  return std::nullopt;
}

// Waits (bounded) until the process has a handler for `sig` (bit sig - 1 of SigCgt).
[[nodiscard]] inline bool wait_until_it_catches(pid_t pid, int sig) {
  const auto until = Clock::now() + std::chrono::duration<double>(kProcessLimit_s);
  while (Clock::now() < until) {
    const std::optional<std::uint64_t> caught = proc_status_number(pid, "SigCgt", 16);
    if (!caught) return false;
    if ((*caught >> (sig - 1)) & 1U) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// A process's memory from /proc/PID/status, kB: RssAnon, its resident anonymous memory (the heap
// and the stacks, where a leak lands; not the program's and libraries' file pages, which grow as
// code runs for the first time), and VmHWM, the peak of its whole resident set so far (which also
// catches a growth freed again between two samples).
struct ProcessMemory {
  std::uint64_t rss_anon_kB = 0;
  std::uint64_t peak_rss_kB = 0;
};
inline std::optional<ProcessMemory> process_memory(pid_t pid) {
  const std::optional<std::uint64_t> anon = proc_status_number(pid, "RssAnon");
  const std::optional<std::uint64_t> peak = proc_status_number(pid, "VmHWM");
  if (!anon || !peak) return std::nullopt;
  return ProcessMemory{*anon, *peak};
}

// The CPU time a process has used so far, user and system (utime and stime of /proc/PID/stat).
inline std::optional<double> process_cpu_seconds(pid_t pid) {
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t name_end = stat.rfind(')');  // the name may hold spaces
  if (name_end == std::string::npos) return std::nullopt;
  std::istringstream fields(stat.substr(name_end + 2));
  std::string field;
  for (int k = 3; k < 14 && fields >> field; ++k) {
  }  // fields 3 (state) to 13
  unsigned long long user = 0, system = 0;
  if (!(fields >> user >> system)) return std::nullopt;
  return static_cast<double>(user + system) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

inline std::string udp(int port) { return "udp://127.0.0.1:" + std::to_string(port); }

// A loopback cell: watch on `input`, verdicts to `output` (where listen runs when asked) and to
// `robot` (where `play --robot-follows` hears them, when not empty); for UDP on `port` and
// port + 1.
struct LiveRun {
  test::TempDir dir;
  std::string input;
  std::string output;
  std::string robot;
  std::filesystem::path cell;
  std::optional<Program> listen;
  std::optional<Program> watch;
  LiveRun(std::string in, std::string out, bool with_listen = true, std::string robot_at = {}, std::filesystem::path cell_file = kCell)
      : input(std::move(in)), output(std::move(out)), robot(std::move(robot_at)), cell(std::move(cell_file)) {
    if (with_listen) {
      listen.emplace(std::vector<std::string>{"listen", "--from", output}, dir / "listen.out", dir / "listen.err");
      EXPECT_TRUE(listen->wait_for("listening on"));
    }
    std::vector<std::string> args{"watch", cell.string(), "--input", input, "--output", output, "--events", (dir / "watch.events").string()};
    if (!robot.empty() && robot != output) args.insert(args.end(), {"--output", robot});  // a DDS domain serves both
    watch.emplace(args, dir / "watch.out", dir / "watch.err");
    EXPECT_TRUE(watch->wait_for("watching")) << read_text(dir / "watch.err");
  }
  explicit LiveRun(int port, bool with_listen = true) : LiveRun(udp(port), udp(port + 1), with_listen) {}
  int play(const std::filesystem::path& scenario, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"play", scenario.string(), "--to", input};
    if (!robot.empty()) args.insert(args.end(), {"--robot-follows", robot});
    args.insert(args.end(), extra.begin(), extra.end());
    Program p(args, dir / "play.out", dir / "play.err");
    return p.wait();
  }
  /// SIGTERM or SIGINT: either is a request to shut down cleanly (exit 0).
  void stop_watch(int sig = SIGTERM) {
    watch->signal(sig);
    EXPECT_EQ(watch->wait(), 0) << read_text(dir / "watch.err");
  }
  void stop_listen(int sig = SIGTERM) {
    listen->signal(sig);
    EXPECT_EQ(listen->wait(), 0) << read_text(dir / "listen.err");
  }
  std::vector<Json> events() const { return read_events(dir / "watch.events"); }
};

enum class Loop { Open, Closed };

// `sweepwatch run SCENARIO --events`: the oracle. Open loop (`--open-loop`) for `play`, which
// sends the robot's planned states; closed loop for `play --robot-follows`, whose robot obeys
// the verdicts as run's simulated robot does.
inline std::vector<Json> run_events(const std::filesystem::path& scenario, const std::filesystem::path& dir, Loop loop = Loop::Open) {
  std::vector<std::string> args{"run", scenario.string(), "--events", (dir / "run.events").string()};
  // The closed loop as watch runs it: the robot, measured, is checked against any command.
  args.push_back(loop == Loop::Open ? "--open-loop" : "--measured-robot");
  Program run(args, dir / "run.out", dir / "run.err");
  EXPECT_EQ(run.wait(), 0);
  return read_events(dir / "run.events");
}

inline std::optional<double> first_collision_stop(const std::vector<Json>& events) {
  for (const Json& e : events)
    if (e["verdict"] == "stop" && e["reason"] == "collision predicted") return e["t"].get<double>();
  return std::nullopt;
}

// Frame by frame, the same verdict, reason and speed scale (to `speed_tolerance`) at the same time
// (the stamps pass through the shared clock's seconds since 1970: equal to about 1e-7 s).
inline void expect_same_verdicts(const std::vector<Json>& live, const std::vector<Json>& run, double speed_tolerance = 1e-6) {
  const std::vector<Json> a = frames_of(live);
  const std::vector<Json> b = frames_of(run);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_NEAR(a[i]["t"].get<double>(), b[i]["t"].get<double>(), 1e-6) << i;
    EXPECT_EQ(a[i]["verdict"], b[i]["verdict"]) << "frame " << i << " at " << b[i]["t"];
    EXPECT_EQ(a[i]["reason"], b[i]["reason"]) << "frame " << i << " at " << b[i]["t"];
    EXPECT_NEAR(a[i]["speed_scale"].get<double>(), b[i]["speed_scale"].get<double>(), speed_tolerance) << i;
  }
}

// The cell's verdict after each camera frame (several people watched): of the cell lines of
// frame cycles, the last of each frame (watch judges a frame's skeletons in two cycles when one
// comes after the frame looked complete: more bodies than people expected).
inline std::vector<Json> cell_verdicts_of_frames(const std::vector<Json>& events) {
  std::vector<Json> out;
  for (const Json& e : events) {
    if (e["kind"] != "cell" || e["cycle"] != "frame") continue;
    if (!out.empty() && std::abs(out.back()["t"].get<double>() - e["t"].get<double>()) < 1e-6) {
      out.back() = e;
    } else {
      out.push_back(e);
    }
  }
  return out;
}

// Frame by frame, the same cell verdict at the same time: verdict, reason, speed scale, the
// deciding person and the people watched, except for run's frames in [skip_from, skip_to].
inline void expect_same_cell_verdicts(const std::vector<Json>& live, const std::vector<Json>& run, double skip_from = INFINITY,
                                      double skip_to = INFINITY) {
  const std::vector<Json> a = cell_verdicts_of_frames(live);
  const std::vector<Json> b = cell_verdicts_of_frames(run);
  ASSERT_FALSE(b.empty());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double t = b[i]["t"].get<double>();
    ASSERT_NEAR(a[i]["t"].get<double>(), t, 1e-6) << i;
    if (t >= skip_from && t <= skip_to) continue;
    EXPECT_EQ(a[i]["verdict"], b[i]["verdict"]) << "frame " << i << " at " << t;
    EXPECT_EQ(a[i]["reason"], b[i]["reason"]) << "frame " << i << " at " << t;
    EXPECT_NEAR(a[i]["speed_scale"].get<double>(), b[i]["speed_scale"].get<double>(), 1e-6) << "frame " << i << " at " << t;
    EXPECT_EQ(a[i]["person"], b[i]["person"]) << "frame " << i << " at " << t;
    EXPECT_EQ(a[i]["people"], b[i]["people"]) << "frame " << i << " at " << t;
  }
}

// Person p's frame events (several people watched).
inline std::vector<Json> frames_of_person(const std::vector<Json>& events, int p) {
  std::vector<Json> out;
  for (const Json& e : frames_of(events))
    if (e.contains("person") && e["person"] == p) out.push_back(e);
  return out;
}

// The last verdict listen heard: watch's own stop as it shut down (after every other verdict).
inline void expect_the_last_verdict_is_watchs_stop(const std::string& heard) {
  const std::size_t last = heard.rfind("verdict seq=");
  ASSERT_NE(last, std::string::npos);
  const std::string line = heard.substr(last, heard.find('\n', last) - last);
  EXPECT_NE(line.find(" stop speed_scale=0.000 reason=\"no data\""), std::string::npos) << line;
}

// What a loopback run plays and how closely it must agree with `run`.
struct PlayedScenario {
  std::filesystem::path scenario = kCollision;
  std::size_t frames = 150;
  std::size_t robot_states = 150;
  double speed_tolerance = 1e-6;
};

// play → watch → listen on the collision scenario: watch's verdicts are run's frame by frame
// (run's closed loop when the played robot follows them, else its open loop), the first stop
// within one camera period, listen heard every one and, last, watch's stop at its shutdown (by
// `stop_signal`, SIGTERM or SIGINT, for both).
inline void expect_the_verdicts_of_run(LiveRun& live, const PlayedScenario& played = {}, int stop_signal = SIGTERM) {
  ASSERT_EQ(live.play(played.scenario), 0) << read_text(live.dir / "play.err");
  live.stop_watch(stop_signal);
  live.stop_listen(stop_signal);
  const std::vector<Json> run = run_events(played.scenario, live.dir.path(), live.robot.empty() ? Loop::Open : Loop::Closed);
  const std::vector<Json> watched = live.events();
  expect_same_verdicts(watched, run, played.speed_tolerance);
  const auto live_stop = first_collision_stop(watched);
  const auto run_stop = first_collision_stop(run);
  ASSERT_TRUE(run_stop.has_value());
  ASSERT_TRUE(live_stop.has_value());
  EXPECT_LE(std::abs(*live_stop - *run_stop), 1.0 / 27.0);
  // The adapter heard them: every frame's verdict (and the heartbeats) reached listen.
  const std::string heard = read_text(live.dir / "listen.out");
  std::size_t verdict_lines = 0;
  for (std::size_t at = heard.find("verdict seq="); at != std::string::npos; at = heard.find("verdict seq=", at + 1)) ++verdict_lines;
  EXPECT_GE(verdict_lines, frames_of(run).size());
  EXPECT_NE(heard.find("stop speed_scale=0.000 reason=\"collision predicted\""), std::string::npos);
  expect_the_last_verdict_is_watchs_stop(heard);
  const std::string counts = std::to_string(played.frames) + " frames, " + std::to_string(played.robot_states) + " robot states";
  EXPECT_NE(read_text(live.dir / "watch.out").find(counts), std::string::npos) << read_text(live.dir / "watch.out");
}

// play → watch → listen on a scenario of several people: watch's cell verdicts are run's frame by
// frame (run's closed loop when the played robot follows them, else its open loop), and so is
// every person's own verdict under the monitor's index for that person; listen heard every cell
// verdict and, last, watch's stop at its shutdown.
inline void expect_the_cell_verdicts_of_run(LiveRun& live, const std::filesystem::path& scenario, std::size_t skeletons,
                                            std::size_t robot_states) {
  ASSERT_EQ(live.play(scenario), 0) << read_text(live.dir / "play.err");
  live.stop_watch();
  live.stop_listen();
  const std::vector<Json> run = run_events(scenario, live.dir.path(), live.robot.empty() ? Loop::Open : Loop::Closed);
  const std::vector<Json> watched = live.events();
  expect_same_cell_verdicts(watched, run);
  std::size_t person_frames = 0;
  for (int p = 0; p < 8; ++p) {
    const std::vector<Json> a = frames_of_person(watched, p);
    const std::vector<Json> b = frames_of_person(run, p);
    ASSERT_EQ(a.size(), b.size()) << "person " << p;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i]["t"].get<double>(), b[i]["t"].get<double>(), 1e-6) << "person " << p << " frame " << i;
      EXPECT_EQ(a[i]["verdict"], b[i]["verdict"]) << "person " << p << " frame " << i;
      EXPECT_EQ(a[i]["reason"], b[i]["reason"]) << "person " << p << " frame " << i;
    }
    person_frames += a.size();
  }
  EXPECT_EQ(person_frames, skeletons);
  const std::string heard = read_text(live.dir / "listen.out");
  std::size_t verdict_lines = 0;
  for (std::size_t at = heard.find("verdict seq="); at != std::string::npos; at = heard.find("verdict seq=", at + 1)) ++verdict_lines;
  EXPECT_GE(verdict_lines, cell_verdicts_of_frames(run).size());
  expect_the_last_verdict_is_watchs_stop(heard);
  const std::string summary = read_text(live.dir / "watch.out");
  const std::string counts = std::to_string(skeletons) + " frames, " + std::to_string(robot_states) + " robot states";
  EXPECT_NE(summary.find(counts), std::string::npos) << summary;
  // play numbers each (camera, person) on its own: none skipped (one count per camera would skip
  // every other number of each person).
  EXPECT_NE(summary.find("sequence numbers skipped (lost on the way or in DDS's history): 0 frames"), std::string::npos) << summary;
}

// The shared clock's time a few seconds ahead, for the --start-at of hosts that play parts of one
// scenario together.
inline std::string start_in(double seconds) {
  const double at = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() + seconds;
  std::ostringstream text;
  text.precision(17);
  text << at;
  return text.str();
}

inline std::optional<double> last_frame_of(const std::vector<Json>& events, std::uint32_t camera) {
  std::optional<double> last;
  for (const Json& e : events)
    if (e["kind"] == "frame" && e["camera"] == camera) last = e["t"].get<double>();
  return last;
}

// Two cameras, `silent` falling silent part way (its host killed) while the other goes on: while
// both sent, the verdicts are run's (both cameras) frame by frame; after, the other camera keeps
// them going — no `no data` while it sends (and its frames are judged: the filter accepts them)
// — and the collision is still found, with the robot stopped before the contact `run` (both
// cameras) predicted at its first stop. Not within one camera period of run's first stop: with one
// camera the estimate differs, and the first stop came up to four periods later in the runs
// measured (docs/DESIGN.md, "Several cameras"); the offset is recorded as a property.
inline void expect_the_other_camera_keeps_the_verdicts(const std::vector<Json>& watched, const std::vector<Json>& run, std::uint32_t silent,
                                                       const Cell& cell, double speed_tolerance) {
  const std::vector<Json> frames = frames_of(watched);
  ASSERT_FALSE(frames.empty());
  const std::optional<double> silent_from = last_frame_of(watched, silent);
  ASSERT_TRUE(silent_from.has_value()) << "camera " << silent << " sent nothing";
  const std::uint32_t other = 1 - silent;
  const std::optional<double> end = last_frame_of(watched, other);
  ASSERT_TRUE(end.has_value());
  ASSERT_LT(*silent_from, *end - 1.0) << "camera " << silent << " did not fall silent well before the end";
  // Both cameras: run's verdicts.
  const std::vector<Json> both = frames_of(run);
  std::size_t compared = 0;
  for (std::size_t i = 0; i < frames.size() && i < both.size() && frames[i]["t"].get<double>() < *silent_from; ++i, ++compared) {
    ASSERT_NEAR(frames[i]["t"].get<double>(), both[i]["t"].get<double>(), 1e-6) << i;
    EXPECT_EQ(frames[i]["verdict"], both[i]["verdict"]) << "frame " << i << " at " << both[i]["t"];
    EXPECT_EQ(frames[i]["reason"], both[i]["reason"]) << "frame " << i << " at " << both[i]["t"];
    EXPECT_NEAR(frames[i]["speed_scale"].get<double>(), both[i]["speed_scale"].get<double>(), speed_tolerance) << i;
  }
  EXPECT_GT(compared, 10U);
  // One camera: never blind while it sends.
  const double first = frames.front()["t"].get<double>() + cell.monitor.stale_timeout_s;
  std::size_t judged_alone = 0;
  for (const Json& e : watched) {
    const double t = e["t"].get<double>();
    if (t <= first || t > *end) continue;
    EXPECT_NE(e["reason"], "no data") << e["kind"] << " at " << t << " (camera " << silent << " silent from " << *silent_from << ")";
    if (e["kind"] == "frame" && t > *silent_from && e["accepted"] == true) ++judged_alone;
  }
  EXPECT_GT(judged_alone, 10U);
  const auto live_stop = first_collision_stop(watched);
  std::optional<double> run_contact;
  for (const Json& e : both)
    if (!run_contact && e["verdict"] == "stop" && e["reason"] == "collision predicted") run_contact = e["collision"]["t"].get<double>();
  ASSERT_TRUE(run_contact.has_value());
  ASSERT_TRUE(live_stop.has_value());
  EXPECT_LT(*live_stop, *run_contact) << "stopped at " << *live_stop << ", after the contact run predicted at " << *run_contact;
  ::testing::Test::RecordProperty("first_stop_after_runs_s", std::to_string(*live_stop - *first_collision_stop(run)));
}

// A figure of a program's summary: the number after `label` (0 when absent).
inline std::uint64_t figure_after(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  return at == std::string::npos ? 0 : std::stoull(text.substr(at + label.size()));
}

// The oracle's scenario for camera 1 behind a link of 20 ms delay: the two-camera scenario with
// camera 1's frames arriving 20 ms late (human.cameras[1].latency), in the same order (camera 1
// captures 9 ms after camera 0, so a 20 ms late frame still arrives between the same two of camera
// 0's); written into `dir`, its data path made absolute.
inline std::filesystem::path late_camera_scenario(const std::filesystem::path& dir) {
  return edited_copy(kTwoCameras, dir / "late-camera.yaml", {{"start_offset: 0.009, seed: 2}", "start_offset: 0.009, latency: 0.02, seed: 2}"}});
}

// Camera 1 through a lossy link, against run with camera 1 as late as the link made it. A frame judged at its own time (found in run's events there) has
// run's verdict and reason but for at most a share kLossyMismatch (a lost frame leaves the
// estimate a measurement short). A frame held back past a later one — by the loaded machine (8 ms
// of slack before camera 0's next frame), or over reliable DDS behind the repair of a lost message
// — is judged at the newest frame's cycle time, after that frame, with a measurement older than it:
// it is found at that cycle, and its verdict is recorded beside run's there, not required equal
// (it was seen less cautious: clear where run said slow, in 1 of 3 runs across hosts; docs/DESIGN.md,
// "A camera link's delay and loss"). Nearly every frame watch judged (1 − kLossyMismatch) is found
// at one of the two; the first stop is within one camera period of run's; the watchdog is never
// blind while both send.
inline constexpr double kLossyMismatch = 0.05;
inline void expect_right_through_a_lossy_link(const std::vector<Json>& watched, const std::vector<Json>& run) {
  std::map<std::pair<std::uint32_t, double>, const Json*> by_frame;  // (camera, t) → run's event
  std::map<double, const Json*> by_cycle;                            // t → run's event
  for (const Json& e : run) {
    if (e["kind"] != "frame") continue;
    by_frame[{e["camera"].get<std::uint32_t>(), e["t"].get<double>()}] = &e;
    by_cycle[e["t"].get<double>()] = &e;
  }
  const auto caution = [](const Json& e) { return e["verdict"] == "stop" ? 2 : e["verdict"] == "slow" ? 1 : 0; };
  std::size_t matched = 0, differ = 0, held_back = 0, held_back_less_cautious = 0;
  const std::vector<Json> judged = frames_of(watched);
  for (const Json& e : judged) {
    // The stamps pass through seconds since 1970 (about 1e-7 s off); frames are 9 ms apart.
    const std::uint32_t camera = e["camera"].get<std::uint32_t>();
    const double t = e["t"].get<double>();
    const auto it = by_frame.lower_bound({camera, t - 1e-5});
    if (it != by_frame.end() && it->first.first == camera && it->first.second <= t + 1e-5) {
      ++matched;
      differ += (e["verdict"] != (*it->second)["verdict"] || e["reason"] != (*it->second)["reason"]) ? 1 : 0;
      continue;
    }
    const auto cycle = by_cycle.lower_bound(t - 1e-5);
    if (cycle == by_cycle.end() || cycle->first > t + 1e-5) continue;  // not found
    ++held_back;
    held_back_less_cautious += caution(e) < caution(*cycle->second) ? 1 : 0;
  }
  EXPECT_GE(static_cast<double>(matched + held_back), (1.0 - kLossyMismatch) * static_cast<double>(judged.size()));
  EXPECT_LE(static_cast<double>(differ), kLossyMismatch * static_cast<double>(matched)) << differ << " of " << matched << " differ";
  ::testing::Test::RecordProperty("frames_compared", std::to_string(matched));
  ::testing::Test::RecordProperty("frames_differing", std::to_string(differ));
  ::testing::Test::RecordProperty("frames_held_back", std::to_string(held_back));
  ::testing::Test::RecordProperty("frames_held_back_less_cautious_than_run", std::to_string(held_back_less_cautious));
  const auto live_stop = first_collision_stop(watched);
  const auto run_stop = first_collision_stop(run);
  ASSERT_TRUE(run_stop.has_value());
  ASSERT_TRUE(live_stop.has_value());
  // Never later than run's by more than a camera period. Earlier by up to three: the frames the
  // link lost are in run's events and not in watch's, and with the estimator (the two-camera
  // cell) a lost frame leaves the next estimate less sure. Session 14, after the estimator's
  // rule that a joint less sure than the margin covers is placed where it was last seen
  // (docs/DESIGN.md 6.9): the UDP link across namespaces stopped at 1.333 s against run's
  // 1.407 s, every time (the loss is seeded); not yet traced frame by frame.
  EXPECT_LE(*live_stop - *run_stop, 1.0 / 27.0) << "first stop " << *live_stop << " against run's " << *run_stop;
  EXPECT_GE(*live_stop - *run_stop, -3.0 / 27.0) << "first stop " << *live_stop << " against run's " << *run_stop;
  const double first = frames_of(watched).front()["t"].get<double>() + 0.2;
  const double last = frames_of(watched).back()["t"].get<double>();
  for (const Json& e : watched) {
    const double t = e["t"].get<double>();
    if (t > first && t <= last) {
      EXPECT_NE(e["reason"], "no data") << e["kind"] << " at " << t;
    }
  }
}

// watch's events once the sender died: past the last frame's stale timeout never clear, and the
// first heartbeat after it says `no data`.
inline void expect_no_data_within_the_stale_timeout(const std::vector<Json>& events, const Cell& cell) {
  std::optional<double> last_frame;
  for (const Json& e : events)
    if (e["kind"] == "frame") last_frame = e["t"].get<double>();
  ASSERT_TRUE(last_frame.has_value());
  std::optional<double> no_data;
  for (const Json& e : events) {
    if (e["kind"] != "tick" || e["t"].get<double>() <= *last_frame) continue;
    // Within the stale timeout the last verdict holds; past it the watchdog is blind.
    if (e["t"].get<double>() > *last_frame + cell.monitor.stale_timeout_s) {
      EXPECT_NE(e["verdict"], "clear") << "blind but clear at " << e["t"];
    }
    if (!no_data && e["reason"] == "no data") no_data = e["t"].get<double>();
  }
  ASSERT_TRUE(no_data.has_value()) << "no `no data` after the sender died";
  // The first heartbeat after the stale timeout says it: ticks come one camera period apart.
  EXPECT_LE(*no_data - *last_frame, cell.monitor.stale_timeout_s + 2.0 * cell.heartbeat_period_s);
}

// What listen printed once the watchdog died: its own stop after the last verdict it heard, and
// no verdict after that.
inline void expect_stop_after_the_last_verdict(const std::string& heard) {
  const std::size_t last_verdict = heard.rfind("verdict seq=");
  ASSERT_NE(last_verdict, std::string::npos);
  const std::size_t stop = heard.find("stop speed_scale=0.000 reason=\"no verdict for", last_verdict);
  EXPECT_NE(stop, std::string::npos) << heard.substr(last_verdict);
  EXPECT_EQ(heard.find("verdict seq=", stop), std::string::npos) << "a verdict after the watchdog died";
}

// watch killed while play runs: listen says stop by itself after the last verdict it heard, and
// hears none after it.
inline void expect_listen_stops_when_watch_dies(LiveRun& live) {
  Program play({"play", kClear.string(), "--to", live.input}, live.dir / "play.out", live.dir / "play.err");
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  live.watch->signal(SIGKILL);
  (void)live.watch->wait();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // more than two heartbeats of 37 ms
  live.stop_listen();
  (void)play.wait();
  expect_stop_after_the_last_verdict(read_text(live.dir / "listen.out"));
}

}  // namespace sweepwatch::live_test
