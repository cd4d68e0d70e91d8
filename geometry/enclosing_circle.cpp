#include "geometry/enclosing_circle.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Min_circle_2.h>
#include <CGAL/Min_circle_2_traits_2.h>
#include <CGAL/Random.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rescueplan::geometry {
namespace {

// Exact constructions: the circle through three input points has a centre that is not a double, and the
// filtered inexact kernel could misjudge a point on the circle as outside.
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Min_circle_2_traits_2<Kernel>;
using MinCircle = CGAL::Min_circle_2<Traits>;

}  // namespace

Disc smallest_enclosing_disc(std::span<const Point> points) {
  if (points.empty()) throw std::invalid_argument("smallest_enclosing_disc: no points");
  std::vector<Kernel::Point_2> cgal_points;
  cgal_points.reserve(points.size());
  for (const Point& p : points) cgal_points.emplace_back(p.x, p.y);
  // Welzl's algorithm, randomised with a source seeded here: CGAL's default one is seeded by the clock.
  CGAL::Random random(1);
  const MinCircle mc(cgal_points.begin(), cgal_points.end(), true, random);
  const auto& circle = mc.circle();
  // The circle is unique, but the double that approximates its lazy exact centre depends on the order the
  // points were visited in: round the exact values instead, so that the result depends on the set only.
  const Point center{CGAL::to_double(CGAL::exact(circle.center().x())),
                     CGAL::to_double(CGAL::exact(circle.center().y()))};
  double radius = std::sqrt(CGAL::to_double(CGAL::exact(circle.squared_radius())));
  // Rounding the centre may move it by an ulp: grow the radius until every point is inside in doubles.
  for (const Point& p : points) radius = std::max(radius, distance(p, center));
  return {center, radius};
}

double polygon_area(std::span<const Point> ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
  return std::abs(twice) / 2.0;
}

}  // namespace rescueplan::geometry
