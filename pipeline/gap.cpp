#include "pipeline/gap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pipeline/methods.h"

namespace rescueplan::pipeline {
namespace {

bool is_exact(const std::string& m) { return m == "exact" || m == "milp" || m == "bnp"; }

// A heuristic's row: its assignment measured by the same geodesic matrices as the exact rows.
exact::GapRow heuristic_row(const Instance& instance, const TravelMatrices& travel, SolveOptions options,
                            Allocation method, const exact::GapReport& report) {
  options.allocation = method;
  const MethodRun run = run_method(instance, travel, options);
  const AssignmentCost cost = assignment_cost(instance, travel, run.result.assignment);
  exact::GapRow row;
  row.method = sequencing_of(options) == Sequencing::cmaes ? std::string(name_of(method)) + "+cmaes" : name_of(method);
  row.status = cost.feasible ? run.result.status : PlanStatus::infeasible;
  row.reason = cost.feasible ? run.result.reason : cost.reason;
  row.makespan_s = cost.makespan_s;
  row.total_distance_m = cost.total_distance_m;
  row.weighted_latency_s = cost.weighted_latency_s;
  row.runtime_s = run.result.runtime_s;
  const double value = objective_value(cost, options.objective);
  row.gap_pct = cost.feasible ? exact::gap_percent(value, report.reference) : std::nan("");
  return row;
}

}  // namespace

std::string GapSettings::invalid_reason() const {
  for (const std::string& m : methods)
    if (!is_exact(m) && !allocation_from_name(m)) return "--methods: unknown method \"" + m + "\"";
  return {};
}

exact::GapReport gap(const Instance& instance, const GapSettings& settings) {
  if (const std::string why = settings.invalid_reason(); !why.empty()) throw std::invalid_argument(why);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  exact::GapOptions options;
  options.objective = settings.heuristics.objective;
  options.time_limit_s = settings.milp_time_limit_s;
  options.bnp_time_limit_s = settings.bnp_time_limit_s;
  options.column_generation_time_limit_s = settings.column_generation_time_limit_s;
  options.methods.clear();
  for (const std::string& m : settings.methods)
    if (is_exact(m)) options.methods.push_back(m);
  exact::GapReport report = exact::gap_report(instance, travel, options);
  for (const std::string& m : settings.methods)
    if (!is_exact(m)) report.rows.push_back(heuristic_row(instance, travel, settings.heuristics, *allocation_from_name(m), report));
  return report;
}

bool any_solved(const exact::GapReport& report) {
  return std::any_of(report.rows.begin(), report.rows.end(), [](const exact::GapRow& row) {
    return row.status == PlanStatus::optimal || row.status == PlanStatus::feasible;
  });
}

}  // namespace rescueplan::pipeline
