#include "sweepwatch/viewer/viewer_server.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <httplib.h>
#include <netdb.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include "sweepwatch/core/number_format.hpp"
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

// Bytes one request may bring (line, headers, body): the viewer takes GET and HEAD only, and
// cpp-httplib checks a line's length only once the whole line is in memory.
constexpr std::size_t kMaxRequestBytes = 64 * 1024;
// Requests on one connection before it is closed (cpp-httplib's default, 5, makes a polling
// page reconnect twice a second); idle_timeout_s bounds how long it is held between them.
constexpr std::size_t kKeepAliveMaxCount = 100;

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

// Set while WorkerPool runs a connection on the accepting thread to refuse it (all workers busy).
thread_local bool t_refuse_connection = false;

// cpp-httplib's ThreadPool queues every accepted connection behind the busy ones without bound,
// so eight slow sockets kept the page waiting behind them. This pool hands a connection to a
// free worker, and when none is free it runs the connection's task at once on the accepting
// thread with t_refuse_connection set: GuardedServer::process_and_close_socket then closes it.
class WorkerPool final : public httplib::TaskQueue {
 public:
  explicit WorkerPool(std::size_t n) : free_(n) {
    threads_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) threads_.emplace_back([this] { work(); });
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() override = default;

  void enqueue(std::function<void()> fn) override {
    {
      const std::lock_guard lock(mutex_);
      if (free_ > 0) {
        --free_;
        jobs_.push_back(std::move(fn));
        cond_.notify_one();
        return;
      }
    }
    t_refuse_connection = true;
    fn();
    t_refuse_connection = false;
  }

  void shutdown() override {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    cond_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

 private:
  void work() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock lock(mutex_);
        cond_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) return;  // stopping, nothing left
        fn = std::move(jobs_.front());
        jobs_.pop_front();
      }
      fn();
      const std::lock_guard lock(mutex_);
      ++free_;
    }
  }

  std::mutex mutex_;
  std::condition_variable cond_;
  std::deque<std::function<void()>> jobs_;
  std::size_t free_;  // workers neither running nor promised a job
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

enum class Wait { Ready, TimedOut, Stopped };

// Waits until `sock` has `events` (or an error / hang-up), `deadline` passes or `stop_fd`
// becomes readable (the server is stopping).
Wait wait_for(int sock, short events, int stop_fd, Clock::time_point deadline) {
  for (;;) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) return Wait::TimedOut;
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    pollfd fds[2] = {{sock, events, 0}, {stop_fd, POLLIN, 0}};
    const int n = ::poll(fds, 2, static_cast<int>(std::min<long long>(ms, 60'000)));
    if (n < 0) {
      if (errno == EINTR) continue;
      return Wait::Stopped;
    }
    if (fds[1].revents != 0) return Wait::Stopped;
    if (fds[0].revents != 0) return Wait::Ready;
  }
}

void address_of(const sockaddr_storage& a, socklen_t len, std::string& ip, int& port) {
  char host[NI_MAXHOST] = "";
  char serv[NI_MAXSERV] = "";
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&a), len, host, sizeof host, serv, sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    ip.clear();
    port = 0;
    return;
  }
  ip = host;
  port = std::atoi(serv);
}

