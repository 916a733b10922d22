#include "viewer_options.hpp"

namespace sweepwatch::app {
namespace {

CLI::Range range(const ValueRange& r) { return CLI::Range(r.min, r.max); }

}  // namespace

void add_viewer_options(CLI::App& cmd, ViewerArgs& v) {
  viewer::ViewerOptions& s = v.server;
  cmd.add_flag("--viewer", v.enabled, "serve the live web viewer while the scenario runs");
  cmd.add_option("--viewer-host", s.host, "address the viewer binds (another than 127.0.0.1 exposes it beyond this machine)")
      ->capture_default_str();
  cmd.add_option("--viewer-port", s.port, "TCP port of the viewer (0: a free one, printed)")->check(range(viewer::kViewerPortRange))->capture_default_str();
  cmd.add_option("--viewer-hold", v.hold_s, "keep serving this many seconds after the run (negative: until interrupted)")
      ->capture_default_str();
  // The library's ranges (viewer_server.hpp); CLI11 refuses outside them with exit 2.
  cmd.add_option("--viewer-read-timeout", s.read_timeout_s, "seconds a request may take to arrive, however slowly it trickles in")
      ->check(range(viewer::kViewerTimeoutRange))
      ->capture_default_str();
  cmd.add_option("--viewer-write-timeout", s.write_timeout_s, "seconds an answer may take to be sent to a client")
      ->check(range(viewer::kViewerTimeoutRange))
      ->capture_default_str();
  cmd.add_option("--viewer-idle-timeout", s.idle_timeout_s, "seconds an idle connection is kept open for its next request")
      ->check(range(viewer::kViewerTimeoutRange))
      ->capture_default_str();
  cmd.add_option("--viewer-max-per-client", s.max_connections_per_client,
                 "connections one client address may hold at once; more are closed at once")
      ->check(range(viewer::kViewerConnectionsPerClientRange))
      ->capture_default_str();
  cmd.add_option("--viewer-threads", s.threads, "connections served at once, a thread each; more are closed at once")
      ->check(range(viewer::kViewerThreadsRange))
      ->capture_default_str();
}

}  // namespace sweepwatch::app
