#pragma once

// The entry points of the exact methods that run CBC, CLP or Ipopt, as the module rescueplan-exact.so
// exports them (core/solver_module.h): the executable reaches them through exact_module_stubs.cpp, tests
// and benchmarks link them directly.

#include "formulation/exact/branch_and_price.h"
#include "formulation/exact/column_generation.h"
#include "formulation/exact/milp.h"
#include "formulation/exact/set_partitioning_bound.h"

namespace rescueplan::exact {

struct ExactModule {
  static constexpr const char* name = "exact";
  static constexpr const char* needs = "CBC, CLP and Ipopt, for the MILP, the LP bounds and branch-and-price";
  decltype(&exact::solve_milp) solve_milp;
  decltype(&exact::column_generation_distance_bound) column_generation_distance_bound;
  decltype(&exact::column_generation_latency_bound) column_generation_latency_bound;
  decltype(&exact::column_generation_makespan_bound) column_generation_makespan_bound;
  decltype(&exact::enumerated_master_lp) enumerated_master_lp;
  decltype(&exact::solve_branch_and_price) solve_branch_and_price;
  decltype(&detail::set_partitioning_bound) set_partitioning_bound;
};

}  // namespace rescueplan::exact
