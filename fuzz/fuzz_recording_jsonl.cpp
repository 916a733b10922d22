/// \file
/// libFuzzer harness: the bytes as a sweepwatch JSONL recording through read_recording_jsonl
/// (io/recording_jsonl.hpp), strict and lenient. ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.jsonl");
  fuzz::expect_refusal_or_success([&] { (void)read_recording_jsonl(path, ReadPolicy::Strict); });
  fuzz::expect_refusal_or_success([&] { (void)read_recording_jsonl(path, ReadPolicy::Lenient); });
  return 0;
}
