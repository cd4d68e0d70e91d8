#pragma once
// The paths stage's choice of legs: exact geodesics, or OMPL Informed-RRT* seeded by the run's seed, both
// over the geometry profiles the run built once.

#include <memory>
#include <vector>

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"
#include "formulation/leg_paths.h"
#include "paths/rrt_legs.h"
#include "pipeline/solve_options.h"

namespace rescueplan::pipeline {

class ChosenLegs {
 public:
  // Keeps references to `instance` and `profiles`.
  ChosenLegs(const Instance& instance, const GeometryProfiles& profiles, const SolveOptions& options);
  const LegPaths& legs() const { return *legs_; }
  // Every RRT* leg asked for, solved or not; empty for geodesic legs.
  std::vector<paths::LegReport> rrt_reports() const;

 private:
  std::unique_ptr<LegPaths> legs_;
  const paths::RrtLegs* rrt_ = nullptr;
};

}  // namespace rescueplan::pipeline
