#pragma once
// The methods `solve` (and `gap`) can run, chosen by name on the command line.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "formulation/assignment.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::app {

struct MethodChoice {
  std::string allocation = "constructive";
  std::string sequencing = "none";
  std::string paths = "geodesic";
  std::string objective = "makespan";
  std::string distances = "geodesic";
  std::uint64_t seed = 1;
  double time_limit_s = 0.0;  // 0: the method's own stopping rule only

  void add_to(CLI::App& command);
  DistanceModel distance_model() const {
    return distances == "euclidean" ? DistanceModel::euclidean : DistanceModel::geodesic;
  }
};

// Runs the chosen allocation and sequencing; records every option and the seed in result.method.
SolveResult solve_with(const Instance& instance, const TravelMatrices& travel, const MethodChoice& choice);

}  // namespace rescueplan::app
