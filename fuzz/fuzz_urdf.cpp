/// \file
/// libFuzzer harness: the bytes as a URDF file through load_urdf_robot (robot/robot_model.hpp:
/// urdfdom parses, sweepwatch extracts the six-joint chain), from "base" to "flange" as in the
/// seed. ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/robot/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.urdf");
  fuzz::expect_refusal_or_success([&] { (void)load_urdf_robot(path, "base", "flange"); });
  return 0;
}
