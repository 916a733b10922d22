#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace sweepwatch::app {

Progress::Progress(std::string label, std::string unit, std::size_t total, std::size_t every, bool enabled)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), every_(std::max<std::size_t>(every, 1)),
      enabled_(enabled && isatty(STDERR_FILENO) != 0) {}

void Progress::update(std::size_t done, const std::string& detail) {
  if (!enabled_ || (done % every_ != 0 && done != total_)) return;
  detail_width_ = std::max(detail_width_, detail.size());
  std::fprintf(stderr, "\r%s: %s %zu / %zu", label_.c_str(), unit_.c_str(), done, total_);
  if (detail_width_ > 0) std::fprintf(stderr, " %-*s", static_cast<int>(detail_width_), detail.c_str());
  if (done == total_) std::fprintf(stderr, "\n");
}

}  // namespace sweepwatch::app
