#include "formulation/travel_matrices.h"

#include "geometry/shortest_paths.h"

namespace rescueplan {
namespace {

DistanceMatrix euclidean_matrix(const Instance& instance) {
  const std::size_t n = instance.num_tasks() + 1;
  DistanceMatrix m(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) m(i, j) = geometry::distance(instance.location(i), instance.location(j));
  return m;
}

}  // namespace

TravelMatrices travel_matrices(const Instance& instance, DistanceModel model) {
  if (instance.fixed_distances()) return {instance.fixed_distances()->matrix, instance.fixed_distances()->matrix};
  if (model == DistanceModel::euclidean || instance.obstacles().empty()) {
    DistanceMatrix m = euclidean_matrix(instance);
    return {m, m};
  }
  std::vector<geometry::Point> points;
  for (std::size_t i = 0; i <= instance.num_tasks(); ++i) points.push_back(instance.location(i));
  auto geodesic = [&](VehicleKind kind) {
    return geometry::ShortestPaths(instance.blocking_discs(kind)).distance_matrix(points);
  };
  return {geodesic(VehicleKind::air), geodesic(VehicleKind::ground)};
}

}  // namespace rescueplan
