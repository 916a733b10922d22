#include "viewer_options.hpp"

namespace sweepwatch::app {

void add_viewer_options(CLI::App& cmd, ViewerArgs& v) {
  cmd.add_flag("--viewer", v.enabled, "serve the live web viewer while the scenario runs");
  cmd.add_option("--viewer-host", v.host, "address the viewer binds (another than 127.0.0.1 exposes it beyond this machine)")
      ->capture_default_str();
  cmd.add_option("--viewer-port", v.port, "TCP port of the viewer (0: a free one, printed)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd.add_option("--viewer-hold", v.hold_s, "keep serving this many seconds after the run (negative: until interrupted)")
      ->capture_default_str();
}

}  // namespace sweepwatch::app
