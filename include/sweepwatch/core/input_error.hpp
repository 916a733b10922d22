#pragma once
/// \file
/// The one exception type of setup and parsing code: it names the file, the line (or frame)
/// and the field that is wrong. Hot-path code never throws; it returns status values.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace sweepwatch {

/// Bad input in a file: what() reads "FILE:LINE: FIELD: MESSAGE" (":LINE" is left out when the
/// problem is not tied to a line; FIELD is left out when it is the whole line or file).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, std::string field, const std::string& message);

  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  /// 1-based line (or frame) number; 0 when the error concerns the whole file.
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  [[nodiscard]] const std::string& field() const noexcept { return field_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string field_;
};

}  // namespace sweepwatch
