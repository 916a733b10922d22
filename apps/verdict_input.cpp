#include "verdict_input.hpp"

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/dds/dds_transport.hpp"
#include "sweepwatch/live/udp_transport.hpp"

namespace sweepwatch::app {

std::unique_ptr<VerdictInput> open_verdict_input(const std::string& text, const char* option, const DdsNetworkArgs& dds, LiveEndpoint& bound) {
  std::string problem;
  if (!parse_live_endpoint(text, bound, problem)) throw InputError(text, 0, option, problem);
  if (bound.transport == LiveTransport::Dds) return std::make_unique<DdsVerdictInput>(bound.dds_domain, dds.network());
  auto udp = std::make_unique<UdpVerdictInput>(bound.udp);
  bound.udp = udp->local();
  return udp;
}

}  // namespace sweepwatch::app