// One connection's socket as cpp-httplib's Stream, with whole-request deadlines: cpp-httplib's
// own stream applies its read timeout to each wait for a byte, so a client sending one header
// byte a second held a worker for ever.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(int sock, int stop_fd, const ViewerOptions& o)
      : sock_(sock), stop_fd_(stop_fd), read_timeout_(seconds(o.read_timeout_s)), write_timeout_(seconds(o.write_timeout_s)), buffer_(4096) {}

  /// Waits at most `idle` for the first byte of the next request; false: close the connection.
  bool wait_for_request(Clock::duration idle) {
    if (offset_ < size_) return true;
    return wait_for(sock_, POLLIN, stop_fd_, Clock::now() + idle) == Wait::Ready;
  }
  /// The next request's bytes must arrive within the read timeout from now; its answer's clock
  /// starts at the answer's first byte.
  void begin_request() {
    read_deadline_ = Clock::now() + read_timeout_;
    writing_ = false;
    request_bytes_ = 0;
  }
  [[nodiscard]] bool timed_out() const noexcept { return timed_out_; }

  bool is_readable() const override {
    if (offset_ < size_) return true;
    return wait(POLLIN, read_deadline_);
  }
  bool is_writable() const override {
    start_writing();
    return wait(POLLOUT, write_deadline_);
  }

  ssize_t read(char* ptr, std::size_t size) override {
    while (offset_ == size_) {
      if (request_bytes_ >= kMaxRequestBytes || !wait(POLLIN, read_deadline_)) return -1;
      const ssize_t n = ::recv(sock_, buffer_.data(), std::min(buffer_.size(), kMaxRequestBytes - request_bytes_), MSG_DONTWAIT);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
      if (n <= 0) return n;
      request_bytes_ += static_cast<std::size_t>(n);
      offset_ = 0;
      size_ = static_cast<std::size_t>(n);
    }
    const std::size_t k = std::min(size, size_ - offset_);
    std::copy_n(buffer_.data() + offset_, k, ptr);
    offset_ += k;
    return static_cast<ssize_t>(k);
  }

  ssize_t write(const char* ptr, std::size_t size) override {
    for (;;) {
      if (!is_writable()) return -1;
      const ssize_t n = ::send(sock_, ptr, size, MSG_DONTWAIT | MSG_NOSIGNAL);
      if (n >= 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) return n;
    }
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (::getpeername(sock_, reinterpret_cast<sockaddr*>(&a), &len) == 0) address_of(a, len, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&a), &len) == 0) address_of(a, len, ip, port);
  }
  socket_t socket() const override { return sock_; }

 private:
  void start_writing() const {
    if (writing_) return;
    writing_ = true;
    write_deadline_ = Clock::now() + write_timeout_;
  }
  bool wait(short events, Clock::time_point deadline) const {
    const Wait w = wait_for(sock_, events, stop_fd_, deadline);
    if (w == Wait::TimedOut) timed_out_ = true;
    return w == Wait::Ready;
  }

  int sock_;
  int stop_fd_;
  Clock::duration read_timeout_, write_timeout_;
  Clock::time_point read_deadline_{};
  mutable Clock::time_point write_deadline_{};
  mutable bool writing_ = false;
  mutable bool timed_out_ = false;
  std::size_t request_bytes_ = 0;
  std::vector<char> buffer_;  // read ahead: a pipelined next request stays here
  std::size_t offset_ = 0, size_ = 0;
};

