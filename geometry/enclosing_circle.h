#pragma once
// The smallest disc that contains a set of points: how an obstacle drawn as a polygon in a GIS becomes the
// circular obstacle the planner models (interchange/geojson_import.cpp).

#include <span>

#include "geometry/point.h"

namespace rescueplan::geometry {

// The smallest closed disc containing every point (Welzl's algorithm through CGAL's Min_circle_2, exact
// constructions, the centre and radius then rounded to double). The radius is then grown, if need be, to the
// largest distance from the rounded centre, so that every input point lies inside the returned disc in
// floating point too. One point gives radius 0; none throws std::invalid_argument.
Disc smallest_enclosing_disc(std::span<const Point> points);

// The area of a simple polygon (the shoelace formula), whichever way round its vertices run. The ring may
// repeat its first vertex at the end.
double polygon_area(std::span<const Point> ring);

}  // namespace rescueplan::geometry
