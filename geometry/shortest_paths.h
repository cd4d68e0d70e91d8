#pragma once
// Geodesics among circular obstacles: exact shortest paths over the tangent visibility graph.
//
//   ShortestPaths paths(blocking_discs(obstacles, safety, VehicleKind::ground));   // graph built once
//   std::optional<Path> p = paths.path(a, b);                                    // nullopt: unreachable
//   DistanceMatrix m = paths.distance_matrix(points);                            // base + tasks
//   std::optional<Path> q = paths.path(points[i], points[j]);                    // the path behind m(i, j)
//
// Method, conventions and tolerances: docs/geometry.md.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/distance_matrix.h"
#include "geometry/obstacle_field.h"
#include "geometry/path.h"
#include "geometry/point.h"

namespace rescueplan::geometry {

namespace detail {
class VisibilityGraph;
}

struct GraphStatistics {
  std::size_t discs = 0;  // distinct discs with some boundary on the union (the graph's circles)
  std::size_t nodes = 0;  // tangent points
  std::size_t edges = 0;  // directed edges: tangent segments and boundary arcs, each counted both ways
};

class ShortestPaths {
 public:
  // Builds the visibility graph among `blocking_discs` (already inflated; typically blocking_discs(...)).
  explicit ShortestPaths(std::vector<Disc> blocking_discs);

  // The geodesic length from `from` to `to`; nullopt when no path exists (an end strictly inside a disc,
  // or enclosed by overlapping discs).
  std::optional<double> distance(Point from, Point to) const;
  // The geodesic itself: segments and arcs from exactly `from` to exactly `to`.
  std::optional<Path> path(Point from, Point to) const;

  // All pairwise geodesic lengths among `points` (one Dijkstra per point over the shared graph), in metres,
  // +infinity when unreachable. Exactly symmetric; the diagonal is 0 except for a point strictly inside a
  // disc, which reaches nothing. The path behind m(i, j) is path(points[i], points[j]). The rows are
  // computed on `threads` threads (0: one per core, at most one per 64 points); every entry is the same
  // for any number.
  DistanceMatrix distance_matrix(std::span<const Point> points, std::size_t threads = 0) const;

  // The validity checker for the same disc set.
  const ObstacleField& field() const { return field_; }
  GraphStatistics statistics() const;

 private:
  std::shared_ptr<const detail::VisibilityGraph> graph_;
  ObstacleField field_;
};

}  // namespace rescueplan::geometry
