#pragma once
// The method table behind `rescueplan gap`: each exact method's makespan, distance, weighted latency, status,
// run time and its
// gap to the proven optimum, or else to the best valid lower bound (named), with CSV and JSON renderers.

#include <optional>
#include <string>
#include <vector>

#include "formulation/assignment.h"
#include "formulation/exact/lower_bounds.h"
#include "formulation/objective.h"
#include "formulation/instance.h"
#include "formulation/plan.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct GapOptions {
  Objective objective = Objective::makespan;
  // "exact" (subset DP), "milp" (CBC), "bnp" (branch-and-price, total distance); may be empty
  std::vector<std::string> methods = {"exact", "milp"};
  double time_limit_s = 60.0;      // for the MILP
  double bnp_time_limit_s = 60.0;  // for branch-and-price
  std::size_t max_exact_tasks = 16;                      // beyond it "exact" is skipped with a note
  double column_generation_time_limit_s = 30.0;          // for the column-generation bound; 0 leaves it out
  // A plan for branch-and-price to start from (its first incumbent, solve_branch_and_price), or none:
  // `rescueplan gap` passes the best heuristic plan of the table, so that a search the limit ends still
  // prunes from the root and its route enumeration has a gap to work with.
  const Assignment* bnp_start = nullptr;

  std::string invalid_reason() const;  // empty when valid
};

struct GapRow {
  std::string method;
  double makespan_s = 0.0;
  double total_distance_m = 0.0;
  double weighted_latency_s = 0.0;  // sum of priority x arrival
  PlanStatus status = PlanStatus::feasible;
  std::string reason;
  double gap_pct = 0.0;    // 100 (value - reference) / reference, for the objective; NaN without a solution
  double runtime_s = 0.0;
};

// The row's value of the objective.
double objective_value(const GapRow& row, Objective o);

struct GapReport {
  std::string scenario;
  Objective objective = Objective::makespan;
  std::vector<GapRow> rows;
  std::vector<LowerBound> bounds;  // every valid bound, the MILP's own best bound among them when it ran
  std::optional<double> optimum;   // when a method proved it
  double reference = 0.0;          // what the gaps are measured against: the optimum, else the best bound
  std::string reference_name;      // "optimum (exact)" or the bound's name
};

// The one gap formula: 100 (value - reference) / reference; 0 when both are 0; NaN when either is not finite
// or the reference is not positive otherwise.
double gap_percent(double value, double reference);

// Runs the methods (unknown names throw std::invalid_argument) and the lower bounds.
GapReport gap_report(const Instance& instance, const TravelMatrices& travel, const GapOptions& options);

std::string render_table(const GapReport& report);
std::string render_csv(const GapReport& report);
std::string render_json(const GapReport& report);

}  // namespace rescueplan::exact
