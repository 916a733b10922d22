/// \file
/// libFuzzer harness: the bytes as an evaluation suite file through load_suite
/// (eval/evaluation.hpp). It reads the suite, not the scenarios it names (load_suite_run does
/// that: the scenario harness covers it). ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/eval/evaluation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.yaml");
  fuzz::expect_refusal_or_success([&] { (void)load_suite(path); });
  return 0;
}
