#include "geometry/clearance.h"

#include <algorithm>
#include <limits>

#include "geometry/exact_predicates.h"

namespace rescueplan::geometry {

double distance_to_segment(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double squared = dot(ab, ab);
  if (squared == 0.0) return distance(p, a);
  const double t = std::clamp(dot(p - a, ab) / squared, 0.0, 1.0);
  return distance(p, a + t * ab);
}

bool segment_is_clear(Point a, Point b, std::span<const Disc> discs) {
  return std::none_of(discs.begin(), discs.end(), [&](const Disc& d) { return exact::segment_enters(a, b, d); });
}

double segment_clearance(Point a, Point b, std::span<const Disc> discs) {
  double best = std::numeric_limits<double>::infinity();
  for (const Disc& d : discs) best = std::min(best, distance_to_segment(d.center, a, b) - d.radius);
  return best;
}

double polyline_clearance(std::span<const Point> polyline, std::span<const Disc> discs) {
  double best = std::numeric_limits<double>::infinity();
  if (polyline.size() == 1) return segment_clearance(polyline[0], polyline[0], discs);
  for (std::size_t i = 1; i < polyline.size(); ++i)
    best = std::min(best, segment_clearance(polyline[i - 1], polyline[i], discs));
  return best;
}

}  // namespace rescueplan::geometry
