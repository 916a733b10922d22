#include "sweepwatch/sweep/curve_set.hpp"

namespace sweepwatch {

bool CurveSet::same_layout(const CurveSet& o) const noexcept {
  if (points.size() != o.points.size() || curves.size() != o.curves.size() || labels.size() != o.labels.size()) return false;
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (curves[i].first != o.curves[i].first || curves[i].count != o.curves[i].count || curves[i].closed != o.curves[i].closed)
      return false;
  return true;
}

bool CurveSet::all_finite() const noexcept {
  for (const Eigen::Vector3d& p : points)
    if (!p.allFinite()) return false;
  return true;
}

}  // namespace sweepwatch
