#include "live_view.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include <spdlog/spdlog.h>

namespace sweepwatch::app {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) { g_interrupted = true; }

}  // namespace

LiveView::LiveView(std::unique_ptr<viewer::LiveFeed> feed, const ViewerArgs& a) : feed_(std::move(feed)), server_(*feed_, a.server) {
  std::fprintf(stderr, "sweepwatch viewer: %s (%s)\n", server_.url().c_str(), feed_->scene().scenario.c_str());
  const std::string& host = a.server.host;
  if (host != "127.0.0.1" && host != "::1" && host != "localhost")
    spdlog::warn("the viewer listens on {}: anyone who can reach this address can watch (it serves no files, takes no commands)", host);
}

void LiveView::hold(double seconds) const {
  feed_->flush();  // the run's last verdict, whatever hand-overs a busy reader made the monitor skip
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  if (seconds < 0) std::fprintf(stderr, "sweepwatch viewer: run finished; serving until interrupted (Ctrl-C)\n");
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!g_interrupted && (seconds < 0 || std::chrono::steady_clock::now() < until))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace sweepwatch::app
