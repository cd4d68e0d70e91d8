#include "formulation/travel_matrices.h"

#include "formulation/geometry_profiles.h"

namespace rescueplan {
namespace {

// Euclidean model: the fixed distances of a benchmark file, else straight lines, the same for both kinds.
TravelMatrices straight_lines(const Instance& instance) {
  if (instance.fixed_distances()) return {instance.fixed_distances()->matrix, instance.fixed_distances()->matrix};
  DistanceMatrix m = straight_line_matrix(instance);
  return {m, m};
}

}  // namespace

TravelMatrices travel_matrices(const Instance& instance, const GeometryProfiles& profiles, DistanceModel model) {
  if (model == DistanceModel::euclidean) return straight_lines(instance);
  return {profiles.of(VehicleKind::air).matrix(), profiles.of(VehicleKind::ground).matrix()};
}

TravelMatrices travel_matrices(const Instance& instance, DistanceModel model) {
  if (model == DistanceModel::euclidean) return straight_lines(instance);
  return travel_matrices(instance, GeometryProfiles(instance), model);
}

}  // namespace rescueplan
