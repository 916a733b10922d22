// lossy_relay — a test helper, not a product feature: what `tc qdisc … netem delay 20ms loss 5%`
// would do to one camera's UDP link, done in user space because this kernel has no netem qdisc
// ("Specified qdisc kind is unknown"). It receives datagrams on one address and sends each on to
// another through the delay line of lossy_link.hpp (a fixed delay, a seeded independent loss: the
// same seed drops the same datagrams of the same stream). Bounded: at most --max-queued datagrams
// wait (more are dropped and counted as overflow), it stops after --seconds or at SIGTERM/SIGINT,
// and prints what it did.
//
//   lossy_relay --listen 127.0.0.1:17502 --to 127.0.0.1:17500 --delay 0.02 --loss 0.05 --seed 1 --seconds 30
//
// Emulated: lossy_link.hpp's delay and loss, on the path of the datagrams sent to --listen only.
// Not emulated: what lossy_link.hpp lists, and anything on the way back (the relay's sends come
// from its own address, so the receiver sees the relay as the sender). lossy_wire does the same
// to every Ethernet frame of a link, both ways.

#include <array>
#include <cstdio>
#include <string>

#include "lossy_link.hpp"
#include "sweepwatch/net/udp_endpoint.hpp"
#include "sweepwatch/net/udp_socket.hpp"

namespace {

using namespace sweepwatch::lossy_link;

struct Options {
  sweepwatch::UdpEndpoint listen{0x7F000001, 0};
  sweepwatch::UdpEndpoint to{0x7F000001, 0};
  LinkOptions link;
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
    } else if (!o.link.take(key, value)) {
      return false;
    }
  }
  return argc % 2 == 1 && o.listen.port != 0 && o.to.port != 0 && o.link.valid();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: lossy_relay --listen ADDR:PORT --to ADDR:PORT %s\n", LinkOptions::kUsage);
    return 2;
  }
  stop_on_signals();
  const sweepwatch::UdpSocket in(o.listen);
  const sweepwatch::UdpSocket out(sweepwatch::UdpEndpoint{o.listen.address, 0});
  DelayLine line(o.link.delay_s, o.link.loss, o.link.seed, o.link.max_queued);
  std::array<char, 65536> buffer{};
  std::fprintf(stderr, "relaying %s -> %s, delay %.3f s, loss %.3f, seed %llu\n", sweepwatch::to_string(o.listen).c_str(),
               sweepwatch::to_string(o.to).c_str(), o.link.delay_s, o.link.loss, static_cast<unsigned long long>(o.link.seed));
  const auto started = Clock::now();
  const auto send = [&](std::span<const char> bytes) {
    return out.send_to(std::string_view(bytes.data(), bytes.size()), o.to) == sweepwatch::SendStatus::Sent;
  };
  while (keep_running(o.link, started)) {
    // Send what is due, then wait for the next datagram until the next one falls due (≤ 5 ms).
    line.send_due(Clock::now(), send);
    if (!in.wait_readable(line.wait_s(Clock::now(), 0.005))) continue;
    std::size_t size = 0;
    sweepwatch::UdpEndpoint sender;
    while (in.receive(buffer, size, sender) == sweepwatch::ReceiveStatus::Datagram) line.offer({buffer.data(), size}, Clock::now());
  }
  std::printf("%s\n", line.summary().c_str());
  return 0;
}
