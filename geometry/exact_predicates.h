#pragma once
// Internal: the few exact predicates the module decides with. Declared on plain types so that no header
// includes CGAL; exact_predicates.cpp implements them with CGAL's Epick kernel (filtered, exact signs).
//
// A disc's open interior is { p : |p - center|^2 < r^2 }, with r^2 the double nearest to radius * radius
// (CGAL circles are defined by their squared radius). Touching the boundary is clear.

#include "geometry/point.h"

namespace rescueplan::geometry::exact {

// The point lies in the open interior of the disc.
bool point_in_interior(Point p, const Disc& disc);

// The closed segment [a, b] meets the open interior: the squared distance from the centre to the segment is
// smaller than r^2. A degenerate segment (a == b) is the point a.
bool segment_enters(Point a, Point b, const Disc& disc);

// For a segment from `p`, a point taken to lie on the disc's circle, to `q`: it enters the open interior
// exactly when it heads inward, i.e. the angle q-p-center is acute. Used where p is on the circle only up
// to rounding, so that the squared-distance test cannot decide it.
bool heads_inward(Point p, Point q, Point center);

enum class PairContact { separate, externally_tangent, overlapping };
// Compares |c1 - c2|^2 with (r1 + r2)^2 (rounded to double): the exact sign decides tangency.
PairContact classify_pair(const Disc& first, const Disc& second);

}  // namespace rescueplan::geometry::exact
