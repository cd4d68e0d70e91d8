#pragma once
// The geometry of each vehicle kind, built once per instance (PyVRP's routing profiles): the tangent
// visibility graph among the discs that block the kind (geometry::ShortestPaths), the obstacle field of
// the same discs, and the kind's distance matrix over base (index 0) and tasks (1..n). The travel matrices,
// the geodesic and RRT* legs and the certificate all read one profile, so a planning run builds each graph
// once, in its geometry stage (pipeline/solve.cpp).
//
//   const GeometryProfiles profiles(instance);                 // both kinds: graphs and matrices
//   const KindGeometry& ground = profiles.of(VehicleKind::ground);
//   ground.matrix()(0, 3);                                     // metres, +infinity when unreachable
//   ground.paths().path(instance.location(0), instance.location(3));
//   ground.field().is_clear(a, b);

#include "core/distance_matrix.h"
#include "formulation/instance.h"
#include "formulation/travel_matrices.h"
#include "geometry/obstacle_field.h"
#include "geometry/shortest_paths.h"

namespace rescueplan {

class KindGeometry {
 public:
  KindGeometry(const Instance& instance, VehicleKind kind);
  // The profile of `instance` sharing the graph of `same_discs`, built for an instance with the same
  // blocking discs (other tasks): only the matrix is computed. Throws std::invalid_argument when the discs
  // differ.
  KindGeometry(const Instance& instance, const KindGeometry& same_discs);

  VehicleKind kind() const { return kind_; }
  // Exact geodesics among instance.blocking_discs(kind).
  const geometry::ShortestPaths& paths() const { return paths_; }
  // The validity checker for the same discs.
  const geometry::ObstacleField& field() const { return paths_.field(); }
  // The geodesic model's distances over base and tasks: the instance's fixed distances when it has them
  // (benchmark files), straight lines when it has no obstacles, else paths().distance_matrix.
  const DistanceMatrix& matrix() const { return matrix_; }

 private:
  VehicleKind kind_;
  geometry::ShortestPaths paths_;
  DistanceMatrix matrix_;
};

class GeometryProfiles {
 public:
  explicit GeometryProfiles(const Instance& instance);
  // The profiles of `instance` reusing the graphs of `same_map`, the profiles of an instance with the same
  // obstacles and safety distance (a replan's map, its remaining problem): each kind's matrix only.
  GeometryProfiles(const Instance& instance, const GeometryProfiles& same_map);

  const KindGeometry& of(VehicleKind kind) const { return kind == VehicleKind::air ? air_ : ground_; }

 private:
  KindGeometry air_;
  KindGeometry ground_;
};

// The travel matrices of `model` read off the profiles (geodesic: copies of their matrices), so that a
// caller that also builds legs builds each graph once. travel_matrices(instance, model) builds them itself.
TravelMatrices travel_matrices(const Instance& instance, const GeometryProfiles& profiles, DistanceModel model);

// Straight-line distances over base and tasks, ignoring obstacles (the paper's Eq. (5)).
DistanceMatrix straight_line_matrix(const Instance& instance);

}  // namespace rescueplan
