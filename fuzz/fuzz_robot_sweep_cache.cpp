/// \file
/// libFuzzer harness: the bytes as a robot sweep cache through load_robot_sweep
/// (robot/robot_sweep_cache.hpp) with the key of the generated seed (fuzz_cache_key.hpp): once as
/// they are, once with their checksum made right, so that the fuzzer reaches the counts, voxels
/// and intervals behind it. ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_cache_key.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  static const RobotSweepKey key = fuzz::cache_key();
  const auto as_is = fuzz::write_input(data, size, "as_is.sweep");
  fuzz::expect_refusal_or_success([&] { (void)load_robot_sweep(as_is, key); });
  std::vector<unsigned char> bytes(data, data + size);
  fuzz::fix_checksum(bytes);
  const auto summed = fuzz::write_input(bytes.data(), bytes.size(), "summed.sweep");
  fuzz::expect_refusal_or_success([&] { (void)load_robot_sweep(summed, key); });
  return 0;
}
