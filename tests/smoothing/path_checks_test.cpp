#include "smoothing/path_checks.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rescueplan::smoothing {
namespace {

using geometry::Point;

TEST(PathChecks, SegmentDistanceClampsToEnds) {
  EXPECT_DOUBLE_EQ(segment_point_distance({0, 0}, {10, 0}, {5, 3}), 3.0);
  EXPECT_DOUBLE_EQ(segment_point_distance({0, 0}, {10, 0}, {13, 4}), 5.0);
  EXPECT_DOUBLE_EQ(segment_point_distance({1, 1}, {1, 1}, {4, 5}), 5.0);
}

TEST(PathChecks, ClearanceIsSmallestGapOverSegmentsAndDiscs) {
  const std::vector<Point> path = {{0, 0}, {10, 0}, {10, 10}};
  const std::vector<geometry::Disc> discs = {{{5, 2}, 1.0}, {{12, 5}, 1.5}};
  EXPECT_NEAR(min_clearance(path, discs), 0.5, 1e-12);
}

TEST(PathChecks, TangentSegmentIsClearAndCrossingOneIsNot) {
  const std::vector<geometry::Disc> discs = {{{5, 2}, 2.0}};
  const DiscClearance clearance(discs);
  EXPECT_TRUE(clearance.is_segment_clear({0, 0}, {10, 0}));   // touches the disc at (5, 0)
  EXPECT_FALSE(clearance.is_segment_clear({0, 0.01}, {10, 0.01}));
  EXPECT_TRUE(clearance.is_segment_clear({0, 0.01}, {2, 0.01}));  // stops short of it
  EXPECT_TRUE(DiscClearance({}).is_path_clear(std::vector<Point>{{0, 0}, {1, 1}}));
}

TEST(PathChecks, AdmissibleRadiusOfRightAngleCorner) {
  // One 90 degree turn, tan(45 deg) = 1: each adjacent segment of length 10 admits radius 10.
  const std::vector<Point> path = {{0, 0}, {10, 0}, {10, 10}};
  EXPECT_NEAR(min_admissible_radius(path), 10.0, 1e-12);
  const std::vector<Point> straight = {{0, 0}, {5, 0}, {10, 0}};
  EXPECT_TRUE(std::isinf(min_admissible_radius(straight)));
}

TEST(PathChecks, CircumscribedPolygonAdmitsItsCircle) {
  // Vertices of a regular polygon circumscribed about a circle of radius 7 admit exactly 7.
  const int sides = 12;
  const double r = 7.0, vertex = r / std::cos(M_PI / sides);
  std::vector<Point> path;
  for (int k = 0; k <= sides / 2; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    path.push_back({vertex * std::cos(a), vertex * std::sin(a)});
  }
  const std::vector<double> radii = admissible_radii(path);
  for (std::size_t s = 1; s + 1 < radii.size(); ++s) EXPECT_NEAR(radii[s], r, 1e-9);
}

}  // namespace
}  // namespace rescueplan::smoothing
