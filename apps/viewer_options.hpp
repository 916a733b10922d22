#pragma once
// The live viewer's options, for `run` and `demo` alike.

#include <string>

#include <CLI/CLI.hpp>

namespace sweepwatch::app {

/// The live viewer (`--viewer`): served while the replay runs, and `hold_s` after it ends
/// (negative: until interrupted).
struct ViewerArgs {
  bool enabled = false;
  std::string host = "127.0.0.1";
  int port = 8765;
  double hold_s = -1.0;
};

/// Registers --viewer, --viewer-host, --viewer-port and --viewer-hold on `command`.
void add_viewer_options(CLI::App& command, ViewerArgs& args);

}  // namespace sweepwatch::app
