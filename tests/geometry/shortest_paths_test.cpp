// Analytic cases: every expected length is derived by hand in the comment above its test.
#include "geometry/shortest_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/clearance.h"
#include "geometry/obstacles.h"
#include "geometry/sampling.h"

namespace rescueplan::geometry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-9;

// Tangent length from distance d to a circle of radius r, and the tangent point's angle off the centre line.
double tangent_length(double d, double r) { return std::sqrt(d * d - r * r); }
double tangent_angle(double d, double r) { return std::acos(r / d); }

double path_length_or_fail(const ShortestPaths& paths, Point a, Point b) {
  const auto path = paths.path(a, b);
  EXPECT_TRUE(path.has_value());
  if (!path) return -1.0;
  EXPECT_EQ(path->from, a);
  EXPECT_EQ(path->to, b);
  const auto d = paths.distance(a, b);
  EXPECT_TRUE(d.has_value());
  if (d) {
        EXPECT_NEAR(*d, length(*path), kTolerance);
      }
  // The sampled polyline keeps the clearance exactly.
  const Polyline polyline = sample(*path, paths.field());
  EXPECT_TRUE(segment_is_clear(polyline.front(), polyline.front(), paths.field().discs()));
  for (std::size_t k = 1; k < polyline.size(); ++k)
    EXPECT_TRUE(segment_is_clear(polyline[k - 1], polyline[k], paths.field().discs())) << k;
  return length(*path);
}

// Tangent, arc, tangent: 2 sqrt(d^2 - r^2) + r (pi - 2 acos(r / d)) for points at distance d either side.
TEST(ShortestPathAnalytic, OneDiscBetweenTwoPoints) {
  const ShortestPaths paths({{{0, 0}, 1}});
  const double d = 3.0, r = 1.0;
  const double expected = 2 * tangent_length(d, r) + r * (kPi - 2 * tangent_angle(d, r));
  EXPECT_NEAR(path_length_or_fail(paths, {-3, 0}, {3, 0}), expected, kTolerance);
}

// Asymmetric: the arc spans the angle psi between the two points seen from the centre, less both tangent angles.
TEST(ShortestPathAnalytic, OneDiscBetweenTwoPointsAtDifferentDistances) {
  const Disc disc{{10, 20}, 2};
  const ShortestPaths paths({disc});
  const Point a{6, 21}, b{13, 19.5};
  const double da = distance(a, disc.center), db = distance(b, disc.center);
  const double psi = std::acos(dot(a - disc.center, b - disc.center) / (da * db));
  const double expected = tangent_length(da, 2) + tangent_length(db, 2) +
                          2 * (psi - tangent_angle(da, 2) - tangent_angle(db, 2));
  EXPECT_NEAR(path_length_or_fail(paths, a, b), expected, kTolerance);
}

// Over the top of two unit discs 4 apart: tangent, arc to 90 degrees, the outer bitangent (length 4), mirrored.
TEST(ShortestPathAnalytic, TwoDiscsByTheirOuterBitangent) {
  const ShortestPaths paths({{{0, 0}, 1}, {{4, 0}, 1}});
  const double expected = 2 * tangent_length(3, 1) + 2 * (kPi / 2 - tangent_angle(3, 1)) + 4;
  EXPECT_NEAR(path_length_or_fail(paths, {-3, 0}, {7, 0}), expected, kTolerance);
}

// From the circle of the first disc at 120 degrees, clockwise to 60 degrees where the inner bitangent leaves
// (cos 60 = (r1 + r2) / d), along it (sqrt(d^2 - (r1 + r2)^2) = sqrt 12), then to 300 degrees on the second.
TEST(ShortestPathAnalytic, TwoDiscsByTheirInnerBitangent) {
  const ShortestPaths paths({{{0, 0}, 1}, {{4, 0}, 1}});
  const Point a{std::cos(2 * kPi / 3), std::sin(2 * kPi / 3)};
  const Point b{4 + std::cos(5 * kPi / 3), std::sin(5 * kPi / 3)};
  const double expected = 2 * kPi / 3 + std::sqrt(12.0);
  const auto path = paths.path(a, b);
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(length(*path), expected, kTolerance);
  EXPECT_EQ(path->from, a);
  EXPECT_EQ(path->to, b);
}

// Overlapping unit discs 1.5 apart: the union's top is bridged by the outer bitangent y = 1 (length 1.5),
// which passes above the circles' crossing point.
TEST(ShortestPathAnalytic, OverlappingPairBridgedByOuterBitangent) {
  const ShortestPaths paths({{{0, 0}, 1}, {{1.5, 0}, 1}});
  const double expected = 2 * tangent_length(3, 1) + 2 * (kPi / 2 - tangent_angle(3, 1)) + 1.5;
  EXPECT_NEAR(path_length_or_fail(paths, {-3, 0}, {4.5, 0}), expected, kTolerance);
}

// A disc inside another changes nothing, whether strictly inside or touching the outer circle from within.
TEST(ShortestPathAnalytic, NestedDiscIsInvisible) {
  const double expected = 2 * tangent_length(4, 2) + 2 * (kPi - 2 * tangent_angle(4, 2));
  for (const Disc inner : {Disc{{0.5, 0}, 0.5}, Disc{{1.5, 0}, 0.5}}) {
    const ShortestPaths paths({{{0, 0}, 2}, inner});
    EXPECT_NEAR(path_length_or_fail(paths, {-4, 0}, {4, 0}), expected, kTolerance);
    EXPECT_EQ(paths.statistics().discs, 1u);
  }
}

