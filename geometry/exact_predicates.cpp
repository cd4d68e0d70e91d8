#include "geometry/exact_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace rescueplan::geometry::exact {
namespace {

// The module's one kernel choice: exact predicates on double coordinates.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using CgalSegment = Kernel::Segment_2;

CgalPoint to_cgal(Point p) { return {p.x, p.y}; }

}  // namespace

bool point_in_interior(Point p, const Disc& disc) {
  return CGAL::compare_squared_distance(to_cgal(p), to_cgal(disc.center), disc.radius * disc.radius) ==
         CGAL::SMALLER;
}

bool segment_enters(Point a, Point b, const Disc& disc) {
  if (a == b) return point_in_interior(a, disc);
  static const auto compare = Kernel().compare_squared_distance_2_object();
  return compare(to_cgal(disc.center), CgalSegment(to_cgal(a), to_cgal(b)), disc.radius * disc.radius) ==
         CGAL::SMALLER;
}

bool heads_inward(Point p, Point q, Point center) {
  return CGAL::angle(to_cgal(q), to_cgal(p), to_cgal(center)) == CGAL::ACUTE;
}

PairContact classify_pair(const Disc& first, const Disc& second) {
  const double sum = first.radius + second.radius;
  switch (CGAL::compare_squared_distance(to_cgal(first.center), to_cgal(second.center), sum * sum)) {
    case CGAL::LARGER: return PairContact::separate;
    case CGAL::EQUAL: return PairContact::externally_tangent;
    default: return PairContact::overlapping;
  }
}

}  // namespace rescueplan::geometry::exact
