#include "sweepwatch/net/live_endpoint.hpp"

#include <charconv>

namespace sweepwatch {

bool parse_live_endpoint(std::string_view text, LiveEndpoint& out, std::string& problem) {
  constexpr std::string_view dds = "dds";
  if (text.substr(0, dds.size()) != dds) {
    LiveEndpoint e;
    if (text.substr(0, 6) != "udp://") {
      problem = "expected udp://ADDR:PORT, dds or dds:DOMAIN";
      return false;
    }
    if (!parse_udp_endpoint(text, e.udp, problem)) return false;
    out = e;
    return true;
  }
  LiveEndpoint e;
  e.transport = LiveTransport::Dds;
  const std::string_view rest = text.substr(dds.size());
  if (!rest.empty()) {
    const std::string_view domain = rest.substr(1);
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(domain.data(), domain.data() + domain.size(), value);
    if (rest[0] != ':' || domain.empty() || ec != std::errc() || end != domain.data() + domain.size() || value > kMaxDdsDomain) {
      problem = "expected dds or dds:DOMAIN with DOMAIN in 0-" + std::to_string(kMaxDdsDomain);
      return false;
    }
    e.dds_domain = value;
  }
  out = e;
  return true;
}

std::string to_string(const LiveEndpoint& e) {
  return e.transport == LiveTransport::Udp ? to_string(e.udp) : "dds:" + std::to_string(e.dds_domain);
}

}  // namespace sweepwatch
