#include "sweepwatch/io/recording.hpp"

namespace sweepwatch {

std::size_t ReadStats::rejected() const noexcept {
  std::size_t n = 0;
  for (const auto& [reason, count] : rejected_by_reason) n += count;
  return n;
}

}  // namespace sweepwatch
