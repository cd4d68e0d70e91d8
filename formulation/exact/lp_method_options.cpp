// What the LP-based exact methods (CBC's MILP, column generation, branch-and-price) accept and how they
// report, apart from the methods themselves: validating a command's options or printing a result must not
// load the solver module that runs them (core/solver_module.h).
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "formulation/exact/branch_and_price.h"
#include "formulation/exact/column_generation.h"
#include "formulation/exact/milp.h"
#include "formulation/exact/labelling_pricer.h"

namespace rescueplan::exact {

std::string MilpOptions::invalid_reason() const {
  if (!(time_limit_s >= 0.0) || !std::isfinite(time_limit_s))
    return fmt::format("time_limit_s must be >= 0 (0: none), got {}", time_limit_s);
  if (max_nodes < 0) return fmt::format("max_nodes must be >= 0 (0: none), got {}", max_nodes);
  if (seed < 0) return fmt::format("seed must be >= 0, got {}", seed);
  if (log_level < 0) return fmt::format("log_level must be >= 0, got {}", log_level);
  return {};
}

std::string milp_unsupported(const Instance& instance, Objective objective) {
  std::vector<std::string> missing;
  if (objective == Objective::latency) missing.push_back("the latency objective");
  for (const VehicleType& type : instance.vehicle_types())
    if (type.sorties > 1 && type.count > 0) {
      missing.push_back(fmt::format("several sorties per vehicle ({} may fly {})", type.name, type.sorties));
      break;
    }
  for (const Task& task : instance.tasks())
    if (task.has_deadline()) {
      missing.push_back(fmt::format("deadlines ({} has one)", task.id));
      break;
    }
  if (missing.empty()) return {};
  std::string list;
  for (std::size_t i = 0; i < missing.size(); ++i)
    list += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") + missing[i];
  return "the compact MILP does not model " + list + "; use the exact DP (--allocation exact) instead";
}

std::string ColumnGenerationOptions::invalid_reason() const {
  if (!(time_limit_s > 0.0)) return fmt::format("time limit must be > 0, got {}", time_limit_s);
  if (ng_size < 1 || ng_size > 32) return fmt::format("ng_size must be in 1..32, got {}", ng_size);
  if (ng_max_size < 1 || ng_max_size > 32) return fmt::format("ng_max_size must be in 1..32, got {}", ng_max_size);
  if (heuristic_labels_per_task < 1) return "heuristic_labels_per_task must be >= 1";
  if (max_columns_per_type < 1) return "max_columns_per_type must be >= 1";
  return {};
}

std::string ColumnGenerationResult::summary() const {
  return fmt::format("bound {:.4f}, LP {:.4f}, {}, {} master solves, {} exact rounds, {} routes{}{}, {:.2f} s", bound,
                     lp_value, converged ? "converged" : "not converged", iterations, exact_rounds, columns,
                     lp_checks > 0 ? fmt::format(", {} duration limits", lp_checks) : std::string(),
                     ng_growths > 0 ? fmt::format(", {} ng growths", ng_growths) : std::string(), runtime_s);
}

std::string BranchAndPriceOptions::invalid_reason() const {
  if (!(time_limit_s > 0.0)) return fmt::format("time limit must be > 0, got {}", time_limit_s);
  if (ng_size < 1 || ng_size > 32) return fmt::format("ng_size must be in 1..32, got {}", ng_size);
  if (ng_max_size < 1 || ng_max_size > 32) return fmt::format("ng_max_size must be in 1..32, got {}", ng_max_size);
  if (cuts_per_round < 1) return "cuts_per_round must be >= 1";
  if (max_subset_row_cuts > detail::max_subset_rows)
    return fmt::format("at most {} subset-row cuts, got {}", detail::max_subset_rows, max_subset_row_cuts);
  if (primal_heuristic_nodes < 0) return fmt::format("primal heuristic nodes must be >= 0, got {}", primal_heuristic_nodes);
  return {};
}

std::string BranchAndPriceResult::summary() const {
  return fmt::format("{}, cost {:.4f}, bound {:.4f} (root {:.4f}, {:.4f} before cuts), {} nodes, {} open, {} cuts "
                     "({} subset-row), {} routes, {} enumerations ({} nodes closed, up to {} routes), {} ng growths, {:.2f} s",
                     to_string(solve.status), solve.cost.total_distance_m, bound, root_bound, root_bound_without_cuts,
                     nodes, open_nodes, cuts, subset_row_cuts, columns, enumerations, enumerated_nodes,
                     enumerated_routes, ng_growths, solve.runtime_s);
}

std::string branch_and_price_unsupported(const Instance& instance, Objective objective) {
  if (objective != Objective::distance)
    return fmt::format("branch-and-price minimises total distance, not {} (its bound: column-generation)",
                       to_string(objective));
  if (instance.has_deadlines() && (instance.has_multiple_sorties() || instance.has_ready_times()))
    return "deadlines with several sorties or late-ready vehicles: the route master times every route from 0";
  return {};
}

}  // namespace rescueplan::exact
