// Waypoint thinning drops only what keeps the path clear of every blocking disc.

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "geometry/clearance.h"
#include "interchange/path_thinning.h"

namespace rescueplan::interchange {
namespace {

using geometry::Disc;
using geometry::Point;

TEST(ThinPath, DropsCollinearVerticesWhenNothingIsInTheWay) {
  const std::vector<Point> path{{0, 0}, {1, 0.01}, {2, 0}, {3, -0.01}, {4, 0}};
  const auto thinned = thin_path(path, {}, 0.1);
  ASSERT_EQ(thinned.size(), 2u);
  EXPECT_EQ(thinned.front(), path.front());
  EXPECT_EQ(thinned.back(), path.back());
}

TEST(ThinPath, KeepsPinnedVertices) {
  const std::vector<Point> path{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  const std::vector<std::size_t> pinned{2};
  const auto thinned = thin_path(path, {}, 1.0, pinned);
  ASSERT_EQ(thinned.size(), 3u);
  EXPECT_EQ(thinned[1], (Point{2, 0}));
}

TEST(ThinPath, KeepsVerticesWhoseShortcutWouldEnterADisc) {
  // A path bending 0.5 m around a disc: within a 1 m tolerance, but the shortcut crosses the disc.
  const std::vector<Disc> discs{{{5, 0}, 0.4}};
  const std::vector<Point> path{{0, 0}, {5, 0.5}, {10, 0}};
  EXPECT_EQ(thin_path(path, discs, 1.0).size(), 3u);
  EXPECT_EQ(thin_path(path, {}, 1.0).size(), 2u);
}

// A path around an inflated disc, sampled as the planner samples arcs: whatever the
// tolerance, the thinned path never enters the disc and keeps the plan's clearance (0: tangent).
TEST(ThinPath, ThinnedArcKeepsTheClearanceOfThePlan) {
  const std::vector<Disc> discs{{{0, 0}, 100.0}, {{400, 50}, 80.0}};
  // As geometry/sampling.h samples an arc: a circumscribed polygon, its edges tangent to the disc.
  std::vector<Point> path{{-300, 0}, {-200, 0.001}, {-150, 0}, {-100, 0}};
  const int steps = 60;
  const double step = std::numbers::pi / steps;
  for (int k = 0; k < steps; ++k) {
    const double a = std::numbers::pi + (k + 0.5) * step;  // lower half, west to east
    const double r = 100.0 / std::cos(step / 2.0) * (1.0 + 1e-12);
    path.push_back({r * std::cos(a), r * std::sin(a)});
  }
  path.push_back({100, 0});
  path.push_back({350, -50});  // on the way out, within a metre of the straight line
  path.push_back({600, -100});
  const double before = geometry::polyline_clearance(path, discs);
  ASSERT_GE(before, -1e-9);
  for (double tolerance : {0.0, 0.5, 5.0, 50.0, 1000.0}) {
    const auto thinned = thin_path(path, discs, tolerance);
    EXPECT_LE(thinned.size(), path.size());
    for (std::size_t i = 1; i < thinned.size(); ++i)
      EXPECT_TRUE(geometry::segment_is_clear(thinned[i - 1], thinned[i], discs)) << "tolerance " << tolerance;
    EXPECT_GE(geometry::polyline_clearance(thinned, discs), -1e-9) << "tolerance " << tolerance;
  }
  // With a generous tolerance, points between clear shortcuts do go.
  EXPECT_LT(thin_path(path, discs, 50.0).size(), path.size());
}

TEST(ThinPath, RandomPathsNeverLoseClearanceAndStayWithinTolerance) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-1000.0, 1000.0);
  const std::vector<Disc> discs{{{0, 0}, 150.0}, {{500, 500}, 120.0}, {{-400, 300}, 90.0}};
  int thinned_some = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Point> path;
    Point p{coord(rng), coord(rng)};
    for (int k = 0; k < 40; ++k) {
      Point next{p.x + coord(rng) / 20.0, p.y + coord(rng) / 20.0};
      if (!geometry::segment_is_clear(p, next, discs)) continue;
      path.push_back(p);
      p = next;
    }
    path.push_back(p);
    const double tolerance = 20.0;
    const auto thinned = thin_path(path, discs, tolerance);
    for (std::size_t i = 1; i < thinned.size(); ++i)
      EXPECT_TRUE(geometry::segment_is_clear(thinned[i - 1], thinned[i], discs));
    // Every dropped vertex lies within the tolerance of the thinned path.
    for (const Point& q : path) {
      double nearest = INFINITY;
      for (std::size_t i = 1; i < thinned.size(); ++i)
        nearest = std::min(nearest, geometry::distance_to_segment(q, thinned[i - 1], thinned[i]));
      if (thinned.size() > 1) {
        EXPECT_LE(nearest, tolerance + 1e-9);
      }
    }
    thinned_some += thinned.size() < path.size();
  }
  EXPECT_GT(thinned_some, 100);
}

}  // namespace
}  // namespace rescueplan::interchange
