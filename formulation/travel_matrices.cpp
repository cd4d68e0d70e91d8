#include "formulation/travel_matrices.h"

#include <stdexcept>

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
  throw std::logic_error("geodesic distances: geometry module not linked yet");
}

}  // namespace rescueplan
