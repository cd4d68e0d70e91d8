#include "pipeline/gap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pipeline/methods.h"

namespace rescueplan::pipeline {
namespace {

bool is_exact(const std::string& m) { return m == "exact" || m == "milp" || m == "bnp"; }

// A heuristic's row, its assignment measured by the same geodesic matrices as the exact rows; its gap is
// filled in once the table's reference is known.
struct HeuristicRun {
  exact::GapRow row;
  Assignment assignment;
  bool feasible = false;
};

HeuristicRun heuristic_run(const Instance& instance, const TravelMatrices& travel, SolveOptions options, Allocation method) {
  options.allocation = method;
  MethodRun run = run_method(instance, travel, options);
  const AssignmentCost cost = assignment_cost(instance, travel, run.result.assignment);
  HeuristicRun h;
  exact::GapRow& row = h.row;
  row.method = sequencing_of(options) == Sequencing::cmaes ? std::string(name_of(method)) + "+cmaes" : name_of(method);
  row.status = cost.feasible ? run.result.status : PlanStatus::infeasible;
  row.reason = cost.feasible ? run.result.reason : cost.reason;
  row.makespan_s = cost.makespan_s;
  row.total_distance_m = cost.total_distance_m;
  row.weighted_latency_s = cost.weighted_latency_s;
  row.runtime_s = run.result.runtime_s;
  h.assignment = std::move(run.result.assignment);
  h.feasible = cost.feasible;
  return h;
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
  // The heuristics first, so that branch-and-price starts from the best of their plans by the objective.
  std::vector<HeuristicRun> heuristics;
  for (const std::string& m : settings.methods)
    if (!is_exact(m)) heuristics.push_back(heuristic_run(instance, travel, settings.heuristics, *allocation_from_name(m)));
  const HeuristicRun* best = nullptr;
  for (const HeuristicRun& h : heuristics)
    if (h.feasible && (best == nullptr || exact::objective_value(h.row, options.objective) < exact::objective_value(best->row, options.objective)))
      best = &h;
  if (best != nullptr) options.bnp_start = &best->assignment;
  exact::GapReport report = exact::gap_report(instance, travel, options);
  for (HeuristicRun& h : heuristics) {
    if (h.feasible) h.row.gap_pct = exact::gap_percent(exact::objective_value(h.row, options.objective), report.reference);
    else h.row.gap_pct = std::nan("");
    report.rows.push_back(std::move(h.row));
  }
  return report;
}

bool any_solved(const exact::GapReport& report) {
  return std::any_of(report.rows.begin(), report.rows.end(), [](const exact::GapRow& row) {
    return row.status == PlanStatus::optimal || row.status == PlanStatus::feasible;
  });
}

}  // namespace rescueplan::pipeline
