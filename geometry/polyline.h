#pragma once

#include <span>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::geometry {

using Polyline = std::vector<Point>;

// The length of a polyline: the sum of its straight segments.
inline double length(std::span<const Point> polyline) {
  double total = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) total += distance(polyline[i - 1], polyline[i]);
  return total;
}

}  // namespace rescueplan::geometry
