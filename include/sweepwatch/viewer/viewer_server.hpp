#pragma once
/// \file
/// The live viewer's web server: serves its own page and script (bundled into the binary at
/// build time: nothing is read from disk, so no path can reach a file) and the live feed as JSON.
/// Binds 127.0.0.1 unless told otherwise. Runs on threads of its own.

#include <cstdint>
#include <memory>
#include <string>

#include "sweepwatch/core/value_range.hpp"
#include "sweepwatch/viewer/live_feed.hpp"

namespace sweepwatch::viewer {

/// What the server is and how much one client may hold of it. Every connection has a thread of
/// its own while it is open (a request waiting, being read or answered, or an idle keep-alive);
/// a connection beyond `threads`, or beyond `max_connections_per_client` from one address, is
/// closed at once (a best-effort 503 first) and counted. Out of range: std::invalid_argument
/// naming the field. docs/DESIGN.md, "Viewer hand-over" and README's viewer section.
/// The ranges of ViewerOptions' numbers: validate() and the CLI's options refuse outside them.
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

/// Connections since the server started.
struct ConnectionStats {
  std::uint64_t open = 0;                ///< being served now
  std::uint64_t accepted = 0;            ///< served (admitted under both bounds)
  std::uint64_t refused_per_client = 0;  ///< closed at once: the address held max_connections_per_client
  std::uint64_t refused_busy = 0;        ///< closed at once: all `threads` were serving connections
  std::uint64_t timed_out = 0;           ///< closed because a request was not read, or an answer not sent, in time
};

/// Routes: `/` (the page), `/viewer.js`, `/api/scene`, `/api/frame?after=V&run=R`,
/// `/api/history?from=S&run=R` (R: the scene's run id the page knows; another run's V and S do
/// not count). Any other path or method: 404 / 405; a malformed number: 400. A single byte range
/// is answered 206 with that range; a request for several ranges gets the whole body once (200),
/// as RFC 9110 §14.2 allows.
class ViewerServer {
 public:
  /// Binds and starts serving. Throws std::runtime_error naming host and port when it cannot
  /// bind, std::invalid_argument naming the field when an option is out of range.
  ViewerServer(const LiveFeed& feed, const ViewerOptions& options);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  [[nodiscard]] int port() const noexcept;
  [[nodiscard]] std::string url() const;
  /// Requests served so far.
  [[nodiscard]] std::uint64_t requests() const noexcept;
  [[nodiscard]] ConnectionStats connections() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Throws std::invalid_argument naming the first field of `options` out of its range.
void validate(const ViewerOptions& options);

/// The page (index.html) and script bundled into the binary.
std::string_view viewer_page() noexcept;
std::string_view viewer_script() noexcept;

}  // namespace sweepwatch::viewer
