/// \file
/// libFuzzer harness: the bytes as a scenario file through load_scenario (scenario/scenario.hpp),
/// which reads every file it names. The input is written to SCRATCH/scenarios/input.yaml beside
/// a link SCRATCH/data to the repository's data/, so that the bundled scenarios used as seeds
/// find their recordings and trajectories (`../data/...`) and the fuzzer gets past them.
/// ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz_input.hpp"
#include "sweepwatch/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  static const std::filesystem::path folder = [] {
    const std::filesystem::path root = fuzz::scratch_dir();
    std::filesystem::create_directories(root / "scenarios");
    std::filesystem::create_directory_symlink(SWEEPWATCH_SOURCE_DIR "/data", root / "data");
    return root / "scenarios";
  }();
  const auto path = fuzz::write_input(data, size, "input.yaml", folder);
  fuzz::expect_refusal_or_success([&] { (void)load_scenario(path); });
  return 0;
}
