// lossy_relay — a test helper, not a product feature: what `tc qdisc … netem delay 20ms loss 5%`
// would do to one camera's UDP link, done in user space because this kernel has no netem qdisc
// ("Specified qdisc kind is unknown"). It receives datagrams on one address and sends each on to
// another after a fixed delay, dropping a share of them at random (seeded: the same seed drops the
// same datagrams of the same stream). Bounded: at most --max-queued datagrams wait (more are
// dropped and counted as overflow), it stops after --seconds or at SIGTERM/SIGINT, and prints
// what it did.
//
//   lossy_relay --listen 127.0.0.1:17502 --to 127.0.0.1:17500 --delay 0.02 --loss 0.05 --seed 1 --seconds 30
//
// Emulated: a constant one-way delay and independent (Bernoulli) loss per datagram, on the path of
// the datagrams sent to --listen only. Not emulated: jitter, reordering, bursts of loss,
// duplication, bandwidth limits, and anything on the way back (the relay's sends come from its own
// address, so the receiver sees the relay as the sender).

#include <signal.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <random>
#include <string>
#include <thread>

#include "sweepwatch/net/udp_endpoint.hpp"
#include "sweepwatch/net/udp_socket.hpp"

namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

using Clock = std::chrono::steady_clock;

struct Queued {
  Clock::time_point due;
  std::string bytes;
};

struct Options {
  sweepwatch::UdpEndpoint listen{0x7F000001, 0};
  sweepwatch::UdpEndpoint to{0x7F000001, 0};
  double delay_s = 0.02;
  double loss = 0.05;
  std::uint64_t seed = 1;
  double seconds = 30.0;
  std::size_t max_queued = 4096;
};

bool endpoint(const char* text, sweepwatch::UdpEndpoint& out) {
  std::string problem;
  return sweepwatch::parse_udp_endpoint(std::string("udp://") + text, out, problem);
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--listen") {
      if (!endpoint(value, o.listen)) return false;
    } else if (key == "--to") {
      if (!endpoint(value, o.to)) return false;
    } else if (key == "--delay") {
      o.delay_s = std::atof(value);
    } else if (key == "--loss") {
      o.loss = std::atof(value);
    } else if (key == "--seed") {
      o.seed = std::strtoull(value, nullptr, 10);
    } else if (key == "--seconds") {
      o.seconds = std::atof(value);
    } else if (key == "--max-queued") {
      o.max_queued = std::strtoull(value, nullptr, 10);
    } else {
      return false;
    }
  }
  return argc % 2 == 1 && o.listen.port != 0 && o.to.port != 0 && o.delay_s >= 0.0 && o.delay_s <= 1.0 && o.loss >= 0.0 &&
         o.loss <= 1.0 && o.seconds > 0.0 && o.seconds <= 600.0 && o.max_queued > 0 && o.max_queued <= 65536;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: lossy_relay --listen ADDR:PORT --to ADDR:PORT [--delay 0.02] [--loss 0.05] [--seed 1] [--seconds 30] "
                 "[--max-queued 4096]\n");
    return 2;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  const sweepwatch::UdpSocket in(o.listen);
  const sweepwatch::UdpSocket out(sweepwatch::UdpEndpoint{o.listen.address, 0});
  std::mt19937_64 random(o.seed);
  std::bernoulli_distribution lost(o.loss);
  std::deque<Queued> queue;
  std::array<char, 65536> buffer{};
  std::uint64_t received = 0, dropped = 0, overflow = 0, forwarded = 0, failed = 0;
  std::fprintf(stderr, "relaying %s -> %s, delay %.3f s, loss %.3f, seed %llu\n", sweepwatch::to_string(o.listen).c_str(),
               sweepwatch::to_string(o.to).c_str(), o.delay_s, o.loss, static_cast<unsigned long long>(o.seed));
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds));
  while (g_stop == 0 && Clock::now() < end) {
    // Send what is due, then wait for the next datagram until the next one falls due (≤ 5 ms).
    const auto now = Clock::now();
    while (!queue.empty() && queue.front().due <= now) {
      ++(out.send_to(queue.front().bytes, o.to) == sweepwatch::SendStatus::Sent ? forwarded : failed);
      queue.pop_front();
    }
    double wait_s = 0.005;
    if (!queue.empty()) wait_s = std::min(wait_s, std::max(0.0, std::chrono::duration<double>(queue.front().due - now).count()));
    if (!in.wait_readable(wait_s)) continue;
    std::size_t size = 0;
    sweepwatch::UdpEndpoint sender;
    while (in.receive(buffer, size, sender) == sweepwatch::ReceiveStatus::Datagram) {
      ++received;
      if (lost(random)) {
        ++dropped;
      } else if (queue.size() >= o.max_queued) {
        ++overflow;
      } else {
        queue.push_back({Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.delay_s)),
                         std::string(buffer.data(), size)});
      }
    }
  }
  std::printf("received %llu, dropped %llu, overflow %llu, forwarded %llu, failed %llu, left queued %zu\n",
              static_cast<unsigned long long>(received), static_cast<unsigned long long>(dropped),
              static_cast<unsigned long long>(overflow), static_cast<unsigned long long>(forwarded),
              static_cast<unsigned long long>(failed), queue.size());
  return 0;
}
