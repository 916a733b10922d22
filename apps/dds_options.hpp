#pragma once
// The DDS network options of `play` and `listen` (a cell file's `dds:` section for `watch`):
// the one interface their participant uses (default loopback) and the discovery peers.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sweepwatch/net/dds_network.hpp"

namespace sweepwatch::app {

struct DdsNetworkArgs {
  std::string interface_address = "127.0.0.1";
  std::vector<std::string> peers;

  /// Registers --dds-interface and --dds-peer on `command`.
  void add_to(CLI::App& command);
  /// The network; throws InputError naming the option for an address that is not IPv4.
  [[nodiscard]] DdsNetwork network() const;
};

}  // namespace sweepwatch::app