// cpp-httplib's Server with the connection handling replaced: admission under both bounds, the
// whole-request deadlines of ConnectionStream, and a prompt end when the server stops.
// (Server::process_and_close_socket is a private virtual, overridden as SSLServer does; the
// request itself is still read and answered by the library's process_request.)
class GuardedServer final : public httplib::Server {
 public:
  explicit GuardedServer(const ViewerOptions& o) : options_(o), stop_fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) {
    if (stop_fd_ < 0) throw std::runtime_error("viewer: eventfd failed");
    const auto threads = static_cast<std::size_t>(o.threads);
    new_task_queue = [threads] { return new WorkerPool(threads); };
    // What the library still uses these for: the socket timeouts it sets on each accepted socket
    // (our waits come first) and the Keep-Alive header it writes.
    set_read_timeout(std::chrono::duration<double>(o.read_timeout_s));
    set_write_timeout(std::chrono::duration<double>(o.write_timeout_s));
    set_keep_alive_timeout(static_cast<time_t>(std::floor(o.idle_timeout_s)));
    set_keep_alive_max_count(kKeepAliveMaxCount);
  }
  ~GuardedServer() override { ::close(stop_fd_); }
  GuardedServer(const GuardedServer&) = delete;
  GuardedServer& operator=(const GuardedServer&) = delete;

  /// Wakes every connection's wait: each closes within microseconds. Then stop().
  void begin_stop() noexcept {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(stop_fd_, &one, sizeof one);
  }

  [[nodiscard]] ConnectionStats stats() const noexcept {
    return {open_.load(std::memory_order_relaxed), accepted_.load(std::memory_order_relaxed), refused_per_client_.load(std::memory_order_relaxed),
            refused_busy_.load(std::memory_order_relaxed), timed_out_.load(std::memory_order_relaxed)};
  }

 private:
  bool process_and_close_socket(socket_t sock) override {
    if (t_refuse_connection) {
      refused_busy_.fetch_add(1, std::memory_order_relaxed);
      refuse(sock);
      return false;
    }
    std::string client;
    int client_port = 0;
    {
      sockaddr_storage a{};
      socklen_t len = sizeof a;
      if (::getpeername(sock, reinterpret_cast<sockaddr*>(&a), &len) == 0) address_of(a, len, client, client_port);
    }
    if (!admit(client)) {
      refused_per_client_.fetch_add(1, std::memory_order_relaxed);
      refuse(sock);
      return false;
    }
    accepted_.fetch_add(1, std::memory_order_relaxed);
    open_.fetch_add(1, std::memory_order_relaxed);
    ConnectionStream strm(sock, stop_fd_, options_);
    const auto idle = seconds(options_.idle_timeout_s);
    bool ret = false;
    for (std::size_t left = kKeepAliveMaxCount; left > 0 && svr_sock_ != INVALID_SOCKET; --left) {
      if (!strm.wait_for_request(idle)) break;
      strm.begin_request();
      bool connection_closed = false;
      // Several ranges are answered with the whole body once: cpp-httplib would send every
      // range in full, 200 of them 115 MB of a 574 kB script.
      ret = process_request(strm, left == 1, connection_closed, [](httplib::Request& req) {
        if (req.ranges.size() > 1) req.ranges.clear();
      });
      if (strm.timed_out()) {
        timed_out_.fetch_add(1, std::memory_order_relaxed);
        break;
      }
      if (!ret || connection_closed) break;
    }
    close_gracefully(sock);
    release(client);
    open_.fetch_sub(1, std::memory_order_relaxed);
    return ret;
  }

  bool admit(const std::string& client) {
    const std::lock_guard lock(clients_mutex_);
    int& n = clients_[client];
    if (n >= options_.max_connections_per_client) return false;
    ++n;
    return true;
  }
  void release(const std::string& client) {
    const std::lock_guard lock(clients_mutex_);
    const auto it = clients_.find(client);
    if (it != clients_.end() && --it->second <= 0) clients_.erase(it);
  }

  // FIN first and what the client already sent read away, so that the client reads the end of
  // the stream (recv 0) rather than a reset.
  static void close_gracefully(int sock) {
    ::shutdown(sock, SHUT_WR);
    char sink[4096];
    for (int i = 0; i < 16 && ::recv(sock, sink, sizeof sink, MSG_DONTWAIT) > 0; ++i) {
    }
    ::close(sock);
  }
  static void refuse(int sock) {
    static constexpr char kBusy[] = "HTTP/1.1 503 Service Unavailable\r\nConnection: close\r\nContent-Length: 0\r\n\r\n";
    [[maybe_unused]] const ssize_t n = ::send(sock, kBusy, sizeof kBusy - 1, MSG_DONTWAIT | MSG_NOSIGNAL);
    close_gracefully(sock);
  }

  ViewerOptions options_;
  int stop_fd_;
  std::mutex clients_mutex_;
  std::map<std::string, int> clients_;  // open connections per client address
  std::atomic<std::uint64_t> open_{0}, accepted_{0}, refused_per_client_{0}, refused_busy_{0}, timed_out_{0};
};

void check_range(const char* field, double v, const ValueRange& range) {
  if (!range.contains(v))
    throw std::invalid_argument(std::string("viewer: ") + field + ": " + range.describe() + " (got " + format_shortest(v) + ")");
}

}  // namespace

void validate(const ViewerOptions& o) {
  check_range("port", o.port, kViewerPortRange);
  check_range("read_timeout_s", o.read_timeout_s, kViewerTimeoutRange);
  check_range("write_timeout_s", o.write_timeout_s, kViewerTimeoutRange);
  check_range("idle_timeout_s", o.idle_timeout_s, kViewerTimeoutRange);
  check_range("max_connections_per_client", o.max_connections_per_client, kViewerConnectionsPerClientRange);
  check_range("threads", o.threads, kViewerThreadsRange);
}

struct ViewerServer::Impl {
  const LiveFeed& feed;
  std::string host;
  std::string scene;  // JSON, made once
  GuardedServer server;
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

  Impl(const LiveFeed& f, const ViewerOptions& o) : feed(f), host(o.host), scene(scene_json(f.scene())), server(o) {}
};

ViewerServer::ViewerServer(const LiveFeed& feed, const ViewerOptions& options)
    : impl_((validate(options), std::make_unique<Impl>(feed, options))) {
  httplib::Server& s = impl_->server;
  Impl* impl = impl_.get();
  // SO_REUSEADDR only: cpp-httplib's default SO_REUSEPORT would let a second sweepwatch bind the
  // same port and the kernel split the browser's requests between two different runs.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.set_default_headers({{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"}});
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
  impl_->server.begin_stop();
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

ConnectionStats ViewerServer::connections() const noexcept { return impl_->server.stats(); }

}  // namespace sweepwatch::viewer
