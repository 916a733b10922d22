#include "sweepwatch/core/value_range.hpp"

#include <charconv>

namespace sweepwatch {
namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

}  // namespace

std::string ValueRange::describe() const {
  const std::string u = *unit != '\0' ? std::string(" ") + unit : std::string();
  if (min_open) return "must be > " + shortest(min) + " and <= " + shortest(max) + u;
  return "must lie in [" + shortest(min) + ", " + shortest(max) + "]" + u;
}

}  // namespace sweepwatch
