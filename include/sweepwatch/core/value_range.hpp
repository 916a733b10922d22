#pragma once
/// \file
/// A documented range of a setting: what a loader refuses outside it and what the README lists.
/// One type for every bounded setting, so that the bound, its unit and the words of the refusal
/// are written once.

#include <string>

namespace sweepwatch {

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
  const char* unit = "";   ///< "m", "s", "Hz", "m/s", "" (written after the numbers)
  bool min_open = false;   ///< true: the value must be > min (a duration that cannot be 0)

  /// Finite and inside the range (NaN is never inside).
  [[nodiscard]] constexpr bool contains(double v) const noexcept {
    return (min_open ? v > min : v >= min) && v <= max;
  }
  /// "must lie in [0, 0.3] m" or "must be > 0 and <= 0.5 s": the words of the refusal.
  [[nodiscard]] std::string describe() const;
};

}  // namespace sweepwatch
