// The geodesic against an independent reference: Dijkstra over the brute-force visibility graph of the
// discs' circumscribed polygons (vertices on a slightly larger circle, so polygon paths are clear). Every
// polygon path is a valid path, so it bounds the geodesic from above, and it approaches the geodesic as the
// polygons refine: with 90 vertices per circle the gap stays below a relative 2e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/random.h"
#include "geometry/clearance.h"
#include "geometry/shortest_paths.h"

namespace rescueplan::geometry {
namespace {

double polygon_visibility_distance(const std::vector<Disc>& discs, Point a, Point b, int vertices_per_circle) {
  std::vector<Point> v = {a, b};
  const double half_step = std::numbers::pi / vertices_per_circle;
  for (const Disc& d : discs)
    for (int k = 0; k < vertices_per_circle; ++k) {
      const double angle = 2 * half_step * k;
      const double radius = d.radius * (1 + 1e-7) / std::cos(half_step);
      const Point p{d.center.x + radius * std::cos(angle), d.center.y + radius * std::sin(angle)};
      if (segment_is_clear(p, p, discs)) v.push_back(p);
    }
  const std::size_t n = v.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  dist[0] = 0;
  for (;;) {  // O(n^2) Dijkstra: the reference should be obviously right, not fast
    std::size_t u = n;
    for (std::size_t k = 0; k < n; ++k)
      if (!done[k] && std::isfinite(dist[k]) && (u == n || dist[k] < dist[u])) u = k;
    if (u == n || u == 1) break;
    done[u] = true;
    for (std::size_t k = 0; k < n; ++k)
      if (!done[k] && dist[u] + distance(v[u], v[k]) < dist[k] && segment_is_clear(v[u], v[k], discs))
        dist[k] = dist[u] + distance(v[u], v[k]);
  }
  return dist[1];
}

TEST(IndependentReference, GeodesicMatchesPolygonVisibilityGraphOnOverlappingScenes) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Rng rng(seed);
    const auto coordinate = [&rng] { return rng.uniform(0.0, 1000.0); };
    std::vector<Disc> discs;
    for (int k = 0; k < 6; ++k) discs.push_back({{coordinate(), coordinate()}, rng.uniform(40.0, 160.0)});
    std::vector<Point> points;
    while (points.size() < 3) {
      const Point p{coordinate(), coordinate()};
      if (segment_is_clear(p, p, discs)) points.push_back(p);
    }
    const DistanceMatrix m = ShortestPaths(discs).distance_matrix(points);
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t j = i + 1; j < points.size(); ++j) {
        const double reference = polygon_visibility_distance(discs, points[i], points[j], 90);
        if (!std::isfinite(reference)) {
          EXPECT_FALSE(m.reachable(i, j)) << "seed " << seed;
          continue;
        }
        EXPECT_LE(m(i, j), reference + 1e-9) << "seed " << seed << " pair " << i << "," << j;
        EXPECT_LE(reference, m(i, j) * (1 + 2e-3)) << "seed " << seed << " pair " << i << "," << j;
      }
  }
}

}  // namespace
}  // namespace rescueplan::geometry
