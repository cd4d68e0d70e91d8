#include "heuristics/solve_result.h"

#include <fmt/format.h>

namespace rescueplan::heuristics {

SolveResult make_solve_result(const Instance& instance, const TravelMatrices& travel, Routes routes,
                              MethodRecord method, double runtime_s, const std::string& context, Objective objective) {
  SolveResult result;
  result.assignment.routes = std::move(routes);
  result.assignment = with_best_sortie_cuts(instance, travel, std::move(result.assignment), objective);
  result.cost = assignment_cost(instance, travel, result.assignment);
  result.runtime_s = runtime_s;
  result.method = std::move(method);
  if (!result.cost.feasible) {
    result.status = PlanStatus::infeasible;
    result.reason = context.empty() ? result.cost.reason : context + "; " + result.cost.reason;
  }
  return result;
}

std::string brief_report(const SolveResult& r) {
  std::string line = fmt::format("{}: total distance {:.1f} m, makespan {:.1f} s, {:.3f} s", to_string(r.status),
                                 r.cost.total_distance_m, r.cost.makespan_s, r.runtime_s);
  if (!r.reason.empty()) line += " (" + r.reason + ")";
  return line;
}

}  // namespace rescueplan::heuristics
