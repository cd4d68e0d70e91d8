#pragma once
// One travel-distance matrix per vehicle kind (PyVRP's routing profiles): every method reads distances here,
// never a kind flag inside its loops.

#include "core/distance_matrix.h"
#include "formulation/instance.h"

namespace rescueplan {

enum class DistanceModel {
  geodesic,   // exact shortest collision-free paths (geometry's tangent visibility graph)
  euclidean,  // straight lines, ignoring obstacles: the paper's Eq. (5), literally
};

struct TravelMatrices {
  DistanceMatrix air;
  DistanceMatrix ground;

  const DistanceMatrix& of(VehicleKind kind) const { return kind == VehicleKind::air ? air : ground; }
};

// Over base (index 0) and tasks (1..n). Instances with fixed distances use them for both kinds, whatever
// the model.
TravelMatrices travel_matrices(const Instance& instance, DistanceModel model);

}  // namespace rescueplan
