#pragma once

// A random vector drawn component by component in order. Not Vector3d(d(rng), d(rng), d(rng)): a
// call's arguments are evaluated in an order the compiler chooses (g++ and clang++ differ), so such
// a line draws another sample under each, and a test's sample must be the same under both.

#include <Eigen/Core>

namespace sweepwatch::test {

/// Three draws of `d` from `rng`, as x, then y, then z.
template <class Distribution, class Engine>
Eigen::Matrix<typename Distribution::result_type, 3, 1> draw3(Distribution& d, Engine& rng) {
  const auto x = d(rng);
  const auto y = d(rng);
  const auto z = d(rng);
  return {x, y, z};
}

}  // namespace sweepwatch::test
