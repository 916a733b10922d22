#include "core/text_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sweepwatch/core/input_error.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

using detail::FieldFormat;
using detail::FieldReader;
using detail::LineReader;

struct Line {
  std::string text;
  std::size_t number;
  bool terminated;
  bool operator==(const Line&) const = default;
};

std::vector<Line> lines_of(const std::string& content, LineReader::Blank blank,
                           LineReader::LastLine last = LineReader::LastLine::Accept) {
  test::TempDir dir;
  test::write_file(dir / "t.txt", content);
  LineReader in(dir / "t.txt", blank, last);
  EXPECT_EQ(in.file(), (dir / "t.txt").string());
  std::vector<Line> lines;
  while (in.next()) lines.push_back({std::string(in.text()), in.number(), in.terminated()});
  return lines;
}

TEST(LineReader, StripsOneTrailingCrAndNumbersLinesFromOne) {
  const std::vector<Line> expected = {{"a", 1, true}, {"b c", 2, true}, {"d\r", 3, true}, {"e", 4, true}};
  EXPECT_EQ(lines_of("a\r\nb c\nd\r\r\ne\r\n", LineReader::Blank::Keep), expected);
}

TEST(LineReader, SkipsBlankLinesButKeepsTheirNumbers) {
  const std::string text = "a\n\n \t\r\nb\n  \n";
  const std::vector<Line> skipped = {{"a", 1, true}, {"b", 4, true}};
  EXPECT_EQ(lines_of(text, LineReader::Blank::Skip), skipped);
  const std::vector<Line> kept = {{"a", 1, true}, {"", 2, true}, {" \t", 3, true}, {"b", 4, true}, {"  ", 5, true}};
  EXPECT_EQ(lines_of(text, LineReader::Blank::Keep), kept);
}

TEST(LineReader, ReportsALastLineWithoutFinalNewline) {
  const std::vector<Line> cut = {{"1 2", 1, true}, {"3 4.2", 2, false}};
  EXPECT_EQ(lines_of("1 2\n3 4.2", LineReader::Blank::Skip), cut);
  const std::vector<Line> cut_crlf = {{"1 2", 1, true}, {"3", 2, false}};
  EXPECT_EQ(lines_of("1 2\r\n3\r", LineReader::Blank::Skip), cut_crlf);
  const std::vector<Line> whole = {{"1 2", 1, true}};
  EXPECT_EQ(lines_of("1 2\n", LineReader::Blank::Skip), whole);
  EXPECT_TRUE(lines_of("", LineReader::Blank::Keep).empty());
}

