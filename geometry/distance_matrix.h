#pragma once
// Pairwise geodesic lengths among a list of points, for one disc set. Made by
// ShortestPaths::distance_matrix; keeps what it needs to give the path of any pair afterwards.

#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "geometry/path.h"
#include "geometry/point.h"

namespace rescueplan::geometry {

namespace detail {
class VisibilityGraph;
struct MatrixData;
}

// Unreachable pairs hold +infinity.
inline bool is_reachable(double distance) { return std::isfinite(distance); }

class DistanceMatrix {
 public:
  std::size_t size() const;
  const std::vector<Point>& points() const;

  // Metres; +infinity when unreachable. Exactly symmetric; the diagonal is 0 except for a point strictly
  // inside a disc, which reaches nothing.
  double operator()(std::size_t from, std::size_t to) const;
  bool is_reachable(std::size_t from, std::size_t to) const { return geometry::is_reachable((*this)(from, to)); }
  // Row-major values, size() * size().
  std::span<const double> values() const;

  // The geodesic for the pair (recomputed on demand: one Dijkstra); nullopt when unreachable.
  // path(j, i) is path(i, j) reversed.
  std::optional<Path> path(std::size_t from, std::size_t to) const;

 private:
  friend class ShortestPaths;
  static DistanceMatrix compute(std::shared_ptr<const detail::VisibilityGraph> graph, std::span<const Point> points);
  explicit DistanceMatrix(std::shared_ptr<const detail::MatrixData> data) : data_(std::move(data)) {}

  std::shared_ptr<const detail::MatrixData> data_;
};

}  // namespace rescueplan::geometry
