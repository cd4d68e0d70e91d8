#pragma once
// Options of the standard GA and of the paper's EGA, with documented defaults (docs/heuristics.md).

#include <cstdint>
#include <string>

#include "formulation/plan.h"
#include "heuristics/fitness.h"

namespace rescueplan::heuristics {

// The run stops at the first of: max_generations, the time limit, or stall_generations without improvement.
// The time is read only between generations, so a run that does not hit the limit is identical, bit for
// bit, on any machine; a run stopped by the time limit depends on the machine's speed and may not be
// reproducible (its result records stop_reason "time_limit").
struct StopCondition {
  int max_generations = 200;  // G, also the G of the EGA's mutation decay
  double time_limit_s = 0.0;  // 0: none
  int stall_generations = 0;  // 0: none

  std::string invalid_reason() const;
  void record(MethodRecord& method, const std::string& prefix) const;
};

// The standard GA: tournament selection, PMX crossover, constant mutation probability, generational
// replacement (no elites; the best individual ever seen is still returned).
struct GaOptions {
  int population = 100;
  int tournament_size = 3;
  double crossover_rate = 0.9;  // probability that a pair of parents is crossed (else copied)
  double mutation_rate = 0.2;   // probability that an offspring is mutated; the EGA's mu0
  bool repair = true;           // run repair_routes on every new individual (the paper's repair step)
  Objective objective = Objective::distance;
  Penalties penalties;
  StopCondition stop;
  std::int64_t seed = -1;  // recorded only (the Rng passed in must come from it); -1: not recorded

  std::string invalid_reason() const;
  void record(MethodRecord& method, const std::string& prefix) const;
};

// The paper's EGA: the GA plus the adaptive mutation mu(g) = mu0 exp(-alpha g / G) (mu0 is
// ga.mutation_rate) and elite preservation of the best elite_percent % of each generation.
struct EgaOptions {
  GaOptions ga = default_ga();
  double alpha = 3.0;           // decay rate of the mutation probability
  double elite_percent = 10.0;  // E, in percent of the population (at least one elite when > 0)

  static GaOptions default_ga() {
    GaOptions g;
    g.mutation_rate = 0.5;  // mu0: starts high, ends at mu0 exp(-alpha) ~ 0.025
    return g;
  }
  std::string invalid_reason() const;
  void record(MethodRecord& method, const std::string& prefix) const;
};

}  // namespace rescueplan::heuristics
