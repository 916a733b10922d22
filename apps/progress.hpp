#pragma once
// Progress on a terminal (standard error): one line, rewritten; nothing when it is not a terminal.

#include <cstddef>
#include <string>

namespace sweepwatch::app {

/// "LABEL: UNIT DONE / TOTAL DETAIL", drawn every `every` steps and at the last, which ends the line.
class Progress {
 public:
  Progress(std::string label, std::string unit, std::size_t total, std::size_t every = 1, bool enabled = true);
  void update(std::size_t done, const std::string& detail = {});

 private:
  std::string label_;
  std::string unit_;
  std::size_t total_;
  std::size_t every_;
  bool enabled_;
  std::size_t detail_width_ = 0;  // the longest detail so far: a shorter one is padded over it
};

}  // namespace sweepwatch::app
