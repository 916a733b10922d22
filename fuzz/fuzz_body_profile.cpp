/// \file
/// libFuzzer harness: the bytes as a body profile (YAML) through load_body_profile
/// (skeleton/body_profile.hpp). ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.yaml");
  fuzz::expect_refusal_or_success([&] { (void)load_body_profile(path); });
  return 0;
}
