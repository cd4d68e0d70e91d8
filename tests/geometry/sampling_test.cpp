#include "geometry/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/clearance.h"
#include "geometry/shortest_paths.h"

namespace rescueplan::geometry {
namespace {

TEST(Sampling, ArcBecomesACircumscribedPolygonWithinTheLengthTolerance) {
  const Disc disc{{0, 0}, 100};
  const Path path{{100, 0}, {-100, 0}, {Arc{disc.center, disc.radius, 0.0, std::numbers::pi}}};
  for (double tolerance : {1e-1, 1e-2, 1e-3, 1e-5}) {
    const Polyline polyline = sample(path, SamplingOptions{tolerance});
    EXPECT_EQ(polyline.front(), path.from);
    EXPECT_EQ(polyline.back(), path.to);
    EXPECT_GE(length(polyline), length(path));
    EXPECT_LE(length(polyline), length(path) * (1 + tolerance) + 1e-6);
    for (std::size_t k = 1; k < polyline.size(); ++k)
      EXPECT_GE(distance_to_segment(disc.center, polyline[k - 1], polyline[k]), disc.radius - 1e-9);
    const std::vector<Disc> discs = {disc};
    EXPECT_TRUE(segment_is_clear(polyline[0], polyline[1], discs));
  }
}

TEST(Sampling, SegmentsStayAsTheyAre) {
  const Path path{{0, 0}, {3, 4}, {Segment{{0, 0}, {3, 4}}}};
  const Polyline polyline = sample(path);
  ASSERT_EQ(polyline.size(), 2u);
  EXPECT_EQ(polyline[1], (Point{3, 4}));
}

TEST(Sampling, RejectsANonPositiveTolerance) {
  const Path path{{0, 0}, {1, 0}, {Segment{{0, 0}, {1, 0}}}};
  EXPECT_THROW(sample(path, SamplingOptions{0.0}), std::invalid_argument);
  EXPECT_FALSE(SamplingOptions{-1.0}.validate().empty());
  EXPECT_TRUE(SamplingOptions{}.validate().empty());
}

// A small disc 0.05 above the top of a large one, and a path over the top (it is shorter than below from
// points above the centre line): with a coarse tolerance the polygon's corner bulges 10 (1 / cos(d / 2) - 1)
// past the circle and would cut the small disc; checking against the field subdivides that arc.
TEST(Sampling, RefinesArcsWhosePolygonWouldCutANearbyDisc) {
  const std::vector<Disc> discs = {{{0, 0}, 10}, {{0, 11.05}, 1}};
  const ShortestPaths paths(discs);
  const auto path = paths.path({-30, 4}, {30, 4});
  ASSERT_TRUE(path.has_value());
  const SamplingOptions coarse{5e-2};
  const Polyline polyline = sample(*path, paths.field(), coarse);
  EXPECT_TRUE(paths.field().is_clear(polyline));
  for (std::size_t k = 1; k < polyline.size(); ++k)
    EXPECT_TRUE(segment_is_clear(polyline[k - 1], polyline[k], discs)) << k;
  EXPECT_FALSE(paths.field().is_clear(sample(*path, coarse)));  // the refinement was needed
  EXPECT_LE(length(polyline), length(*path) * (1 + coarse.max_relative_extra_length) + 1e-6);
}

}  // namespace
}  // namespace rescueplan::geometry
