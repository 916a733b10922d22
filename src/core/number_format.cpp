#include "sweepwatch/core/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace sweepwatch {

std::string format_fixed(double value, int decimals, int width) {
  if (decimals < 0) throw std::invalid_argument("format_fixed: decimals must not be negative");
  std::string s;
  if (std::isnan(value)) {
    s = "nan";
  } else if (std::isinf(value)) {
    s = value < 0 ? "-inf" : "inf";
  } else {
    // The shortest decimal form that reads back as `value`, in fixed notation (no exponent): the
    // digits a person would write for it, so that 0.5475 is rounded as 0.5475, not as the binary
    // 0.54749999999999998668 it is stored as.
    char buf[400];  // the largest double has 309 digits before the point
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, std::fabs(value), std::chars_format::fixed);
    if (r.ec != std::errc{}) throw std::logic_error("format_fixed: buffer too small");
    const std::string text(buf, r.ptr);
    const std::size_t point = text.find('.');
    std::string digits = text.substr(0, point);  // before the point, then `decimals` after it
    const std::string fraction = point == std::string::npos ? "" : text.substr(point + 1);
    const auto kept = static_cast<std::size_t>(decimals);
    digits += fraction.substr(0, kept);
    digits.append(kept - std::min(kept, fraction.size()), '0');
    if (fraction.size() > kept && fraction[kept] >= '5') {  // round up: carry from the last digit kept
      std::size_t i = digits.size();
      while (i > 0 && digits[i - 1] == '9') digits[--i] = '0';
      if (i == 0) {
        digits.insert(digits.begin(), '1');
      } else {
        ++digits[i - 1];
      }
    }
    if (std::signbit(value)) s += '-';
    s += digits.substr(0, digits.size() - kept);
    if (kept > 0) s += '.' + digits.substr(digits.size() - kept);
  }
  if (width > 0 && s.size() < static_cast<std::size_t>(width)) s.insert(0, static_cast<std::size_t>(width) - s.size(), ' ');
  return s;
}

std::string format_shortest(double value) {
  char buf[32];  // the longest shortest form: "-2.2250738585072014e-308"
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, value);
  if (r.ec != std::errc{}) throw std::logic_error("format_shortest: buffer too small");
  return {buf, r.ptr};
}

}  // namespace sweepwatch
