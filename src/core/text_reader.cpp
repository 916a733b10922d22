#include "core/text_reader.hpp"

#include <charconv>
#include <cmath>

#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch::detail {

LineReader::LineReader(const std::filesystem::path& path, Blank blank, LastLine last)
    : file_(path.string()), in_(path, std::ios::binary), blank_(blank), last_(last) {
  if (!in_) throw InputError(file_, 0, "", "cannot open");
}

bool LineReader::next() {
  while (std::getline(in_, line_)) {
    ++number_;
    terminated_ = !in_.eof();  // getline stops at the end of the file only when no '\n' came first
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    const bool blank = line_.find_first_not_of(" \t") == std::string::npos;
    if (!terminated_ && !blank) {  // a blank unterminated line holds nothing that could be cut
      if (last_ == LastLine::Refuse) throw InputError(file_, number_, "", "last line has no final newline: file cut short?");
      if (last_ == LastLine::Drop) {
        cut_line_ = number_;
        return false;
      }
    }
    if (blank_ == Blank::Skip && blank) continue;
    return true;
  }
  return false;
}

bool parse_finite(std::string_view text, const FieldFormat& format, double& out) noexcept {
  if (format.leading_plus && !text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, out);
  return res.ec == std::errc() && res.ptr == end && std::isfinite(out);
}

void throw_not_a_finite_number(const std::string& file, std::size_t line, const std::string& field, std::size_t column,
                               std::string_view text) {
  const std::string at = "column " + std::to_string(column);
  // Built by append: GCC 12 warns falsely on "'" + std::string&&.
  std::string message = field.empty() ? std::string() : at + ": ";
  message.append(1, '\'').append(text).append("' is not a finite number");
  throw InputError(file, line, field.empty() ? at : field, message);
}

bool FieldReader::next() noexcept {
  if (format_.separator == '\0') {
    const std::size_t begin = line_.find_first_not_of(format_.blanks, pos_);
    if (begin == std::string_view::npos) return false;
    std::size_t end = line_.find_first_of(format_.blanks, begin);
    if (end == std::string_view::npos) end = line_.size();
    field_ = line_.substr(begin, end - begin);
    pos_ = end;
  } else {
    if (done_) return false;
    std::size_t end = line_.find(format_.separator, pos_);
    if (end == std::string_view::npos) {
      end = line_.size();
      done_ = true;
    }
    field_ = line_.substr(pos_, end - pos_);
    const std::size_t b = field_.find_first_not_of(format_.blanks);
    field_ = b == std::string_view::npos ? std::string_view{} : field_.substr(b, field_.find_last_not_of(format_.blanks) - b + 1);
    pos_ = end + 1;
  }
  ++column_;
  return true;
}

double FieldReader::number(const std::string& file, std::size_t line, const std::string& field) const {
  double v = 0.0;
  if (!parse_finite(field_, format_, v)) throw_not_a_finite_number(file, line, field, column_, field_);
  return v;
}

}  // namespace sweepwatch::detail
