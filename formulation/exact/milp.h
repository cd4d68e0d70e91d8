#pragma once
// A compact MILP of the same allocation and sequencing problem, solved with CBC: the independent exact
// cross-check on small instances, and the anchor "what a user would reach for" on larger ones.
// Formulation (docs/exact.md): arcs x[k][i][j] per vehicle type, degree and per-type flow conservation,
// fleet counts on the base's out-arcs, MTZ order variables against subtours, big-M accumulators for
// distance (range), load (payload) and time (makespan variable z). Steps: milp_model.h builds the model and
// reads routes back, milp_cbc.h runs CBC.

#include <cstdint>
#include <string>

#include "formulation/assignment.h"
#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/termination.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct MilpOptions {
  Objective objective = Objective::makespan;
  // Wall-clock seconds for both phases together (objective, then the tie-break); 0: no clock. A run stopped
  // by it depends on the machine's speed and load.
  double time_limit_s = 0.0;
  // Branch-and-bound nodes per phase; 0: none. The default bounds a run without a time limit
  // deterministically: the same inputs and seed give the same result on every machine.
  int max_nodes = 2000;
  std::int64_t seed = 1;  // CBC's and Clp's random seeds
  int log_level = 0;      // CBC's log level: 0 silent
  bool tie_break = true;  // second phase: the other objective with the first held at its optimum

  std::string invalid_reason() const;  // empty when valid
};

struct MilpResult {
  // optimal: both phases proven (the first phase's optimum is held to within 1e-7 relative in the second);
  // feasible: an incumbent at a limit; timeout: none; infeasible: CBC proved the model infeasible.
  SolveResult solve;
  double incumbent = 0.0;   // the objective value of CBC's incumbent (first phase), +inf when none
  double best_bound = 0.0;  // CBC's proven lower bound on the first phase's objective
  double root_bound = 0.0;  // the LP relaxation at the root, before cuts
  int nodes = 0;            // branch-and-bound nodes of the first phase
};

// What of the instance or objective the compact MILP does not model (the mission model's sorties and
// deadlines, the latency objective), in words naming it; empty when it models everything asked.
std::string milp_unsupported(const Instance& instance, Objective objective);

// Method record: "allocation": "milp-cbc", "objective", "time_limit_s" (when > 0), "milp.max_nodes" (when
// > 0), "milp.seed". Throws std::invalid_argument for invalid options, and for what milp_unsupported names
// (never a wrong "optimal" for a model it does not solve).
MilpResult solve_milp(const Instance& instance, const TravelMatrices& travel, const MilpOptions& options);

}  // namespace rescueplan::exact
