#pragma once
/// \file
/// The live viewer's web server: serves its own page and script (bundled into the binary at
/// build time: nothing is read from disk, so no path can reach a file) and the live feed as JSON.
/// Binds 127.0.0.1 unless told otherwise. Runs on threads of its own.

#include <cstdint>
#include <memory>
#include <string>

#include "sweepwatch/viewer/live_feed.hpp"

namespace sweepwatch::viewer {

struct ViewerOptions {
  std::string host = "127.0.0.1";  ///< address to bind; another address exposes the viewer beyond this machine
  int port = 8765;                 ///< TCP port; 0 picks a free one (see ViewerServer::port())
};

/// Routes: `/` (the page), `/viewer.js`, `/api/scene`, `/api/frame?after=V&run=R`,
/// `/api/history?from=S&run=R` (R: the scene's run id the page knows; another run's V and S do
/// not count). Any other path or method: 404 / 405; a malformed number: 400.
class ViewerServer {
 public:
  /// Binds and starts serving. Throws std::runtime_error naming host and port when it cannot bind.
  ViewerServer(const LiveFeed& feed, const ViewerOptions& options);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  [[nodiscard]] int port() const noexcept;
  [[nodiscard]] std::string url() const;
  /// Requests served so far.
  [[nodiscard]] std::uint64_t requests() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The page (index.html) and script bundled into the binary.
std::string_view viewer_page() noexcept;
std::string_view viewer_script() noexcept;

}  // namespace sweepwatch::viewer
