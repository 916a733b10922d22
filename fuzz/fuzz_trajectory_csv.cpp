/// \file
/// libFuzzer harness: the bytes as a robot joint trajectory CSV (t, q1..q6) through
/// read_joint_trajectory_csv (robot/joint_trajectory.hpp), which reads it with
/// read_numeric_csv. ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const auto path = fuzz::write_input(data, size, "input.csv");
  std::size_t cut_short_line = 0;
  fuzz::expect_refusal_or_success([&] { (void)read_joint_trajectory_csv(path, &cut_short_line); });
  return 0;
}
