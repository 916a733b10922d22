// A program outside the project that links the installed sweepwatch::core.
#include <iostream>

#include <sweepwatch/skeleton/body_profile.hpp>
#include <sweepwatch/skeleton/joint.hpp>

int main() {
  const auto profile = sweepwatch::default_adult_profile();
  const bool ok = sweepwatch::joint_name(sweepwatch::Joint::LWrist) == "l_wrist" &&
                  profile[sweepwatch::Segment::LThigh].nominal_m > 0.3;
  std::cout << (ok ? "consumer ok" : "consumer FAILED") << "\n";
  return ok ? 0 : 1;
}
