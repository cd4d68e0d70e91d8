#pragma once
// One CBC branch-and-cut run on a loaded model, the middle step of solve_milp. Internal to rescueplan::exact.

#include <OsiClpSolverInterface.hpp>
#include <limits>
#include <vector>

#include "formulation/termination.h"

namespace rescueplan::exact {

struct CbcLimits {
  Termination stop;   // its earliest deadline is CBC's wall-clock limit (none: no clock)
  int max_nodes = 0;  // 0: none
  int seed = 1;       // CBC's and Clp's random seeds (CBC treats 0 as "the time of day", so never 0)
  // Only solutions below it are sought (CBC's -cutoff): finishing without one proves that none exists.
  double cutoff = std::numeric_limits<double>::infinity();
};

struct CbcRun {
  bool has_solution = false, proven_optimal = false, proven_infeasible = false, stopped = false;
  std::vector<double> solution;
  double objective = std::numeric_limits<double>::infinity();
  double bound = -std::numeric_limits<double>::infinity();
  double root = -std::numeric_limits<double>::infinity();  // the root LP, before cuts
  int nodes = 0;
};

CbcRun run_cbc(const OsiClpSolverInterface& lp, const CbcLimits& limits, int log_level);

}  // namespace rescueplan::exact
