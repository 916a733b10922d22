#include "viewer_options.hpp"

namespace sweepwatch::app {
namespace {

CLI::Range range(const ValueRange& r) { return CLI::Range(r.min, r.max); }

}  // namespace

ViewerServerFlags add_viewer_server_options(CLI::App& cmd, viewer::ViewerOptions& s) {
  ViewerServerFlags f;
  f.host = cmd.add_option("--viewer-host", s.host, "address the viewer binds (another than 127.0.0.1 exposes it beyond this machine)")
               ->capture_default_str();
  f.port = cmd.add_option("--viewer-port", s.port, "TCP port of the viewer (0: a free one, printed)")
               ->check(range(viewer::kViewerPortRange))
               ->capture_default_str();
  // The library's ranges (sweepwatch/net/viewer_options.hpp); CLI11 refuses outside them with exit 2.
  f.read_timeout = cmd.add_option("--viewer-read-timeout", s.read_timeout_s,
                                  "seconds a request may take to arrive, however slowly it trickles in")
                       ->check(range(viewer::kViewerTimeoutRange))
                       ->capture_default_str();
  f.write_timeout = cmd.add_option("--viewer-write-timeout", s.write_timeout_s, "seconds an answer may take to be sent to a client")
                        ->check(range(viewer::kViewerTimeoutRange))
                        ->capture_default_str();
  f.idle_timeout = cmd.add_option("--viewer-idle-timeout", s.idle_timeout_s, "seconds an idle connection is kept open for its next request")
                       ->check(range(viewer::kViewerTimeoutRange))
                       ->capture_default_str();
  f.max_per_client = cmd.add_option("--viewer-max-per-client", s.max_connections_per_client,
                                    "connections one client address may hold at once; more are closed at once")
                         ->check(range(viewer::kViewerConnectionsPerClientRange))
                         ->capture_default_str();
  f.threads = cmd.add_option("--viewer-threads", s.threads, "connections served at once, a thread each; more are closed at once")
                  ->check(range(viewer::kViewerThreadsRange))
                  ->capture_default_str();
  return f;
}

void add_viewer_options(CLI::App& cmd, ViewerArgs& v) {
  cmd.add_flag("--viewer", v.enabled, "serve the live web viewer while the scenario runs");
  (void)add_viewer_server_options(cmd, v.server);
  cmd.add_option("--viewer-hold", v.hold_s, "keep serving this many seconds after the run (negative: until interrupted)")
      ->capture_default_str();
}

void add_cell_viewer_options(CLI::App& cmd, CellViewerArgs& v) {
  cmd.add_flag("--viewer", v.enabled, "serve the live web viewer, with the defaults when the cell names none (the cell's `viewer:`)");
  v.flags = add_viewer_server_options(cmd, v.given);
}

std::optional<ViewerArgs> cell_viewer(const CellViewerArgs& a, const std::optional<viewer::ViewerOptions>& cell) {
  if (!cell && !a.enabled) return std::nullopt;
  ViewerArgs v;
  v.enabled = true;
  v.hold_s = 0.0;  // served while watch runs, not after
  if (cell) v.server = *cell;
  const viewer::ViewerOptions& g = a.given;
  const ViewerServerFlags& f = a.flags;
  if (f.host->count() > 0) v.server.host = g.host;
  if (f.port->count() > 0) v.server.port = g.port;
  if (f.read_timeout->count() > 0) v.server.read_timeout_s = g.read_timeout_s;
  if (f.write_timeout->count() > 0) v.server.write_timeout_s = g.write_timeout_s;
  if (f.idle_timeout->count() > 0) v.server.idle_timeout_s = g.idle_timeout_s;
  if (f.max_per_client->count() > 0) v.server.max_connections_per_client = g.max_connections_per_client;
  if (f.threads->count() > 0) v.server.threads = g.threads;
  return v;
}

}  // namespace sweepwatch::app
