#include "geometry/obstacles.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace rescueplan::geometry {
namespace {

const std::vector<Obstacle> kObstacles = {
    {{{0, 0}, 100}, true},   // "all"
    {{{500, 0}, 50}, false}, // "ground"
    {{{0, 500}, 10}, true},
};

TEST(BlockingDiscs, AirAvoidsOnlyAllObstaclesInflatedBySafetyDistance) {
  const auto discs = blocking_discs(kObstacles, 25.0, VehicleKind::air);
  ASSERT_EQ(discs.size(), 2u);
  EXPECT_EQ(discs[0], (Disc{{0, 0}, 125}));
  EXPECT_EQ(discs[1], (Disc{{0, 500}, 35}));
}

TEST(BlockingDiscs, GroundAvoidsEveryObstacleInInputOrder) {
  const auto discs = blocking_discs(kObstacles, 25.0, VehicleKind::ground);
  ASSERT_EQ(discs.size(), 3u);
  EXPECT_EQ(discs[1], (Disc{{500, 0}, 75}));
}

TEST(BlockingDiscs, RejectsNegativeSafetyDistanceAndRadius) {
  EXPECT_THROW(blocking_discs(kObstacles, -1.0, VehicleKind::air), std::invalid_argument);
  const std::vector<Obstacle> bad = {{{{0, 0}, -1}, true}};
  EXPECT_THROW(blocking_discs(bad, 0.0, VehicleKind::air), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::geometry
