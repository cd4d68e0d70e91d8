// The executable's definitions of the exact methods that need CBC, CLP or Ipopt: each loads
// rescueplan-exact.so on first use and calls its own (core/solver_module.h).
#include "core/solver_module.h"
#include "formulation/exact/exact_module.h"

namespace rescueplan::exact {
MilpResult solve_milp(const Instance& instance, const TravelMatrices& travel, const MilpOptions& options) {
  return solver_module::table<ExactModule>().solve_milp(instance, travel, options);
}

ColumnGenerationResult column_generation_distance_bound(const Instance& instance, const TravelMatrices& travel,
                                                        const ColumnGenerationOptions& options) {
  return solver_module::table<ExactModule>().column_generation_distance_bound(instance, travel, options);
}

ColumnGenerationResult column_generation_latency_bound(const Instance& instance, const TravelMatrices& travel,
                                                       const ColumnGenerationOptions& options) {
  return solver_module::table<ExactModule>().column_generation_latency_bound(instance, travel, options);
}

ColumnGenerationResult column_generation_makespan_bound(const Instance& instance, const TravelMatrices& travel,
                                                        const ColumnGenerationOptions& options, double proven_lower,
                                                        double upper_bound) {
  return solver_module::table<ExactModule>().column_generation_makespan_bound(instance, travel, options, proven_lower,
                                                                             upper_bound);
}

double enumerated_master_lp(const Instance& instance, const TravelMatrices& travel) {
  return solver_module::table<ExactModule>().enumerated_master_lp(instance, travel);
}

BranchAndPriceResult solve_branch_and_price(const Instance& instance, const TravelMatrices& travel,
                                            const BranchAndPriceOptions& options, const Assignment* start) {
  return solver_module::table<ExactModule>().solve_branch_and_price(instance, travel, options, start);
}

namespace detail {
double set_partitioning_bound(const Instance& instance, const TravelMatrices& travel, Objective objective, double cheap,
                              double upper_bound) {
  return solver_module::table<ExactModule>().set_partitioning_bound(instance, travel, objective, cheap, upper_bound);
}
}  // namespace detail

}  // namespace rescueplan::exact
