#include "formulation/geometry_profiles.h"

#include <stdexcept>
#include <vector>

namespace rescueplan {
namespace {

DistanceMatrix geodesic_model_matrix(const Instance& instance, const geometry::ShortestPaths& paths) {
  if (instance.fixed_distances()) return instance.fixed_distances()->matrix;
  if (instance.obstacles().empty()) return straight_line_matrix(instance);
  std::vector<geometry::Point> points;
  for (std::size_t i = 0; i <= instance.num_tasks(); ++i) points.push_back(instance.location(i));
  return paths.distance_matrix(points);
}

}  // namespace

KindGeometry::KindGeometry(const Instance& instance, VehicleKind kind)
    : kind_(kind), paths_(instance.blocking_discs(kind)), matrix_(geodesic_model_matrix(instance, paths_)) {}

KindGeometry::KindGeometry(const Instance& instance, const KindGeometry& same_discs)
    : kind_(same_discs.kind_), paths_(same_discs.paths_), matrix_(geodesic_model_matrix(instance, paths_)) {
  if (instance.blocking_discs(kind_) != paths_.field().discs())
    throw std::invalid_argument("KindGeometry: the instance's obstacles are not those the graph was built for");
}

GeometryProfiles::GeometryProfiles(const Instance& instance)
    : air_(instance, VehicleKind::air), ground_(instance, VehicleKind::ground) {}

GeometryProfiles::GeometryProfiles(const Instance& instance, const GeometryProfiles& same_map)
    : air_(instance, same_map.air_), ground_(instance, same_map.ground_) {}

DistanceMatrix straight_line_matrix(const Instance& instance) {
  const std::size_t n = instance.num_tasks() + 1;
  DistanceMatrix m(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) m(i, j) = geometry::distance(instance.location(i), instance.location(j));
  return m;
}

}  // namespace rescueplan
