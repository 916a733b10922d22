#pragma once
// Private helper of the text readers (BVH, upper-body text, numeric CSV, JSONL): the one line
// reader and the one field tokenizer and finite-number reader. A value that is not a finite
// number throws InputError "FILE:LINE: FIELD: column C: 'TEXT' is not a finite number", where C is
// the 1-based index of the field in its line; a value without a name has "column C" as its field.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace sweepwatch::detail {

/// The lines of a file, numbered from 1, each without its '\n' and trailing '\r' (CRLF files).
///
/// A last line without a final newline (and not blank) is a file cut short: its last number may
/// have lost digits ("4.9170" read as "4.91"). What happens to it is the reader's `LastLine`:
/// `Refuse` (the default, for every format whose lines end in a number) throws InputError
/// "FILE:LINE: last line has no final newline: file cut short?"; `Drop` ends the file before it
/// and reports it in `cut_line()` (the numeric CSV reader, whose logger's last row is often cut);
/// `Accept` returns it as it stands, for formats whose records are self-delimiting (a JSONL
/// record cut anywhere is not valid JSON).
class LineReader {
 public:
  enum class Blank : std::uint8_t { Keep, Skip };  ///< Skip: lines of only spaces and tabs are passed over
  enum class LastLine : std::uint8_t { Refuse, Drop, Accept };  ///< an unterminated last line (see above)

  /// Opens `path` (binary); throws InputError "cannot open".
  LineReader(const std::filesystem::path& path, Blank blank, LastLine last = LastLine::Refuse);

  /// Moves to the next line; false at the end of the file (or before a dropped cut-short line).
  /// Throws InputError on a cut-short last line under `LastLine::Refuse`.
  [[nodiscard]] bool next();
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] std::string_view text() const noexcept { return line_; }
  [[nodiscard]] std::size_t number() const noexcept { return number_; }
  /// False when this line is the file's last and has no final newline: a file cut short.
  [[nodiscard]] bool terminated() const noexcept { return terminated_; }
  /// Under `LastLine::Drop`: the number of the cut-short last line that was dropped, 0 if none.
  [[nodiscard]] std::size_t cut_line() const noexcept { return cut_line_; }

 private:
  std::string file_;
  std::ifstream in_;
  std::string line_;
  std::size_t number_ = 0;
  bool terminated_ = true;
  std::size_t cut_line_ = 0;
  Blank blank_;
  LastLine last_;
};

/// How a line splits into fields and what a number may look like.
struct FieldFormat {
  /// '\0': fields are separated by runs of `blanks`. Otherwise every `separator` ends a field
  /// (so "1,,2" has an empty second field) and blanks around a field are trimmed.
  char separator = '\0';
  std::string_view blanks = " \t";
  /// A number may start with '+' (std::from_chars reads none).
  bool leading_plus = false;
};

/// `text` as a finite double (std::from_chars, the whole of `text`); false when it is empty, not
/// a number, out of range, NaN or infinite.
[[nodiscard]] bool parse_finite(std::string_view text, const FieldFormat& format, double& out) noexcept;

/// Throws the one "not a finite number" InputError (see the top of this file).
[[noreturn]] void throw_not_a_finite_number(const std::string& file, std::size_t line, const std::string& field,
                                            std::size_t column, std::string_view text);

/// The fields of one line, in order.
class FieldReader {
 public:
  explicit FieldReader(std::string_view line, const FieldFormat& format = {}) noexcept : line_(line), format_(format) {}

  /// Moves to the next field; false when the line has no more.
  [[nodiscard]] bool next() noexcept;
  [[nodiscard]] std::string_view text() const noexcept { return field_; }
  /// 1-based index of the current field in the line.
  [[nodiscard]] std::size_t column() const noexcept { return column_; }
  /// The current field as a finite number, or the one InputError naming file, line, `field` and column.
  [[nodiscard]] double number(const std::string& file, std::size_t line, const std::string& field) const;

 private:
  std::string_view line_;
  FieldFormat format_;
  std::size_t pos_ = 0;
  bool done_ = false;
  std::string_view field_;
  std::size_t column_ = 0;
};

}  // namespace sweepwatch::detail
