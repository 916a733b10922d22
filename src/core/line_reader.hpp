#pragma once
// Private helper of the line-based readers: calls f(line, line_number) for every line of a
// stream that is not blank, with a trailing '\r' (CRLF files) removed. Line numbers are 1-based.

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

namespace sweepwatch::detail {

template <typename F>
void for_each_nonblank_line(std::istream& in, F&& f) {
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    f(std::string_view(line), line_no);
  }
}

}  // namespace sweepwatch::detail
