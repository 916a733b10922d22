#include "dds_options.hpp"

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/net/udp_endpoint.hpp"

namespace sweepwatch::app {
namespace {

std::uint32_t address_option(const std::string& text, const char* option) {
  std::uint32_t address = 0;
  if (!parse_ipv4(text, address)) throw InputError(text, 0, option, "expected an IPv4 address");
  return address;
}

}  // namespace

void DdsNetworkArgs::add_to(CLI::App& command) {
  command.add_option("--dds-interface", interface_address, "over DDS: the one IPv4 interface to send and listen on")
      ->capture_default_str();
  command.add_option("--dds-peer", peers, "over DDS: where discovery looks for the other participants (IPv4, repeatable; default the interface)");
}

DdsNetwork DdsNetworkArgs::network() const {
  DdsNetwork n;
  n.interface_address = address_option(interface_address, "--dds-interface");
  for (const std::string& p : peers) n.peers.push_back(address_option(p, "--dds-peer"));
  return n;
}

}  // namespace sweepwatch::app
