#pragma once
// Internal: which parts of each circle lie on the boundary of the union of discs. Decided from the
// circle-circle intersection angles, never by sampling points along an arc.

#include <utility>
#include <vector>

#include "geometry/disc_index.h"
#include "geometry/point.h"

namespace rescueplan::geometry::detail {

class BoundaryArcs {
 public:
  // For every disc of `index`: the open angular intervals of its circle inside another disc's interior.
  // Discs must be pairwise distinct (coincident discs would cover each other entirely).
  static std::vector<BoundaryArcs> of_all(const DiscIndex& index);

  // No point of the circle is on the union's boundary except perhaps isolated touching points.
  bool fully_covered() const { return fully_covered_; }
  // The point at `angle` is not strictly inside another disc.
  bool is_free(double angle) const;
  // The arc from `start` counter-clockwise through `sweep` (>= 0) meets no covered interval, up to
  // `angle_tolerance` radians at each covered interval's ends (tangent points computed in floating point
  // may sit a rounding error past an intersection point).
  bool is_free(double start, double sweep) const;

  static constexpr double angle_tolerance = 1e-12;

 private:
  bool overlaps_covered(double lo, double hi) const;

  std::vector<std::pair<double, double>> covered_;  // merged, sorted by start, within [-1, 2 pi + 1]
  bool fully_covered_ = false;
};

}  // namespace rescueplan::geometry::detail
