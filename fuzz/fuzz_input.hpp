#pragma once
/// \file
/// What every harness of fuzz/ shares: the bytes libFuzzer hands over, written to a file of this
/// process (the loaders take paths), and the one rule of judgement — sweepwatch::InputError is a
/// correct refusal; any other exception escapes LLVMFuzzerTestOneInput and libFuzzer reports it
/// (uncaught exception → abort), as it reports crashes, sanitizer errors, leaks, timeouts and
/// memory over -rss_limit_mb. ROBUSTNESS.md.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch::fuzz {

/// A scratch folder of this process ($TMPDIR or /tmp), made on first use and removed at exit
/// (left behind only by a crash, with the input that caused it).
class ScratchDir {
 public:
  ScratchDir() : path_(std::filesystem::temp_directory_path() / ("sweepwatch-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

inline const std::filesystem::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path();
}

/// Writes the input to `name` in `folder` (default: the scratch folder) and returns its path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name,
                                         const std::filesystem::path& folder = scratch_dir()) {
  const std::filesystem::path path = folder / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// Runs `load`; an InputError is the loader refusing bad input, which is correct.
template <class Load>
void expect_refusal_or_success(Load&& load) {
  try {
    load();
  } catch (const InputError&) {
  }
}

}  // namespace sweepwatch::fuzz
