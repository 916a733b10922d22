#include "sweepwatch/viewer/viewer_server.hpp"

#include <atomic>
#include <chrono>
#include <charconv>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <httplib.h>

#include "sweepwatch/viewer/scene_json.hpp"

// The page and its script, bundled at build time (web/, CMake's viewer_bundle): placed in the
// binary by the assembler, never read from disk.
#define SWEEPWATCH_EMBED(symbol, file)                                                                         \
  asm(".section .rodata\n.global " #symbol "\n.balign 16\n" #symbol ":\n.incbin \"" file "\"\n.global " #symbol \
      "_end\n" #symbol "_end:\n.byte 0\n.previous\n")
SWEEPWATCH_EMBED(sweepwatch_viewer_page, SWEEPWATCH_VIEWER_PAGE);
SWEEPWATCH_EMBED(sweepwatch_viewer_script, SWEEPWATCH_VIEWER_SCRIPT);
extern "C" const char sweepwatch_viewer_page[], sweepwatch_viewer_page_end[];
extern "C" const char sweepwatch_viewer_script[], sweepwatch_viewer_script_end[];

namespace sweepwatch::viewer {

std::string_view viewer_page() noexcept {
  return {sweepwatch_viewer_page, static_cast<std::size_t>(sweepwatch_viewer_page_end - sweepwatch_viewer_page)};
}

std::string_view viewer_script() noexcept {
  return {sweepwatch_viewer_script, static_cast<std::size_t>(sweepwatch_viewer_script_end - sweepwatch_viewer_script)};
}

namespace {

// Unsigned query parameter, 0 when absent. When present but not a number: false, with the 400
// answer written into `res`.
bool unsigned_param(const httplib::Request& req, httplib::Response& res, const char* name, std::uint64_t& value) {
  value = 0;
  if (!req.has_param(name)) return true;
  const std::string s = req.get_param_value(name);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size()) return true;
  res.status = 400;
  res.set_content(std::string(name) + ": not an unsigned integer\n", "text/plain");
  return false;
}

}  // namespace

struct ViewerServer::Impl {
  const LiveFeed& feed;
  std::string host;
  std::string scene;  // JSON, made once
  httplib::Server server;
  std::thread thread;
  int port = 0;
  std::atomic<std::uint64_t> requests{0};
  std::atomic<bool> finished{false};  // the listening thread has returned
  // The newest frame as JSON, made once per version whoever asks first: many browsers cost the
  // feed one copy per snapshot, not one per request (copies hold the feed's lock, and a held
  // lock makes the monitor skip a hand-over).
  std::mutex frame_mutex;
  std::uint64_t frame_version = 0;
  std::shared_ptr<const std::string> frame_json;

  /// The newest frame's JSON and version (version 0: none yet).
  std::pair<std::uint64_t, std::shared_ptr<const std::string>> newest_frame() {
    feed.mark_watched();
    const std::lock_guard lock(frame_mutex);
    if (feed.version() > frame_version) {
      FrameSnapshot snap;
      if (const std::uint64_t v = feed.latest(frame_version, snap); v != 0) {
        frame_json = std::make_shared<const std::string>(snapshot_json(snap, v, feed.scene().run_id));
        frame_version = v;
      }
    }
    return {frame_version, frame_json};
  }

  Impl(const LiveFeed& f, const std::string& h) : feed(f), host(h), scene(scene_json(f.scene())) {}
};

ViewerServer::ViewerServer(const LiveFeed& feed, const ViewerOptions& options) : impl_(std::make_unique<Impl>(feed, options.host)) {
  httplib::Server& s = impl_->server;
  Impl* impl = impl_.get();
  // SO_REUSEADDR only: cpp-httplib's default SO_REUSEPORT would let a second sweepwatch bind the
  // same port and the kernel split the browser's requests between two different runs.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.set_default_headers({{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"}});
  s.set_keep_alive_timeout(2);
  s.set_read_timeout(5, 0);
  s.set_write_timeout(5, 0);
  s.set_payload_max_length(1024);
  s.set_pre_routing_handler([impl](const httplib::Request& req, httplib::Response& res) {
    impl->requests.fetch_add(1, std::memory_order_relaxed);
    if (req.method == "GET" || req.method == "HEAD") return httplib::Server::HandlerResponse::Unhandled;
    res.status = 405;
    res.set_header("Allow", "GET, HEAD");
    res.set_content("method not allowed\n", "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  });
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.status == 404) res.set_content("not found\n", "text/plain");
  });
  const auto page = [](const httplib::Request&, httplib::Response& res) {
    const std::string_view p = viewer_page();
    res.set_content(p.data(), p.size(), "text/html; charset=utf-8");
  };
  s.Get("/", page);
  s.Get("/index.html", page);
  s.Get("/viewer.js", [](const httplib::Request&, httplib::Response& res) {
    const std::string_view js = viewer_script();
    res.set_content(js.data(), js.size(), "text/javascript; charset=utf-8");
  });
  s.Get("/api/scene", [impl](const httplib::Request&, httplib::Response& res) { res.set_content(impl->scene, "application/json"); });
  s.Get("/api/frame", [impl](const httplib::Request& req, httplib::Response& res) {
    std::uint64_t after = 0, run = 0;
    if (!unsigned_param(req, res, "after", after) || !unsigned_param(req, res, "run", run)) return;
    if (run != 0 && run != impl->feed.scene().run_id) after = 0;  // the page knew another run: everything is new
    const auto [version, json] = impl->newest_frame();
    if (version <= after) {
      res.status = 204;
      return;
    }
    res.set_content(*json, "application/json");
  });
  s.Get("/api/history", [impl](const httplib::Request& req, httplib::Response& res) {
    std::uint64_t from = 0, run = 0;
    if (!unsigned_param(req, res, "from", from) || !unsigned_param(req, res, "run", run)) return;
    if (run != 0 && run != impl->feed.scene().run_id) from = 0;
    std::vector<HistoryRecord> rows;
    impl->feed.history(from, rows);
    res.set_content(history_json(rows), "application/json");
  });

  if (options.port == 0) {
    impl_->port = s.bind_to_any_port(options.host);
  } else {
    impl_->port = s.bind_to_port(options.host, options.port) ? options.port : -1;
  }
  if (impl_->port <= 0)
    throw std::runtime_error("viewer: cannot listen on " + options.host + ":" + std::to_string(options.port) +
                             " (address in use, or not an address of this machine)");
  impl_->thread = std::thread([impl] {
    impl->server.listen_after_bind();
    impl->finished = true;
  });
  // httplib's stop() does nothing before the listening loop has begun: a server stopped right
  // after it started would never end. Wait for the loop (it starts within microseconds).
  while (!impl_->server.is_running() && !impl_->finished) std::this_thread::sleep_for(std::chrono::microseconds(100));
  if (impl_->finished) {
    impl_->thread.join();
    throw std::runtime_error("viewer: the server on " + options.host + ":" + std::to_string(impl_->port) + " stopped at once");
  }
}

ViewerServer::~ViewerServer() {
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int ViewerServer::port() const noexcept { return impl_->port; }

std::string ViewerServer::url() const {
  const bool v6 = impl_->host.find(':') != std::string::npos;
  std::string u = "http://";
  if (v6) u += '[';
  u += impl_->host;
  if (v6) u += ']';
  u += ':';
  u += std::to_string(impl_->port);
  u += '/';
  return u;
}

std::uint64_t ViewerServer::requests() const noexcept { return impl_->requests.load(std::memory_order_relaxed); }

}  // namespace sweepwatch::viewer
