#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/path.h"
#include "geometry/sampling.h"
#include "geometry/turning_radius.h"

namespace rescueplan::geometry {
namespace {

double smallest(const std::vector<double>& radii) {
  double r = std::numeric_limits<double>::infinity();
  for (double s : radii) r = std::min(r, s);
  return r;
}



TEST(TurningRadius, StraightLineAdmitsAnyRadius) {
  const std::vector<Point> line{{0, 0}, {10, 0}, {20, 0}, {35, 0}};
  EXPECT_TRUE(std::isinf(smallest(admissible_radii(line))));
}

TEST(TurningRadius, RightAngleCornerAdmitsShorterSegmentOverTanOfHalfTurn) {
  // One 90 degree turn between segments of 10 and 30 m: tan(45 deg) = 1, so the 10 m segment admits 10 m.
  const std::vector<Point> corner{{0, 0}, {10, 0}, {10, 30}};
  EXPECT_NEAR(smallest(admissible_radii(corner)), 10.0, 1e-12);
}

TEST(TurningRadius, ReversalAdmitsNothing) {
  const std::vector<Point> back{{0, 0}, {10, 0}, {0, 0}};
  EXPECT_LT(smallest(admissible_radii(back)), 1e-9);
}

TEST(TurningRadius, CircumscribedPolygonOfAnArcAdmitsTheArcRadius) {
  // A geodesic written as docs/formats.md says: tangent line, arc of radius 100 as a circumscribed polygon,
  // tangent line. The measure must accept radius 100 (up to rounding) and nothing much larger.
  Path path;
  path.from = {-300, 100};
  path.to = {300, 100};
  path.pieces.push_back(Segment{{-300, 100}, {0, 100}});
  path.pieces.push_back(Arc{{0, 0}, 100.0, std::numbers::pi / 2, -std::numbers::pi / 2});
  path.pieces.push_back(Segment{{100, 0}, {100, -300}});
  path.to = {100, -300};
  for (double tolerance : {1e-2, 1e-3, 1e-4}) {
    SamplingOptions options;
    options.max_relative_extra_length = tolerance;
    const Polyline polyline = sample(path, options);
    const double r = smallest(admissible_radii(polyline));
    EXPECT_GE(r, 100.0 * (1 - 1e-7)) << tolerance;  // rounding of tan and of the vertices
    EXPECT_LE(r, 100.0 * (1 + 1e-6)) << tolerance;
  }
}

TEST(TurningRadius, RepeatedPointsAreIgnored) {
  const std::vector<Point> p{{0, 0}, {10, 0}, {10, 0}, {10, 30}};
  EXPECT_NEAR(smallest(admissible_radii(p)), 10.0, 1e-12);
}

TEST(CurvatureProfile, OnePiecePerSegmentSkippingRepeatedPoints) {
  // Segments of 10, 0 (repeated point) and 30 m around one right angle: pieces [0, 10] and [10, 40].
  const std::vector<Point> p{{0, 0}, {10, 0}, {10, 0}, {10, 30}};
  const std::vector<CurvatureSample> profile = curvature_profile(p);
  ASSERT_EQ(profile.size(), 2u);
  EXPECT_DOUBLE_EQ(profile[0].from_m, 0.0);
  EXPECT_DOUBLE_EQ(profile[0].to_m, 10.0);
  EXPECT_DOUBLE_EQ(profile[1].from_m, 10.0);
  EXPECT_DOUBLE_EQ(profile[1].to_m, 40.0);
  EXPECT_NEAR(profile[0].curvature_per_m, 1.0 / 10.0, 1e-12);  // 10 m / tan(45 deg)
  EXPECT_NEAR(profile[1].curvature_per_m, 1.0 / 30.0, 1e-12);
}

TEST(CurvatureProfile, ArcSamplesSitAtTheArcCurvatureAndStraightsAtZero) {
  Path path;
  path.from = {-300, 100};
  path.pieces.push_back(Segment{{-300, 100}, {0, 100}});
  path.pieces.push_back(Arc{{0, 0}, 100.0, std::numbers::pi / 2, -std::numbers::pi / 2});
  path.pieces.push_back(Segment{{100, 0}, {100, -300}});
  path.to = {100, -300};
  const Polyline polyline = sample(path, SamplingOptions{});
  const std::vector<CurvatureSample> profile = curvature_profile(polyline);
  double largest = 0.0, along = 0.0, length = 0.0;
  for (const CurvatureSample& s : profile) {
    EXPECT_DOUBLE_EQ(s.from_m, along);  // contiguous pieces
    EXPECT_GT(s.to_m, s.from_m);
    along = s.to_m;
    largest = std::max(largest, s.curvature_per_m);
  }
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) length += distance(polyline[i], polyline[i + 1]);
  EXPECT_NEAR(largest, 1.0 / 100.0, 1e-8);
  EXPECT_EQ(profile.size(), polyline.size() - 1);
  EXPECT_NEAR(profile.back().to_m, length, 1e-9 * length);
}

}  // namespace
}  // namespace rescueplan::geometry
