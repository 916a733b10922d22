#pragma once
// The live viewer's options, for `run` and `demo` alike.

#include <CLI/CLI.hpp>

#include "sweepwatch/viewer/viewer_server.hpp"

namespace sweepwatch::app {

/// The live viewer (`--viewer`): served while the replay runs, and `hold_s` after it ends
/// (negative: until interrupted).
struct ViewerArgs {
  bool enabled = false;
  viewer::ViewerOptions server;  ///< address, port, timeouts and connection bounds
  double hold_s = -1.0;
};

/// Registers --viewer, --viewer-host, --viewer-port, --viewer-hold and the server's limits
/// (--viewer-read-timeout, --viewer-write-timeout, --viewer-idle-timeout,
/// --viewer-max-per-client, --viewer-threads) on `command`.
void add_viewer_options(CLI::App& command, ViewerArgs& args);

}  // namespace sweepwatch::app
