#include "sweepwatch/core/value_range.hpp"

#include "sweepwatch/core/number_format.hpp"

namespace sweepwatch {

std::string ValueRange::describe() const {
  const std::string u = *unit != '\0' ? std::string(" ") + unit : std::string();
  if (min_open) return "must be > " + format_shortest(min) + " and <= " + format_shortest(max) + u;
  return "must lie in [" + format_shortest(min) + ", " + format_shortest(max) + "]" + u;
}

}  // namespace sweepwatch
