#pragma once

// The out-of-sequence oracle of the joint estimator's tests: the frames that have arrived so far,
// some after newer ones (late cameras), fed again from scratch in capture-time order.

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "sweepwatch/sim/tracker_simulator.hpp"

namespace sweepwatch::test {

/// Feeds `estimator` the first `arrived` deliveries of `in` (in order of arrival) sorted by capture
/// time, equal times in order of arrival.
template <class Estimator>
void feed_in_time_order(const std::vector<CameraDelivery>& in, std::size_t arrived, Estimator& estimator) {
  std::vector<std::size_t> order(arrived);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return in[a].frame.timestamp < in[b].frame.timestamp; });
  for (std::size_t i : order) static_cast<void>(estimator.update(in[i].frame));
}

}  // namespace sweepwatch::test
