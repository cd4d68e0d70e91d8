#include "geometry/boundary_arcs.h"

#include <algorithm>
#include <cmath>

#include "geometry/tangents.h"

namespace rescueplan::geometry::detail {

std::vector<BoundaryArcs> BoundaryArcs::of_all(const DiscIndex& index) {
  const auto& discs = index.discs();
  std::vector<BoundaryArcs> result(discs.size());
  std::vector<int> neighbours;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const Disc& disc = discs[i];
    BoundaryArcs& arcs = result[i];
    const double reach = disc.radius + index.max_radius();
    neighbours.clear();
    index.for_each_near({{disc.center.x - reach, disc.center.y - reach}, {disc.center.x + reach, disc.center.y + reach}},
                        [&](int k) { neighbours.push_back(k); });
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    std::vector<std::pair<double, double>> intervals;
    for (int k : neighbours) {
      if (static_cast<std::size_t>(k) == i) continue;
      const Disc& other = discs[k];
      const Point v = other.center - disc.center;
      const double d = norm(v);
      if (d >= disc.radius + other.radius) continue;  // disjoint or externally tangent
      if (d + other.radius <= disc.radius) continue;  // the other disc lies inside this one
      if (d + disc.radius <= other.radius) {          // this circle lies inside (or touches from inside)
        arcs.fully_covered_ = true;
        break;
      }
      // The circles cross at angles toward +- half about the direction to the other centre (law of cosines).
      const double half = std::acos(
          std::clamp((d * d + disc.radius * disc.radius - other.radius * other.radius) / (2.0 * d * disc.radius),
                     -1.0, 1.0));
      const double lo = angle_of(v) - half;
      const double start = lo < 0.0 ? lo + two_pi : lo;
      const double end = start + 2.0 * half;
      if (end <= two_pi) {
        intervals.emplace_back(start, end);
      } else {  // wraps past angle 0: split, overlapping the cut so that angle 0 stays covered
        intervals.emplace_back(start, two_pi + 1.0);
        intervals.emplace_back(-1.0, end - two_pi);
      }
    }
    if (arcs.fully_covered_) continue;
    std::sort(intervals.begin(), intervals.end());
    for (const auto& interval : intervals) {
      if (!arcs.covered_.empty() && interval.first < arcs.covered_.back().second)
        arcs.covered_.back().second = std::max(arcs.covered_.back().second, interval.second);
      else
        arcs.covered_.push_back(interval);
    }
    // Covered from before 0 to past 2 pi without a gap: nothing of the circle is on the boundary.
    if (!arcs.covered_.empty() && arcs.covered_.front().first < 0.0 && arcs.covered_.front().second > two_pi)
      arcs.fully_covered_ = true;
  }
  return result;
}

bool BoundaryArcs::overlaps_covered(double lo, double hi) const {
  // The first interval that ends after lo (+ tolerance) is the only candidate that could start before hi.
  auto it = std::upper_bound(covered_.begin(), covered_.end(), lo + angle_tolerance,
                             [](double value, const auto& interval) { return value < interval.second; });
  return it != covered_.end() && it->first < hi - angle_tolerance;
}

bool BoundaryArcs::is_free(double angle) const { return is_free(angle, 0.0); }

bool BoundaryArcs::is_free(double start, double sweep) const {
  if (fully_covered_) return false;
  double lo = std::fmod(start, two_pi);
  if (lo < 0.0) lo += two_pi;
  const double hi = lo + sweep;
  if (hi <= two_pi) return !overlaps_covered(lo, hi);
  return !overlaps_covered(lo, two_pi) && !overlaps_covered(0.0, hi - two_pi);
}

}  // namespace rescueplan::geometry::detail
