#pragma once
// Where a robot-side program hears the cell's verdicts (`listen`, `play --robot-follows`): the
// endpoint's UDP socket or DDS reader.

#include <memory>
#include <string>

#include "dds_options.hpp"
#include "sweepwatch/live/live_transport.hpp"
#include "sweepwatch/net/live_endpoint.hpp"

namespace sweepwatch::app {

/// Opens `text` (udp://ADDR:PORT, dds or dds:DOMAIN) as given with `option`; `bound` is the
/// endpoint as opened (a UDP port 0 replaced by the one bound). Throws InputError naming the
/// option for an endpoint that does not parse.
std::unique_ptr<VerdictInput> open_verdict_input(const std::string& text, const char* option, const DdsNetworkArgs& dds, LiveEndpoint& bound);

}  // namespace sweepwatch::app
