#include "formulation/exact/milp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <vector>

#include "formulation/exact/milp_cbc.h"
#include "formulation/exact/milp_model.h"

namespace rescueplan::exact {

MilpResult solve_milp(const Instance& instance, const TravelMatrices& travel, const MilpOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("MILP: " + why);
  if (const std::string why = milp_unsupported(instance, options.objective); !why.empty())
    throw std::invalid_argument("MILP: " + why);
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  MilpResult result;
  SolveResult& solve = result.solve;
  set_method(solve.method, "allocation", std::string("milp-cbc"));
  set_method(solve.method, "objective", std::string(to_string(options.objective)));
  if (options.time_limit_s > 0.0) set_method(solve.method, "time_limit_s", options.time_limit_s);
  if (options.max_nodes > 0) set_method(solve.method, "milp.max_nodes", std::int64_t{options.max_nodes});
  set_method(solve.method, "milp.seed", options.seed);
  solve.assignment.routes.assign(instance.vehicles().size(), {});

  const auto finish = [&](PlanStatus status, std::string reason) {
    solve.status = status;
    solve.reason = std::move(reason);
    solve.cost = assignment_cost(instance, travel, solve.assignment);
    solve.runtime_s = elapsed();
    return result;
  };
  const auto limit_reason = [&](const CbcRun& run) {
    if (options.max_nodes > 0 && run.nodes >= options.max_nodes) return fmt::format("node limit {}", options.max_nodes);
    return fmt::format("time limit {:g} s", options.time_limit_s);
  };

  result.incumbent = std::numeric_limits<double>::infinity();
  if (instance.num_tasks() == 0) return finish(PlanStatus::optimal, {});
  const MilpModel model = build_milp_model(instance, travel, options.objective);
  CbcLimits limits;
  limits.stop = Termination::after_seconds(options.time_limit_s, start);
  limits.max_nodes = options.max_nodes;
  limits.seed = static_cast<int>(1 + options.seed % 2147483646);  // CBC reads 0 as "the time of day"

  const CbcRun first = run_cbc(model.lp, limits, options.log_level);
  result.best_bound = first.bound;
  result.root_bound = first.root;
  result.nodes = first.nodes;
  if (!first.has_solution) {
    if (first.proven_infeasible) return finish(PlanStatus::infeasible, "CBC proved the MILP infeasible: no assignment respects payload, range and fleet");
    return finish(PlanStatus::timeout, fmt::format("no solution within the {}", limit_reason(first)));
  }
  result.incumbent = first.objective;
  solve.assignment.routes = milp_routes(model, instance, first.solution);
  if (!first.proven_optimal)
    return finish(PlanStatus::feasible, fmt::format("{}: incumbent {:g}, bound {:g}", limit_reason(first), first.objective, first.bound));
  if (!options.tie_break) return finish(PlanStatus::optimal, {});

  // Phase two: hold the first objective at its optimum (to 1e-7 relative), minimise the other.
  const double held = first.objective + 1e-7 * std::max(1.0, std::abs(first.objective));
  const CbcRun tie = run_cbc(tie_break_model(model, options.objective, held), limits, options.log_level);
  if (tie.has_solution) solve.assignment.routes = milp_routes(model, instance, tie.solution);
  if (!tie.proven_optimal)
    return finish(PlanStatus::feasible, fmt::format("first objective proven optimal; tie-break not proven within the {}", limit_reason(tie)));
  return finish(PlanStatus::optimal, {});
}

}  // namespace rescueplan::exact
