#pragma once
// What `tc qdisc … netem delay D loss P` does to one direction of a link, in user space, for the
// test helpers lossy_relay (UDP datagrams on loopback) and lossy_wire (Ethernet frames between two
// interfaces): this kernel has no netem qdisc ("Specified qdisc kind is unknown"). Each unit
// offered (a datagram, a frame) is dropped with probability P — a seeded Bernoulli draw,
// independent per unit, so the same seed drops the same units of the same stream — or else waits
// D and is then handed on, in the order it came. Bounded: at most `max_queued` wait (more are
// dropped and counted as overflow). Also here: the options both helpers take, and SIGTERM/SIGINT
// as the way to stop them.
//
// Emulated: a constant one-way delay, independent loss. Not emulated: jitter (beyond the machine's
// own scheduling), reordering, bursts of loss, duplication, corruption, a bandwidth limit.

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <random>
#include <span>
#include <string>

namespace sweepwatch::lossy_link {

using Clock = std::chrono::steady_clock;

// The delay, the loss and the bounds, as both helpers take them.
struct LinkOptions {
  double delay_s = 0.02;
  double loss = 0.05;
  std::uint64_t seed = 1;
  double seconds = 30.0;
  std::size_t max_queued = 4096;

  /// Takes `--delay`, `--loss`, `--seed`, `--seconds` or `--max-queued` VALUE; false for another key.
  bool take(const std::string& key, const char* value) {
    if (key == "--delay") {
      delay_s = std::atof(value);
    } else if (key == "--loss") {
      loss = std::atof(value);
    } else if (key == "--seed") {
      seed = std::strtoull(value, nullptr, 10);
    } else if (key == "--seconds") {
      seconds = std::atof(value);
    } else if (key == "--max-queued") {
      max_queued = std::strtoull(value, nullptr, 10);
    } else {
      return false;
    }
    return true;
  }
  [[nodiscard]] bool valid() const {
    return delay_s >= 0.0 && delay_s <= 1.0 && loss >= 0.0 && loss <= 1.0 && seconds > 0.0 && seconds <= 600.0 && max_queued > 0 &&
           max_queued <= 65536;
  }
  static constexpr const char* kUsage = "[--delay 0.02] [--loss 0.05] [--seed 1] [--seconds 30] [--max-queued 4096]";
};

// What one direction did.
struct LinkCounts {
  std::uint64_t received = 0;
  std::uint64_t dropped = 0;   // by the loss draw
  std::uint64_t overflow = 0;  // the queue was full
  std::uint64_t forwarded = 0;
  std::uint64_t failed = 0;  // the send on the far side failed
};

// One direction: the loss draw and the delay line.
class DelayLine {
 public:
  DelayLine(double delay_s, double loss, std::uint64_t seed, std::size_t max_queued)
      : delay_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay_s))),
        random_(seed),
        lost_(loss),
        max_queued_(max_queued) {}

  /// A unit arrived at `now`: dropped by the draw, dropped for a full queue, or queued until now + delay.
  void offer(std::span<const char> bytes, Clock::time_point now) {
    ++counts_.received;
    if (lost_(random_)) {
      ++counts_.dropped;
    } else if (queue_.size() >= max_queued_) {
      ++counts_.overflow;
    } else {
      queue_.push_back({now + delay_, std::string(bytes.data(), bytes.size())});
    }
  }
  /// Hands every unit due by `now` to `send` (bytes → true when sent), oldest first.
  template <typename Send>
  void send_due(Clock::time_point now, Send&& send) {
    while (!queue_.empty() && queue_.front().due <= now) {
      ++(send(std::span<const char>(queue_.front().bytes)) ? counts_.forwarded : counts_.failed);
      queue_.pop_front();
    }
  }
  /// Seconds from `now` until the next unit falls due, at most `limit_s`.
  [[nodiscard]] double wait_s(Clock::time_point now, double limit_s) const {
    if (queue_.empty()) return limit_s;
    return std::clamp(std::chrono::duration<double>(queue_.front().due - now).count(), 0.0, limit_s);
  }
  [[nodiscard]] const LinkCounts& counts() const { return counts_; }
  [[nodiscard]] std::size_t queued() const { return queue_.size(); }
  /// "received R, dropped D, overflow O, forwarded F, failed X, left queued Q" (the tests read it).
  [[nodiscard]] std::string summary() const {
    return "received " + std::to_string(counts_.received) + ", dropped " + std::to_string(counts_.dropped) + ", overflow " +
           std::to_string(counts_.overflow) + ", forwarded " + std::to_string(counts_.forwarded) + ", failed " +
           std::to_string(counts_.failed) + ", left queued " + std::to_string(queue_.size());
  }

 private:
  struct Queued {
    Clock::time_point due;
    std::string bytes;
  };
  Clock::duration delay_;
  std::mt19937_64 random_;
  std::bernoulli_distribution lost_;
  std::size_t max_queued_;
  std::deque<Queued> queue_;
  LinkCounts counts_;
};

// SIGTERM or SIGINT asks a helper to stop (it then prints its counts).
inline volatile sig_atomic_t g_stop_asked = 0;
inline void stop_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = [](int) { g_stop_asked = 1; };
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}
/// Until a signal asked to stop or `options.seconds` from `started` passed.
[[nodiscard]] inline bool keep_running(const LinkOptions& options, Clock::time_point started) {
  return g_stop_asked == 0 && std::chrono::duration<double>(Clock::now() - started).count() < options.seconds;
}

}  // namespace sweepwatch::lossy_link
