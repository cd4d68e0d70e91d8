#include "geometry/clearance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/random.h"
#include "geometry/obstacle_field.h"

namespace rescueplan::geometry {
namespace {

const std::vector<Disc> kUnitDisc = {{{0, 0}, 1}};

TEST(SegmentIsClear, SegmentTouchingTheCircleIsClear) {
  EXPECT_TRUE(segment_is_clear({-2, 1}, {2, 1}, kUnitDisc));
  EXPECT_TRUE(segment_is_clear({1, 0}, {5, 0}, kUnitDisc));  // starts on the circle, heads out
}

TEST(SegmentIsClear, SegmentCrossingTheInteriorIsNotClear) {
  EXPECT_FALSE(segment_is_clear({-2, 0.999999}, {2, 0.999999}, kUnitDisc));
  EXPECT_FALSE(segment_is_clear({1, 0}, {-5, 0}, kUnitDisc));  // starts on the circle, heads in
  EXPECT_FALSE(segment_is_clear({0.5, 0}, {0.5, 0}, kUnitDisc));  // a point inside
}

TEST(SegmentIsClear, EndpointsBeyondTheProjectionUseTheNearerEnd) {
  // The line through the segment cuts the disc, the segment itself stops short of it.
  EXPECT_TRUE(segment_is_clear({2, 0}, {5, 0}, kUnitDisc));
}

TEST(SegmentClearance, IsTheGapToTheNearestBoundaryAndNegativeInside) {
  const std::vector<Disc> discs = {{{0, 0}, 1}, {{10, 0}, 2}};
  EXPECT_DOUBLE_EQ(segment_clearance({-3, 3}, {3, 3}, discs), 2.0);
  EXPECT_DOUBLE_EQ(segment_clearance({5, -1}, {5, 1}, discs), 3.0);
  EXPECT_DOUBLE_EQ(segment_clearance({0, 0}, {0, 0}, discs), -1.0);
  EXPECT_LT(segment_clearance({-3, 0.5}, {3, 0.5}, discs), 0.0);
  const std::vector<Point> polyline = {{-3, 3}, {3, 3}, {3, 1.5}};
  EXPECT_DOUBLE_EQ(polyline_clearance(polyline, discs), 2.0);
}

TEST(ObstacleField, WithoutDiscsEverythingIsClear) {
  const ObstacleField field;
  EXPECT_TRUE(field.is_clear(Point{0, 0}));
  EXPECT_TRUE(field.is_clear({0, 0}, {1, 1}));
  EXPECT_EQ(field.clearance({0, 0}, {1, 1}), std::numeric_limits<double>::infinity());
}

TEST(ObstacleField, AgreesWithTheUnindexedPredicatesOnRandomSegments) {
  Rng rng(7);
  const auto coordinate = [&rng] { return rng.uniform(0.0, 1000.0); };
  std::vector<Disc> discs;
  for (int k = 0; k < 60; ++k) discs.push_back({{coordinate(), coordinate()}, rng.uniform(5.0, 60.0)});
  const ObstacleField field(discs);
  const auto wide = [&rng] { return rng.uniform(-200.0, 1200.0); };
  for (int k = 0; k < 3000; ++k) {
    const Point a{wide(), wide()};
    // Short, long, axis-parallel and degenerate segments.
    Point b{wide(), wide()};
    if (k % 4 == 1) b = {a.x + 30.0, a.y - 10.0};
    if (k % 4 == 2) b = {a.x, b.y};
    if (k % 4 == 3 && k % 8 == 3) b = a;
    ASSERT_EQ(field.is_clear(a, b), segment_is_clear(a, b, discs)) << k;
    ASSERT_DOUBLE_EQ(field.clearance(a, b), segment_clearance(a, b, discs)) << k;
    std::vector<std::size_t> entered;
    for (std::size_t d = 0; d < discs.size(); ++d)
      if (!segment_is_clear(a, b, std::span(&discs[d], 1))) entered.push_back(d);
    ASSERT_EQ(field.blocking(a, b), entered) << k;
    // near() is a candidate list: it holds every disc whose boundary is within the distance, in order.
    const double within = k % 3 == 0 ? 0.0 : 40.0;
    const std::vector<std::size_t> candidates = field.near(a, within);
    ASSERT_TRUE(std::is_sorted(candidates.begin(), candidates.end())) << k;
    for (std::size_t d = 0; d < discs.size(); ++d) {
      if (distance(a, discs[d].center) - discs[d].radius >= within) continue;
      ASSERT_TRUE(std::binary_search(candidates.begin(), candidates.end(), d)) << k << ", disc " << d;
    }
  }
}

}  // namespace
}  // namespace rescueplan::geometry
