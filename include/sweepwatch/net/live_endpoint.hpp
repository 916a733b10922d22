#pragma once
/// \file
/// Where a live cell's messages travel, as the cell file and the commands write it: a UDP
/// address `udp://ADDR:PORT` (JSON datagrams), or a DDS domain `dds` / `dds:DOMAIN` (Fast DDS
/// with ROS 2's topic and type names; the domain id 0 when not given).

#include <cstdint>
#include <string>
#include <string_view>

#include "sweepwatch/net/udp_endpoint.hpp"

namespace sweepwatch {

enum class LiveTransport : std::uint8_t { Udp, Dds };

/// The largest DDS domain id whose RTPS ports (7400 + 250 * domain + ...) fit in 16 bits.
inline constexpr std::uint32_t kMaxDdsDomain = 232;

struct LiveEndpoint {
  LiveTransport transport = LiveTransport::Udp;
  UdpEndpoint udp{};             ///< with transport Udp
  std::uint32_t dds_domain = 0;  ///< with transport Dds

  friend bool operator==(const LiveEndpoint&, const LiveEndpoint&) = default;
};

/// `udp://ADDR:PORT`, `dds` or `dds:DOMAIN` (0–kMaxDdsDomain) into `out`; false with `problem`
/// saying what is wrong otherwise.
[[nodiscard]] bool parse_live_endpoint(std::string_view text, LiveEndpoint& out, std::string& problem);

/// `udp://ADDR:PORT` or `dds:DOMAIN`.
std::string to_string(const LiveEndpoint& endpoint);

}  // namespace sweepwatch
