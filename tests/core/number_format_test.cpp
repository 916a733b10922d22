#include "sweepwatch/core/number_format.hpp"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace sweepwatch {
namespace {

TEST(NumberFormat, RoundsInsteadOfTruncating) {
  EXPECT_EQ(format_fixed(0.5475, 3), "0.548");  // stored as 0.54749999…: rounded as written, not truncated to 0.547
  EXPECT_EQ(format_fixed(0.5474, 3), "0.547");
  EXPECT_EQ(format_fixed(1.37489, 3), "1.375");
  EXPECT_EQ(format_fixed(6.364, 3), "6.364");  // stored as 6.36399999…
  EXPECT_EQ(format_fixed(2.5, 0), "3");
  EXPECT_EQ(format_fixed(0.05, 1), "0.1");
}

TEST(NumberFormat, CarriesIntoTheIntegerPart) {
  EXPECT_EQ(format_fixed(9.9995, 3), "10.000");
  EXPECT_EQ(format_fixed(99.96, 1), "100.0");
  EXPECT_EQ(format_fixed(0.9996, 3), "1.000");
}

TEST(NumberFormat, PadsWithZerosAndSpaces) {
  EXPECT_EQ(format_fixed(1.0, 3), "1.000");
  EXPECT_EQ(format_fixed(0.0, 2), "0.00");
  EXPECT_EQ(format_fixed(42.0, 0), "42");
  EXPECT_EQ(format_fixed(1.5, 2, 8), "    1.50");
  EXPECT_EQ(format_fixed(123.456, 1, 3), "123.5");  // wider than `width`: not cut
  EXPECT_EQ(format_fixed(123456789.125, 2), "123456789.13");
}

TEST(NumberFormat, NegativeFiguresRoundAwayFromZero) {
  EXPECT_EQ(format_fixed(-0.5475, 3), "-0.548");
  EXPECT_EQ(format_fixed(-1.25, 1), "-1.3");
  EXPECT_EQ(format_fixed(-2.0, 2), "-2.00");
  EXPECT_EQ(format_fixed(-0.0004, 3), "-0.000");  // as printf("%.3f")
  EXPECT_EQ(format_fixed(-3.14159, 2, 7), "  -3.14");
}

TEST(NumberFormat, NotANumberAndInfinities) {
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::quiet_NaN(), 3), "nan");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 3), "inf");
  EXPECT_EQ(format_fixed(-std::numeric_limits<double>::infinity(), 3), "-inf");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::quiet_NaN(), 2, 5), "  nan");
}

TEST(NumberFormat, NegativeDecimalsAreRefused) { EXPECT_THROW((void)format_fixed(1.0, -1), std::invalid_argument); }

}  // namespace
}  // namespace sweepwatch
