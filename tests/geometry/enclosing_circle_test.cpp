// The smallest enclosing disc (CGAL's Min_circle_2) that replaces an obstacle polygon.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "geometry/enclosing_circle.h"

namespace rescueplan::geometry {
namespace {

TEST(SmallestEnclosingDisc, OfARectangleIsTheCircleThroughItsCorners) {
  const std::vector<Point> rect{{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  const Disc d = smallest_enclosing_disc(rect);
  EXPECT_NEAR(d.center.x, 2.0, 1e-12);
  EXPECT_NEAR(d.center.y, 1.5, 1e-12);
  EXPECT_NEAR(d.radius, 2.5, 1e-12);
}

TEST(SmallestEnclosingDisc, OfAnObtuseTriangleHasTheLongestSideAsDiameter) {
  const std::vector<Point> tri{{0, 0}, {10, 0}, {5, 1}};
  const Disc d = smallest_enclosing_disc(tri);
  EXPECT_NEAR(d.center.x, 5.0, 1e-12);
  EXPECT_NEAR(d.center.y, 0.0, 1e-12);
  EXPECT_NEAR(d.radius, 5.0, 1e-12);
}

TEST(SmallestEnclosingDisc, OnePointHasRadiusZeroAndNoneIsRefused) {
  const std::vector<Point> one{{3, 4}};
  EXPECT_EQ(smallest_enclosing_disc(one), (Disc{{3, 4}, 0.0}));
  EXPECT_THROW(smallest_enclosing_disc(std::vector<Point>{}), std::invalid_argument);
}

// Every point inside in doubles, and no smaller disc: some point lies on the boundary (within rounding).
TEST(SmallestEnclosingDisc, ContainsEveryPointOfRandomSetsAndTouchesOne) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> coord(1000.0, 300.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Point> points(3 + trial % 40);
    for (Point& p : points) p = {coord(rng), coord(rng)};
    const Disc d = smallest_enclosing_disc(points);
    double farthest = 0.0;
    for (const Point& p : points) {
      EXPECT_LE(distance(p, d.center), d.radius);
      farthest = std::max(farthest, distance(p, d.center));
    }
    EXPECT_NEAR(farthest, d.radius, 1e-9 * d.radius);
  }
}

// The smallest disc by brute force: the smallest of the circles on two points as diameter or through three
// points that holds every point.
double brute_force_radius(const std::vector<Point>& pts) {
  double best = INFINITY;
  auto consider = [&](Point c, double r) {
    for (const Point& p : pts)
      if (distance(p, c) > r * (1 + 1e-12) + 1e-12) return;
    best = std::min(best, r);
  };
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const Point c = 0.5 * (pts[i] + pts[j]);
      consider(c, distance(c, pts[i]));
      for (std::size_t k = j + 1; k < pts.size(); ++k) {
        const Point a = pts[i], b = pts[j], q = pts[k];
        const double d = 2.0 * (a.x * (b.y - q.y) + b.x * (q.y - a.y) + q.x * (a.y - b.y));
        if (std::abs(d) < 1e-12) continue;
        const double a2 = dot(a, a), b2 = dot(b, b), q2 = dot(q, q);
        const Point cc{(a2 * (b.y - q.y) + b2 * (q.y - a.y) + q2 * (a.y - b.y)) / d,
                       (a2 * (q.x - b.x) + b2 * (a.x - q.x) + q2 * (b.x - a.x)) / d};
        consider(cc, distance(cc, a));
      }
    }
  return best;
}

TEST(SmallestEnclosingDisc, MatchesBruteForceOnSmallRandomSets) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-500.0, 500.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Point> points(2 + trial % 10);
    for (Point& p : points) p = {coord(rng), coord(rng)};
    EXPECT_NEAR(smallest_enclosing_disc(points).radius, brute_force_radius(points), 1e-9);
  }
}

// The disc comes from an exact centre rounded to doubles. It was the lazy number's approximation, which
// depends on the order Welzl's algorithm visits the points, drawn from CGAL's default random source (seeded
// by the clock and advanced by every call): an imported GeoJSON circle's centre and radius changed in their
// last digits from one second to the next. Now the exact values are rounded: the set decides, not the order.
TEST(SmallestEnclosingDisc, IsTheSameToTheBitWhateverTheOrderOfRandomPoints) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coord(-700.0, 700.0);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Point> points(3 + trial % 12);
    for (Point& p : points) p = {coord(rng), coord(rng)};
    const Disc first = smallest_enclosing_disc(points);
    for (int order = 0; order < 10; ++order) {
      std::shuffle(points.begin(), points.end(), rng);
      const Disc again = smallest_enclosing_disc(points);
      ASSERT_EQ(again.center.x, first.center.x) << "trial " << trial << ", order " << order;
      ASSERT_EQ(again.center.y, first.center.y) << "trial " << trial << ", order " << order;
      ASSERT_EQ(again.radius, first.radius) << "trial " << trial << ", order " << order;
    }
  }
}

TEST(PolygonArea, IsTheShoelaceAreaEitherWayRound) {
  const std::vector<Point> ccw{{0, 0}, {4, 0}, {4, 3}, {0, 3}, {0, 0}};
  const std::vector<Point> cw{{0, 0}, {0, 3}, {4, 3}, {4, 0}};
  EXPECT_DOUBLE_EQ(polygon_area(ccw), 12.0);
  EXPECT_DOUBLE_EQ(polygon_area(cw), 12.0);
}

}  // namespace
}  // namespace rescueplan::geometry