TEST(ShortestPathAnalytic, CoincidentDiscsActAsOne) {
  const ShortestPaths paths({{{0, 0}, 1}, {{0, 0}, 1}, {{0, 0}, 1}});
  const double expected = 2 * tangent_length(3, 1) + (kPi - 2 * tangent_angle(3, 1));
  EXPECT_NEAR(path_length_or_fail(paths, {-3, 0}, {3, 0}), expected, kTolerance);
}

// Eight discs of radius 1.5 on a circle of radius 3 overlap their neighbours (chord 2.30 < 3) and close a pocket.
TEST(ShortestPathAnalytic, PointEnclosedByOverlappingDiscsIsUnreachable) {
  std::vector<Disc> ring;
  for (int k = 0; k < 8; ++k) ring.push_back({{3 * std::cos(k * kPi / 4), 3 * std::sin(k * kPi / 4)}, 1.5});
  const ShortestPaths paths(ring);
  EXPECT_FALSE(paths.path({0, 0}, {10, 0}).has_value());
  EXPECT_FALSE(paths.distance({10, 0}, {0, 0}).has_value());
  // Inside the pocket, points still see each other.
  EXPECT_NEAR(path_length_or_fail(paths, {0, 0}, {0.5, 0.5}), std::sqrt(0.5), kTolerance);
}

TEST(ShortestPathAnalytic, PointStrictlyInsideADiscIsUnreachable) {
  const ShortestPaths paths({{{0, 0}, 1}});
  EXPECT_FALSE(paths.path({0.5, 0}, {3, 0}).has_value());
  EXPECT_FALSE(paths.path({3, 0}, {0.5, 0}).has_value());
}

TEST(ShortestPathAnalytic, ClearStraightLineIsTheSegment) {
  const ShortestPaths paths({{{0, 5}, 1}, {{0, 1}, 1}});  // the second touches the segment y = 0 at the origin
  const auto path = paths.path({-2, 0}, {2, 0});
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->pieces.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Segment>(path->pieces[0]));
  EXPECT_DOUBLE_EQ(length(*path), 4.0);
}

TEST(ShortestPathAnalytic, WithoutDiscsIsTheSegmentAndSamePointIsEmpty) {
  const ShortestPaths paths({});
  EXPECT_DOUBLE_EQ(*paths.distance({0, 0}, {3, 4}), 5.0);
  const auto same = paths.path({1, 1}, {1, 1});
  ASSERT_TRUE(same.has_value());
  EXPECT_TRUE(same->pieces.empty());
}

// (60, 80) lies exactly on the inflated circle of radius 50 + 50 (60^2 + 80^2 = 100^2). To the antipode the
// geodesic is half the circle; straight out it is the segment.
TEST(ShortestPathAnalytic, PointExactlyOnAnInflatedCircleIsReachable) {
  const std::vector<Obstacle> obstacles = {{{{0, 0}, 50}, true}};
  const ShortestPaths paths(blocking_discs(obstacles, 50.0, VehicleKind::air));
  EXPECT_NEAR(path_length_or_fail(paths, {60, 80}, {-60, -80}), kPi * 100, 1e-7);
  EXPECT_NEAR(path_length_or_fail(paths, {60, 80}, {60, 200}), 120.0, kTolerance);
  // To a hidden far point: the tangent from (-300, 0) plus the arc from its upper tangent point (at
  // pi - acos(r / d)) back to the start's angle.
  const double d = 300, r = 100;
  const double tangent_point_angle = kPi - tangent_angle(d, r);
  const double start_angle = std::atan2(80.0, 60.0);
  EXPECT_NEAR(path_length_or_fail(paths, {60, 80}, {-300, 0}),
              tangent_length(d, r) + r * std::abs(start_angle - tangent_point_angle), 1e-7);
}

// Unit discs touching at the origin leave a pinch that a path may pass (touching is clear). From (-0.5, -3)
// the path wraps the left disc to its rightmost point, crosses to the right disc there and leaves it
// symmetrically toward (0.5, 3): twice (tangent length + the arc from the tangent point to angle 0).
TEST(ShortestPathAnalytic, TangentDiscsLetAPathThroughTheirContactPoint) {
  const ShortestPaths paths({{{-1, 0}, 1}, {{1, 0}, 1}});
  const Point relative{0.5, -3};  // the start seen from the left centre
  const double d = norm(relative);
  const double tangent_point_angle = std::atan2(relative.y, relative.x) + tangent_angle(d, 1);
  const double expected = 2 * (tangent_length(d, 1) + std::abs(tangent_point_angle));
  const auto path = paths.path({-0.5, -3}, {0.5, 3});
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(length(*path), expected, kTolerance);
  // Straight through the contact point along the common tangent x = 0.
  EXPECT_NEAR(*paths.distance({0, -3}, {0, 3}), 6.0, kTolerance);
}

}  // namespace
}  // namespace rescueplan::geometry
