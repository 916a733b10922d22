/// \file
/// libFuzzer harness: the bytes as a BVH file through read_bvh (io/bvh.hpp), default import
/// options. ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/io/bvh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.bvh");
  fuzz::expect_refusal_or_success([&] { (void)read_bvh(path); });
  return 0;
}
