#pragma once
/// \file
/// Which network a live cell's DDS participants use (the cell file's `dds:` section, README
/// "Live cell"). Loopback unless the file names another interface: a participant sends and
/// listens on this one IPv4 interface only, discovers its peers by unicast to `peers` (no
/// multicast), and ships no built-in transport besides.

#include <cstdint>
#include <vector>

namespace sweepwatch {

struct DdsNetwork {
  std::uint32_t interface_address = 0x7F000001;  ///< IPv4, host byte order (default 127.0.0.1)
  /// Hosts where discovery looks for other participants; empty: the interface itself.
  std::vector<std::uint32_t> peers;
};

}  // namespace sweepwatch
