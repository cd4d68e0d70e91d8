#pragma once
// `rescueplan gap`'s table: the exact methods and the bounds (formulation/exact/gap_report.h), and beside
// them every heuristic the pipeline runs, measured by the same geodesic matrices and the same gap formula.

#include <string>
#include <vector>

#include "formulation/exact/gap_report.h"
#include "formulation/instance.h"
#include "pipeline/solve_options.h"

namespace rescueplan::pipeline {

struct GapSettings {
  // "exact" (subset DP), "milp" (CBC), "bnp" (branch-and-price, total distance) and any allocation name;
  // CBC proves little within a minute on 15 tasks, so it is not among the defaults, nor is bnp (distance
  // only, and up to its time limit).
  std::vector<std::string> methods = {"exact", "random", "kmeans", "ga", "ega", "memetic"};
  SolveOptions heuristics;         // every heuristic's options, and the objective of the whole table
  double milp_time_limit_s = 60.0;  // for CBC
  double bnp_time_limit_s = 60.0;   // for branch-and-price
  double column_generation_time_limit_s = 30.0;  // for the column-generation bound; 0 leaves it out

  std::string invalid_reason() const;  // empty when valid
};

// Throws std::invalid_argument(invalid_reason()).
exact::GapReport gap(const Instance& instance, const GapSettings& settings);

// Whether some method found a feasible (or optimal) allocation: `gap` exits 1 when none did.
bool any_solved(const exact::GapReport& report);

}  // namespace rescueplan::pipeline