// The error a cut-short file gives under the default rule (empty when it reads).
std::string refusal_of(const std::string& content, LineReader::Blank blank) {
  test::TempDir dir;
  test::write_file(dir / "t.txt", content);
  try {
    LineReader in(dir / "t.txt", blank);
    while (in.next()) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LineReader, RefusesACutShortLastLineByDefault) {
  EXPECT_NE(refusal_of("1 2\n3 4.91", LineReader::Blank::Skip).find("t.txt:2: last line has no final newline: file cut short?"),
            std::string::npos)
      << refusal_of("1 2\n3 4.91", LineReader::Blank::Skip);
  EXPECT_NE(refusal_of("1 2\n\n3 4.91\r", LineReader::Blank::Keep).find("t.txt:3: last line has no final newline"),
            std::string::npos);
  // Whole files, and a blank unterminated tail (nothing there could be cut), read.
  EXPECT_EQ(refusal_of("1 2\n3 4.9170\n", LineReader::Blank::Skip), "");
  EXPECT_EQ(refusal_of("1 2\n  \t", LineReader::Blank::Skip), "");
  EXPECT_EQ(refusal_of("1 2\n  \t", LineReader::Blank::Keep), "");
  EXPECT_EQ(refusal_of("", LineReader::Blank::Keep), "");
}

TEST(LineReader, DropsACutShortLastLineAndSaysWhich) {
  test::TempDir dir;
  test::write_file(dir / "t.csv", "1,2\n\n3,4\n5,4.91");
  LineReader in(dir / "t.csv", LineReader::Blank::Skip, LineReader::LastLine::Drop);
  std::vector<std::string> read;
  while (in.next()) read.emplace_back(in.text());
  EXPECT_EQ(read, (std::vector<std::string>{"1,2", "3,4"}));
  EXPECT_EQ(in.cut_line(), 4U);
  test::write_file(dir / "whole.csv", "1,2\n3,4\n");
  LineReader whole(dir / "whole.csv", LineReader::Blank::Skip, LineReader::LastLine::Drop);
  std::size_t n = 0;
  while (whole.next()) ++n;
  EXPECT_EQ(n, 2U);
  EXPECT_EQ(whole.cut_line(), 0U);
}

TEST(LineReader, MissingFileIsNamed) {
  test::TempDir dir;
  try {
    LineReader in(dir / "absent.txt", LineReader::Blank::Skip);
    FAIL() << "opened a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "absent.txt").string());
    EXPECT_EQ(e.line(), 0U);
    EXPECT_EQ(std::string(e.what()), (dir / "absent.txt").string() + ": cannot open");
  }
}

struct Field {
  std::string text;
  std::size_t column;
  bool operator==(const Field&) const = default;
};

std::vector<Field> fields_of(const std::string& line, const FieldFormat& format = {}) {
  std::vector<Field> out;
  for (FieldReader f(line, format); f.next();) out.push_back({std::string(f.text()), f.column()});
  return out;
}

TEST(FieldReader, BlankSeparatedFieldsCarryTheirColumn) {
  const std::vector<Field> expected = {{"1.5", 1}, {"-2", 2}, {"3e2", 3}};
  EXPECT_EQ(fields_of("  1.5\t-2   3e2 \t"), expected);
  EXPECT_TRUE(fields_of(" \t ").empty());
  // Only the format's blanks separate: a form feed is part of a field unless it is listed.
  const std::vector<Field> ff = {{"1\f2", 1}};
  EXPECT_EQ(fields_of("1\f2"), ff);
  const std::vector<Field> ff_blank = {{"1", 1}, {"2", 2}};
  EXPECT_EQ(fields_of("1\f2", {'\0', " \t\f", false}), ff_blank);
}

TEST(FieldReader, SeparatedCellsAreTrimmedAndMayBeEmpty) {
  const std::vector<Field> expected = {{"1", 1}, {"2", 2}, {"", 3}, {"3", 4}, {"", 5}};
  EXPECT_EQ(fields_of("1, 2 ,,\t3,", {','}), expected);
  const std::vector<Field> one = {{"7", 1}};
  EXPECT_EQ(fields_of(" 7 ", {','}), one);
}

TEST(FieldReader, ReadsFiniteNumbers) {
  double v = 0.0;
  EXPECT_TRUE(detail::parse_finite("-12.5e-1", {}, v));
  EXPECT_EQ(v, -1.25);
  EXPECT_TRUE(detail::parse_finite(".5", {}, v));
  EXPECT_EQ(v, 0.5);
  EXPECT_FALSE(detail::parse_finite("+1", {}, v));
  EXPECT_TRUE(detail::parse_finite("+1", {'\0', " \t", true}, v));
  EXPECT_EQ(v, 1.0);
  for (const char* bad : {"", "x", "1x", "1,5", "--1", "nan", "NaN", "inf", "-inf", "1e999", "-1e999"})
    EXPECT_FALSE(detail::parse_finite(bad, {}, v)) << bad;
}

// The InputError of FieldReader::number for `line`'s field at `column` (1-based).
InputError number_error(const std::string& line, std::size_t column, const std::string& field, const FieldFormat& format = {}) {
  FieldReader f(line, format);
  for (std::size_t c = 0; c < column; ++c) EXPECT_TRUE(f.next());
  try {
    (void)f.number("f.txt", 7, field);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for field " << column << " of '" << line << "'";
  return InputError("", 0, "", "");
}

TEST(FieldReader, EveryBadNumberNamesFileLineFieldAndColumn) {
  const struct {
    const char* line;
    std::size_t column;
    const char* what;
  } cases[] = {
      {"1 x 3", 2, "f.txt:7: r_wrist.y: column 2: 'x' is not a finite number"},
      {"1 2 nan", 3, "f.txt:7: r_wrist.y: column 3: 'nan' is not a finite number"},
      {"inf", 1, "f.txt:7: r_wrist.y: column 1: 'inf' is not a finite number"},
      {"0 -inf", 2, "f.txt:7: r_wrist.y: column 2: '-inf' is not a finite number"},
      {"1 2 3 1e400", 4, "f.txt:7: r_wrist.y: column 4: '1e400' is not a finite number"},
      {"4.5.6", 1, "f.txt:7: r_wrist.y: column 1: '4.5.6' is not a finite number"},
  };
  for (const auto& c : cases) {
    const InputError e = number_error(c.line, c.column, "r_wrist.y");
    EXPECT_EQ(e.file(), "f.txt");
    EXPECT_EQ(e.line(), 7U);
    EXPECT_EQ(e.field(), "r_wrist.y");
    EXPECT_EQ(std::string(e.what()), c.what);
  }
}

TEST(FieldReader, AnUnnamedValueIsNamedByItsColumn) {
  const InputError empty = number_error("1,2,,4", 3, "", {','});
  EXPECT_EQ(empty.field(), "column 3");
  EXPECT_EQ(empty.line(), 7U);
  EXPECT_EQ(std::string(empty.what()), "f.txt:7: column 3: '' is not a finite number");
  const InputError garbage = number_error("1, 2x", 2, "", {','});
  EXPECT_EQ(garbage.field(), "column 2");
  EXPECT_EQ(std::string(garbage.what()), "f.txt:7: column 2: '2x' is not a finite number");
}

TEST(FieldReader, ReadsTheNumbersOfALine) {
  FieldReader f("0.25 -3 1e3");
  std::vector<double> v;
  while (f.next()) v.push_back(f.number("f.txt", 1, "v"));
  EXPECT_EQ(v, (std::vector<double>{0.25, -3.0, 1000.0}));
}

}  // namespace
}  // namespace sweepwatch
