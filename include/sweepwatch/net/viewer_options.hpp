#pragma once
/// \file
/// The live viewer's server settings: the address it binds and how much one client may hold of
/// it. Plain data below the viewer's module so that a live cell file (`viewer:`) can name them;
/// the server itself is sweepwatch/viewer/viewer_server.hpp.

#include <string>

#include "sweepwatch/core/value_range.hpp"

namespace sweepwatch::viewer {

/// What the server is and how much one client may hold of it. Every connection has a thread of
/// its own while it is open (a request waiting, being read or answered, or an idle keep-alive);
/// a connection beyond `threads`, or beyond `max_connections_per_client` from one address, is
/// closed at once (a best-effort 503 first) and counted. Out of range: std::invalid_argument
/// naming the field. docs/DESIGN.md, "Viewer hand-over" and README's viewer section.
/// The ranges of ViewerOptions' numbers: validate(), the CLI's options and the cell file refuse
/// outside them.
inline constexpr ValueRange kViewerPortRange{0.0, 65535.0, ""};
inline constexpr ValueRange kViewerTimeoutRange{0.05, 300.0, "s"};
inline constexpr ValueRange kViewerConnectionsPerClientRange{1.0, 256.0, ""};
inline constexpr ValueRange kViewerThreadsRange{2.0, 256.0, ""};

struct ViewerOptions {
  std::string host = "127.0.0.1";  ///< address to bind; another address exposes the viewer beyond this machine
  int port = 8765;                 ///< TCP port; 0 picks a free one (see ViewerServer::port())
  /// A request (line, headers, body) must have arrived this long after its first byte, however
  /// slowly it trickles in; otherwise the connection is closed. [0.05, 300] s.
  double read_timeout_s = 5.0;
  /// An answer must have been sent this long after its first byte (a client that does not read
  /// is let go). [0.05, 300] s.
  double write_timeout_s = 10.0;
  /// A connection waiting for its first or next request is closed after this. [0.05, 300] s.
  double idle_timeout_s = 5.0;
  /// Connections one client address may hold at once (a browser opens up to 6). [1, 256].
  int max_connections_per_client = 16;
  /// Connections served at once, one thread each, made when the server starts. [2, 256].
  int threads = 64;
};

}  // namespace sweepwatch::viewer
