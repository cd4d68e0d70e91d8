// Properties that any correct geodesic distance has, checked on seeded random scenes with overlapping,
// nested and scattered discs, for both vehicle kinds.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/random.h"
#include "geometry/clearance.h"
#include "geometry/obstacles.h"
#include "geometry/sampling.h"
#include "geometry/shortest_paths.h"

namespace rescueplan::geometry {
namespace {

struct Scene {
  std::vector<Obstacle> obstacles;
  double safety_distance = 0.0;
  std::vector<Point> points;
};

// Discs of radius 10..80 in a 1 km square (so they overlap often), points where no ground disc is.
Scene random_scene(std::uint64_t seed, int disc_count, int point_count) {
  Rng rng(seed);
  const auto coordinate = [&rng] { return rng.uniform(0.0, 1000.0); };
  Scene scene;
  scene.safety_distance = 5.0;
  for (int k = 0; k < disc_count; ++k)
    scene.obstacles.push_back({{{coordinate(), coordinate()}, rng.uniform(10.0, 80.0)}, rng.bernoulli(0.5)});
  const auto ground = blocking_discs(scene.obstacles, scene.safety_distance, VehicleKind::ground);
  while (static_cast<int>(scene.points.size()) < point_count) {
    const Point p{coordinate(), coordinate()};
    if (segment_is_clear(p, p, ground)) scene.points.push_back(p);
  }
  return scene;
}

class RandomScene : public ::testing::TestWithParam<std::uint64_t> {
 protected:
  void SetUp() override {
    scene_ = random_scene(GetParam(), 25, 12);
    air_discs_ = blocking_discs(scene_.obstacles, scene_.safety_distance, VehicleKind::air);
    ground_discs_ = blocking_discs(scene_.obstacles, scene_.safety_distance, VehicleKind::ground);
  }
  Scene scene_;
  std::vector<Disc> air_discs_;
  std::vector<Disc> ground_discs_;
};

constexpr double kSlack = 1e-7;  // metres, on a 1 km map

TEST_P(RandomScene, MatrixIsSymmetricAndAtLeastEuclidean) {
  const DistanceMatrix m = ShortestPaths(ground_discs_).distance_matrix(scene_.points);
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m(i, i), 0.0);
    for (std::size_t j = 0; j < m.size(); ++j) {
      EXPECT_EQ(m(i, j), m(j, i));
      EXPECT_GE(m(i, j), distance(scene_.points[i], scene_.points[j]) - kSlack);
    }
  }
}

TEST_P(RandomScene, SingleQueriesAreSymmetric) {
  const ShortestPaths paths(ground_discs_);
  for (std::size_t i = 0; i + 1 < scene_.points.size(); i += 2) {
    const auto forward = paths.distance(scene_.points[i], scene_.points[i + 1]);
    const auto backward = paths.distance(scene_.points[i + 1], scene_.points[i]);
    ASSERT_EQ(forward.has_value(), backward.has_value());
    if (forward) {
        EXPECT_NEAR(*forward, *backward, kSlack);
      }
  }
}

TEST_P(RandomScene, MatrixSatisfiesTheTriangleInequality) {
  const DistanceMatrix m = ShortestPaths(ground_discs_).distance_matrix(scene_.points);
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j)
      for (std::size_t k = 0; k < m.size(); ++k)
        if (m.reachable(i, j) && m.reachable(j, k)) {
          ASSERT_TRUE(m.reachable(i, k));
          EXPECT_LE(m(i, k), m(i, j) + m(j, k) + kSlack);
        }
}

TEST_P(RandomScene, AirIsNeverLongerThanGround) {
  const DistanceMatrix air = ShortestPaths(air_discs_).distance_matrix(scene_.points);
  const DistanceMatrix ground = ShortestPaths(ground_discs_).distance_matrix(scene_.points);
  for (std::size_t i = 0; i < air.size(); ++i)
    for (std::size_t j = 0; j < air.size(); ++j) {
      if (ground.reachable(i, j)) {
        ASSERT_TRUE(air.reachable(i, j));
        EXPECT_LE(air(i, j), ground(i, j) + kSlack);
      }
    }
}

TEST_P(RandomScene, PathsMatchTheMatrixAndEndAtTheQueryPoints) {
  const ShortestPaths paths(ground_discs_);
  const DistanceMatrix m = paths.distance_matrix(scene_.points);
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j) {
      const auto path = paths.path(scene_.points[i], scene_.points[j]);
      ASSERT_EQ(path.has_value(), m.reachable(i, j));
      if (!path) continue;
      EXPECT_NEAR(length(*path), m(i, j), kSlack);
      EXPECT_EQ(path->from, scene_.points[i]);
      EXPECT_EQ(path->to, scene_.points[j]);
      if (!path->pieces.empty()) {
        if (const auto* s = std::get_if<Segment>(&path->pieces.front())) {
          EXPECT_EQ(s->from, scene_.points[i]);
        }
        if (const auto* s = std::get_if<Segment>(&path->pieces.back())) {
          EXPECT_EQ(s->to, scene_.points[j]);
        }
      }
    }
}

TEST_P(RandomScene, SampledPolylinesAreClearAndWithinTheLengthTolerance) {
  for (const auto& discs : {air_discs_, ground_discs_}) {
    const ShortestPaths paths(discs);
    const DistanceMatrix m = paths.distance_matrix(scene_.points);
    const SamplingOptions options;  // 1e-3 relative per arc
    for (std::size_t i = 0; i < m.size(); ++i)
      for (std::size_t j = i + 1; j < m.size(); ++j) {
        const auto path = paths.path(scene_.points[i], scene_.points[j]);
        if (!path) continue;
        const Polyline polyline = sample(*path, paths.field(), options);
        EXPECT_EQ(polyline.front(), scene_.points[i]);
        EXPECT_EQ(polyline.back(), scene_.points[j]);
        EXPECT_GE(length(polyline), m(i, j) - kSlack);
        EXPECT_LE(length(polyline), m(i, j) * (1 + options.max_relative_extra_length) + kSlack);
        for (std::size_t k = 1; k < polyline.size(); ++k)
          ASSERT_TRUE(segment_is_clear(polyline[k - 1], polyline[k], discs)) << i << "->" << j << " segment " << k;
        EXPECT_GE(polyline_clearance(polyline, discs), 0.0);
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomScene, ::testing::Values(1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 10u));

}  // namespace
}  // namespace rescueplan::geometry
