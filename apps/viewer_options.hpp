#pragma once
// The live viewer's options, for `run`, `demo` and `watch` alike.

#include <optional>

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

/// The server's options on a command line, to tell which were given.
struct ViewerServerFlags {
  CLI::Option* host = nullptr;
  CLI::Option* port = nullptr;
  CLI::Option* read_timeout = nullptr;
  CLI::Option* write_timeout = nullptr;
  CLI::Option* idle_timeout = nullptr;
  CLI::Option* max_per_client = nullptr;
  CLI::Option* threads = nullptr;
};

/// Registers --viewer-host, --viewer-port and the server's limits (--viewer-read-timeout,
/// --viewer-write-timeout, --viewer-idle-timeout, --viewer-max-per-client, --viewer-threads) on
/// `command`, each written into `server`.
ViewerServerFlags add_viewer_server_options(CLI::App& command, viewer::ViewerOptions& server);

/// Registers --viewer, the server's options and --viewer-hold on `command` (`run`, `demo`).
void add_viewer_options(CLI::App& command, ViewerArgs& args);

/// `watch`'s viewer: the cell file's (`viewer:`), or with --viewer the defaults when the cell
/// names none; each server option given on the command line overrides the cell's.
struct CellViewerArgs {
  bool enabled = false;
  viewer::ViewerOptions given;
  ViewerServerFlags flags;
};

/// Registers --viewer and the server's options (no --viewer-hold: `watch` serves while it runs).
void add_cell_viewer_options(CLI::App& command, CellViewerArgs& args);

/// The viewer to serve for a cell whose file names `cell` (none: no `viewer` section), after the
/// command line: none when neither asks for one.
std::optional<ViewerArgs> cell_viewer(const CellViewerArgs& args, const std::optional<viewer::ViewerOptions>& cell);

}  // namespace sweepwatch::app
