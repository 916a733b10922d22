// lossy_wire — a test helper, not a product feature: what `tc qdisc … netem delay 20ms loss 5%`
// on both ends of a link would do to it, done in user space at the Ethernet level because this
// kernel has no netem qdisc ("Specified qdisc kind is unknown"). It joins two interfaces (in the
// test: a camera host's veth peer and a veth to the bridge, both in a "wire" namespace of their
// own) and hands every frame that arrives on one to the other through lossy_link.hpp's delay line
// (a fixed delay, a seeded independent loss: seed S one way, S + 1 the other), both ways: DDS
// data, DDS discovery, ARP, UDP alike. Bounded: at most --max-queued frames wait per direction
// (more are dropped and counted as overflow), a frame is at most 64 KiB (a larger one, cut short
// by the socket, is dropped and counted), it stops after --seconds or at SIGTERM/SIGINT and prints
// what it did per direction.
//
//   lossy_wire --between a b --delay 0.02 --loss 0.05 --seed 1 --seconds 60
//
// An AF_PACKET raw socket per interface, bound to it (ETH_P_ALL), the interface promiscuous while
// the socket is open, PACKET_IGNORE_OUTGOING (it never reads back what it sent itself), and
// PACKET_VNET_HDR: each frame comes with the kernel's offload note (a checksum left to the
// hardware, a segmentation offload's super-frame), which is handed back with the frame on the far
// side, so the frame leaves as the sender's stack made it (a veth leaves UDP checksums to be filled
// in; read raw, without the note, they would go out wrong and be dropped by the receiver).
//
// Emulated and not: lossy_link.hpp. A super-frame (TCP segmentation offload; not used by the live
// path, which is UDP) is delayed and lost whole, as netem does with it.

#include <arpa/inet.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "lossy_link.hpp"

namespace {

using namespace sweepwatch::lossy_link;

struct Options {
  std::array<std::string, 2> interfaces;
  LinkOptions link;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--between" && i + 2 < argc) {
      o.interfaces = {argv[i + 1], argv[i + 2]};
      ++i;
    } else if (i + 1 >= argc || !o.link.take(key, argv[i + 1])) {
      return false;
    }
  }
  return !o.interfaces[0].empty() && !o.interfaces[1].empty() && o.interfaces[0] != o.interfaces[1] && o.link.valid();
}

// A raw socket on one interface: every frame it receives (not the ones sent on it), with the
// offload note in front; -1 with a message on standard error when it cannot be made.
int open_port(const std::string& name) {
  const unsigned index = if_nametoindex(name.c_str());
  if (index == 0) {
    std::fprintf(stderr, "lossy_wire: no interface %s here\n", name.c_str());
    return -1;
  }
  const int fd = ::socket(AF_PACKET, SOCK_RAW | SOCK_CLOEXEC | SOCK_NONBLOCK, htons(ETH_P_ALL));
  if (fd < 0) {
    std::fprintf(stderr, "lossy_wire: AF_PACKET socket: %s (needs CAP_NET_RAW)\n", std::strerror(errno));
    return -1;
  }
  const int on = 1;
  sockaddr_ll at{};
  at.sll_family = AF_PACKET;
  at.sll_protocol = htons(ETH_P_ALL);
  at.sll_ifindex = static_cast<int>(index);
  packet_mreq promiscuous{};
  promiscuous.mr_ifindex = static_cast<int>(index);
  promiscuous.mr_type = PACKET_MR_PROMISC;
  const char* step = nullptr;
  if (::setsockopt(fd, SOL_PACKET, PACKET_VNET_HDR, &on, sizeof on) != 0) {
    step = "PACKET_VNET_HDR";
  } else if (::setsockopt(fd, SOL_PACKET, PACKET_IGNORE_OUTGOING, &on, sizeof on) != 0) {
    step = "PACKET_IGNORE_OUTGOING";
  } else if (::bind(fd, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    step = "bind";
  } else if (::setsockopt(fd, SOL_PACKET, PACKET_ADD_MEMBERSHIP, &promiscuous, sizeof promiscuous) != 0) {
    step = "PACKET_MR_PROMISC";
  }
  if (step != nullptr) {
    std::fprintf(stderr, "lossy_wire: %s on %s: %s\n", step, name.c_str(), std::strerror(errno));
    ::close(fd);
    return -1;
  }
  return fd;
}

// The offload note in front of each frame: struct virtio_net_hdr of <linux/virtio_net.h> (flags,
// gso_type, hdr_len, gso_size, csum_start, csum_offset: 10 bytes; that header does not compile as
// C++, a member is named `class`). What arrives larger than note and 64 KiB is cut short by the
// socket and dropped.
constexpr std::size_t kOffloadNoteBytes = 10;
constexpr std::size_t kMaxFrame = kOffloadNoteBytes + 65536;

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: lossy_wire --between INTERFACE INTERFACE %s\n", LinkOptions::kUsage);
    return 2;
  }
  stop_on_signals();
  const std::array<int, 2> ports{open_port(o.interfaces[0]), open_port(o.interfaces[1])};
  if (ports[0] < 0 || ports[1] < 0) return 1;
  // lines[d] carries what arrives on interfaces[d] to interfaces[1 - d].
  std::array<DelayLine, 2> lines{DelayLine(o.link.delay_s, o.link.loss, o.link.seed, o.link.max_queued),
                                 DelayLine(o.link.delay_s, o.link.loss, o.link.seed + 1, o.link.max_queued)};
  std::array<std::uint64_t, 2> truncated{};
  std::vector<char> buffer(kMaxFrame);
  std::fprintf(stderr, "wiring %s <-> %s, delay %.3f s, loss %.3f, seed %llu\n", o.interfaces[0].c_str(), o.interfaces[1].c_str(),
               o.link.delay_s, o.link.loss, static_cast<unsigned long long>(o.link.seed));
  const auto started = Clock::now();
  while (keep_running(o.link, started)) {
    for (int d = 0; d < 2; ++d)
      lines[d].send_due(Clock::now(), [&](std::span<const char> frame) {
        return ::send(ports[1 - d], frame.data(), frame.size(), 0) == static_cast<ssize_t>(frame.size());
      });
    // Wait for a frame until the next one falls due (≤ 5 ms).
    const double wait_s = std::min(lines[0].wait_s(Clock::now(), 0.005), lines[1].wait_s(Clock::now(), 0.005));
    std::array<pollfd, 2> ready{pollfd{ports[0], POLLIN, 0}, pollfd{ports[1], POLLIN, 0}};
    if (::poll(ready.data(), ready.size(), static_cast<int>(std::ceil(wait_s * 1e3))) <= 0) continue;
    for (int d = 0; d < 2; ++d) {
      if ((ready[d].revents & POLLIN) == 0) continue;
      for (int n = 0; n < 256; ++n) {  // what is there now (at most 256), then back to the sending
        const ssize_t size = ::recv(ports[d], buffer.data(), buffer.size(), MSG_TRUNC);
        if (size < 0) break;  // EAGAIN: nothing more
        if (static_cast<std::size_t>(size) > buffer.size()) {
          ++truncated[d];
          continue;
        }
        lines[d].offer({buffer.data(), static_cast<std::size_t>(size)}, Clock::now());
      }
    }
  }
  for (int d = 0; d < 2; ++d)
    std::printf("%s -> %s: %s, truncated %llu\n", o.interfaces[d].c_str(), o.interfaces[1 - d].c_str(), lines[d].summary().c_str(),
                static_cast<unsigned long long>(truncated[d]));
  ::close(ports[0]);
  ::close(ports[1]);
  return 0;
}
