#pragma once
// Shared set-up of the benchmarks: the bundled real data, and per-iteration latency percentiles
// (Google Benchmark reports means; a watchdog is judged by its tail).

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace sweepwatch::bench {

inline std::string data_path(const std::string& relative) { return std::string(SWEEPWATCH_DATA_DIR) + "/" + relative; }

/// Records the wall time of each timed section and publishes p50 / p99 / max (µs) as counters.
class Latency {
 public:
  explicit Latency(std::size_t expected = 1 << 16) { samples_.reserve(expected); }
  void start() noexcept { t0_ = std::chrono::steady_clock::now(); }
  void stop() noexcept {
    samples_.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0_).count());
  }
  void publish(benchmark::State& state) {
    if (samples_.empty()) return;
    std::sort(samples_.begin(), samples_.end());
    const auto at = [&](double q) { return samples_[std::min(samples_.size() - 1, static_cast<std::size_t>(q * static_cast<double>(samples_.size())))]; };
    state.counters["p50_us"] = at(0.50);
    state.counters["p99_us"] = at(0.99);
    state.counters["max_us"] = samples_.back();
  }

 private:
  std::vector<double> samples_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace sweepwatch::bench
