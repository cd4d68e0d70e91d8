#pragma once
// Task allocation by the standard GA and by the paper's EGA (Section 3.1, Algorithm 1).

#include <cstdint>
#include <string>
#include <vector>

#include "core/random.h"
#include "formulation/assignment.h"
#include "heuristics/genetic_options.h"

namespace rescueplan::heuristics {

struct EvolutionResult {
  SolveResult result;                   // the best individual ever seen
  std::vector<double> convergence;      // best fitness so far after each generation; [0]: initial population
  std::vector<double> generation_best;  // best fitness within each generation's population
  int generations = 0;                  // generations run
  std::int64_t evaluations = 0;         // fitness evaluations
  std::string stop_reason;              // "max_generations", "time_limit" or "stall"
};

// Status: feasible when the best individual respects payload and range; otherwise infeasible with the
// first violation as reason, or timeout when the time limit stopped the run. Throws std::invalid_argument
// for invalid options. Method record: "allocation": "ga" / "ega" and every option under "ga." / "ega.".
EvolutionResult allocate_ga(const Instance& instance, const TravelMatrices& travel, const GaOptions& options, Rng& rng);
EvolutionResult allocate_ega(const Instance& instance, const TravelMatrices& travel, const EgaOptions& options, Rng& rng);

// The EGA's mutation probability mu(g) = mu0 exp(-alpha g / G); G = 0 gives mu0.
double adaptive_mutation_rate(double mu0, double alpha, int generation, int max_generations);

}  // namespace rescueplan::heuristics
