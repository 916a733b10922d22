/// \file
/// libFuzzer harness: the bytes as an upper-body text file through read_upper_body_text
/// (io/upper_body_text.hpp) at 30 Hz. ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/io/upper_body_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.txt");
  fuzz::expect_refusal_or_success([&] { (void)read_upper_body_text(path, UpperBodyTextOptions{.rate_hz = 30.0}); });
  return 0;
}
