/// \file
/// libFuzzer harness: the bytes as a keypoint JSON file through read_source (io/source.hpp),
/// which reads it as OpenPose when it has "people", else as COCO-17 (io/keypoint_json.hpp), at
/// 30 Hz. ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/io/source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.json");
  SourceOptions options;
  options.rate_hz = 30.0;
  fuzz::expect_refusal_or_success([&] { (void)read_source(path, options); });
  return 0;
}
