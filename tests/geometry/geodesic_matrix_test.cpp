// ShortestPaths::distance_matrix: every entry agrees with the single queries, and the paths behind it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "core/random.h"
#include "geometry/shortest_paths.h"

namespace rescueplan::geometry {
namespace {

TEST(GeodesicMatrix, MatchesSingleQueriesAndMarksUnreachablePairs) {
  std::vector<Disc> discs = {{{0, 0}, 1}, {{4, 0}, 1}};
  // A closed ring of overlapping discs around (20, 0) makes its centre unreachable from outside.
  for (int k = 0; k < 8; ++k)
    discs.push_back({{20 + 3 * std::cos(k * std::numbers::pi / 4), 3 * std::sin(k * std::numbers::pi / 4)}, 1.5});
  const ShortestPaths paths(discs);
  const std::vector<Point> points = {{-3, 0}, {7, 0}, {3, 0}, {20, 0}, {0, 0.5}, {20.5, 0.5}, {2, 3}};
  const DistanceMatrix matrix = paths.distance_matrix(points);
  ASSERT_EQ(matrix.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < points.size(); ++j) {
      const auto single = paths.distance(points[i], points[j]);
      ASSERT_EQ(single.has_value(), matrix.reachable(i, j)) << i << "," << j;
      if (single) {
        EXPECT_NEAR(*single, matrix(i, j), 1e-9) << i << "," << j;
      }
      EXPECT_EQ(matrix(i, j), matrix(j, i));
      const auto path = paths.path(points[i], points[j]);
      ASSERT_EQ(path.has_value(), matrix.reachable(i, j));
      if (path) {
        EXPECT_NEAR(length(*path), matrix(i, j), 1e-9) << i << "," << j;
        EXPECT_EQ(path->from, points[i]);
        EXPECT_EQ(path->to, points[j]);
      }
    }
  }
  // (0, 0.5) is inside the first disc: it reaches nothing, not even itself.
  EXPECT_FALSE(matrix.reachable(4, 4));
  EXPECT_FALSE(matrix.reachable(0, 4));
  EXPECT_EQ(matrix(0, 4), std::numeric_limits<double>::infinity());
  // The ring's centre reaches the other pocket point, and nothing outside.
  EXPECT_NEAR(matrix(3, 5), std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(matrix.reachable(0, 3));
  EXPECT_DOUBLE_EQ(matrix(0, 0), 0.0);
}

TEST(GeodesicMatrix, AnyNumberOfThreadsGivesTheSameMatrix) {
  // Random overlapping discs and points, some inside: the rows dealt out to threads in turn must give
  // every entry bit for bit as one thread does.
  Rng rng(17);
  std::vector<Disc> discs;
  for (int k = 0; k < 30; ++k) discs.push_back({{rng.uniform(0, 100), rng.uniform(0, 100)}, rng.uniform(1, 8)});
  const ShortestPaths paths(discs);
  std::vector<Point> points;
  for (int k = 0; k < 150; ++k) points.push_back({rng.uniform(0, 100), rng.uniform(0, 100)});
  points.push_back(points[3]);  // a repeated point
  const DistanceMatrix one = paths.distance_matrix(points, 1);
  std::size_t unreachable = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j) unreachable += !one.reachable(i, j);
  EXPECT_GT(unreachable, 0u);  // some points fell inside a disc
  for (std::size_t threads : {2u, 3u, 7u, 0u}) {
    const DistanceMatrix many = paths.distance_matrix(points, threads);
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t j = 0; j < points.size(); ++j) {
        const double a = one(i, j), b = many(i, j);
        ASSERT_EQ(std::memcmp(&a, &b, sizeof(double)), 0) << i << "," << j << " threads " << threads;
      }
  }
}

TEST(GeodesicMatrix, EmptyAndSinglePointMatrices) {
  const ShortestPaths paths({{{0, 0}, 1}});
  EXPECT_EQ(paths.distance_matrix({}).size(), 0u);
  const std::vector<Point> one = {{5, 5}};
  const DistanceMatrix matrix = paths.distance_matrix(one);
  EXPECT_DOUBLE_EQ(matrix(0, 0), 0.0);
  EXPECT_THROW(matrix.at(0, 1), std::out_of_range);
}

}  // namespace
}  // namespace rescueplan::geometry
