#pragma once
/// \file
/// The one way a figure (seconds, metres, milliseconds) is printed for people: a fixed number of
/// decimals, rounded — the demo's table, `eval`'s report and `run`'s summary all go through it, so
/// the same figure reads the same everywhere.

#include <string>

namespace sweepwatch {

/// `value` with `decimals` digits after the point (none and no point when 0), rounded half away
/// from zero on its shortest exact decimal form (0.5475 → "0.548", -0.5475 → "-0.548"; the sign
/// is kept when the rounded figure is zero, as printf does: -0.0004 → "-0.000"), left-padded with
/// spaces to `width` characters. NaN gives "nan", infinities "inf" and "-inf". Throws
/// std::invalid_argument when `decimals` is negative.
[[nodiscard]] std::string format_fixed(double value, int decimals, int width = 0);

/// The shortest text that reads back as `value` ("0.3", "1e+300", "inf", "nan"): a setting's
/// bound or a refused value, as written or as close as a double gets.
[[nodiscard]] std::string format_shortest(double value);

}  // namespace sweepwatch
