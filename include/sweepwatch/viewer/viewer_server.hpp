#pragma once
/// \file
/// The live viewer's web server: serves its own page and script (bundled into the binary at
/// build time: nothing is read from disk, so no path can reach a file) and the live feed as JSON.
/// Binds 127.0.0.1 unless told otherwise. Runs on threads of its own.

#include <cstdint>
#include <memory>
#include <string>

#include "sweepwatch/net/viewer_options.hpp"  // ViewerOptions and its ranges
#include "sweepwatch/viewer/live_feed.hpp"

namespace sweepwatch::viewer {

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
