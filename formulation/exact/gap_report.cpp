#include "formulation/exact/gap_report.h"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "formulation/exact/branch_and_price.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/held_karp.h"
#include "formulation/exact/milp.h"

namespace rescueplan::exact {

double objective_value(const GapRow& row, Objective o) {
  switch (o) {
    case Objective::makespan: return row.makespan_s;
    case Objective::distance: return row.total_distance_m;
    case Objective::latency: return row.weighted_latency_s;
  }
  return row.makespan_s;
}

namespace {

// A plan a limit stopped (status timeout) is still shown, with its gap, when the evaluator found it feasible.
GapRow row_of(const std::string& method, const SolveResult& r) {
  const bool solved = r.status == PlanStatus::optimal || r.status == PlanStatus::feasible ||
                      (r.status == PlanStatus::timeout && r.cost.feasible);
  const double none = std::numeric_limits<double>::quiet_NaN();
  return {method,   solved ? r.cost.makespan_s : none, solved ? r.cost.total_distance_m : none,
          solved ? r.cost.weighted_latency_s : none, r.status, r.reason, none, r.runtime_s};
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string(); }

}  // namespace

std::string GapOptions::invalid_reason() const {
  for (const std::string& m : methods)
    if (m != "exact" && m != "milp" && m != "bnp")
      return fmt::format("unknown method \"{}\" (known: exact, milp, bnp)", m);
  // No exact method is fine: the report then holds the bounds only (`rescueplan gap --methods ega,memetic`
  // on paper-30/60 adds the heuristics' rows and measures them against the best bound).
  if (!(time_limit_s > 0.0)) return fmt::format("time limit must be > 0, got {}", time_limit_s);
  if (!(bnp_time_limit_s > 0.0)) return fmt::format("branch-and-price time limit must be > 0, got {}", bnp_time_limit_s);
  if (!(column_generation_time_limit_s >= 0.0))
    return fmt::format("column-generation time limit must be >= 0, got {}", column_generation_time_limit_s);
  return {};
}

GapReport gap_report(const Instance& instance, const TravelMatrices& travel, const GapOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("gap: " + why);
  GapReport report;
  report.scenario = instance.name();
  report.objective = options.objective;
  LowerBoundOptions lb{options.objective};
  lb.max_enumerated_tasks = std::min(options.max_exact_tasks, held_karp_max_tasks);
  lb.column_generation_time_limit_s = options.column_generation_time_limit_s;
  for (const std::string& method : options.methods) {
    if (method == "exact") {
      if (instance.num_tasks() > options.max_exact_tasks) {
        GapRow skipped{"exact-dp", NAN, NAN, NAN, PlanStatus::timeout,
                       fmt::format("skipped: {} tasks exceed the exact limit of {}", instance.num_tasks(), options.max_exact_tasks),
                       NAN, 0.0};
        report.rows.push_back(skipped);
        continue;
      }
      ExactDpOptions dp{options.objective};
      dp.max_tasks = options.max_exact_tasks;
      const SolveResult r = solve_exact_dp(instance, travel, dp);
      report.rows.push_back(row_of("exact-dp", r));
      if (r.status == PlanStatus::optimal) report.optimum = objective_value(report.rows.back(), options.objective);
    } else if (method == "bnp") {
      if (const std::string why = branch_and_price_unsupported(instance, options.objective); !why.empty()) {
        report.rows.push_back({"branch-and-price", NAN, NAN, NAN, PlanStatus::timeout, "skipped: " + why, NAN, 0.0});
        continue;
      }
      BranchAndPriceOptions b;
      b.time_limit_s = options.bnp_time_limit_s;
      const BranchAndPriceResult r = solve_branch_and_price(instance, travel, b, options.bnp_start);
      report.rows.push_back(row_of("branch-and-price", r.solve));
      if (r.solve.status == PlanStatus::optimal && !report.optimum)
        report.optimum = objective_value(report.rows.back(), options.objective);
      if (std::isfinite(r.bound)) report.bounds.push_back({r.bound, "branch-and-price bound"});
    } else if (const std::string why = milp_unsupported(instance, options.objective); !why.empty()) {
      report.rows.push_back({"milp-cbc", NAN, NAN, NAN, PlanStatus::timeout, "skipped: " + why, NAN, 0.0});
    } else {
      MilpOptions m;
      m.objective = options.objective;
      m.time_limit_s = options.time_limit_s;
      m.max_nodes = 0;  // the time limit alone
      const MilpResult r = solve_milp(instance, travel, m);
      report.rows.push_back(row_of("milp-cbc", r.solve));
      if (r.solve.status == PlanStatus::optimal && !report.optimum)
        report.optimum = objective_value(report.rows.back(), options.objective);
      if (std::isfinite(r.best_bound)) report.bounds.push_back({r.best_bound, "milp-cbc best bound"});
    }
  }
  for (const GapRow& row : report.rows)
    if (std::isfinite(objective_value(row, options.objective)))
      lb.upper_bound = std::min(lb.upper_bound, objective_value(row, options.objective));
  const LowerBoundReport bounds = lower_bounds(instance, travel, lb);
  report.bounds.insert(report.bounds.begin(), bounds.bounds.begin(), bounds.bounds.end());
  if (report.optimum) {
    report.reference = *report.optimum;
    report.reference_name = "optimum";
  } else {
    report.reference = -std::numeric_limits<double>::infinity();
    for (const LowerBound& b : report.bounds)
      if (b.value > report.reference) {
        report.reference = b.value;
        report.reference_name = "lower bound: " + b.name;
      }
  }
  for (GapRow& row : report.rows) row.gap_pct = gap_percent(objective_value(row, options.objective), report.reference);
  return report;
}

double gap_percent(double value, double reference) {
  if (std::isfinite(value) && std::isfinite(reference) && reference > 0.0) return 100.0 * (value - reference) / reference;
  if (std::isfinite(value) && reference == 0.0 && value == 0.0) return 0.0;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string render_table(const GapReport& r) {
  std::string out = fmt::format("scenario {}, objective {}, gaps to the {} ({:.2f})\n", r.scenario, to_string(r.objective),
                                r.reference_name, r.reference);
  out += fmt::format("{:<16} {:>12} {:>14} {:>14} {:<11} {:>8} {:>9}\n", "method", "makespan_s", "distance_m",
                     "latency_s", "status", "gap_%", "time_s");
  for (const GapRow& row : r.rows) {
    out += fmt::format("{:<16} {:>12} {:>14} {:>14} {:<11} {:>8} {:>9.3f}{}\n", row.method, number(row.makespan_s),
                       number(row.total_distance_m), number(row.weighted_latency_s), to_string(row.status),
                       number(row.gap_pct), row.runtime_s,
                       row.reason.empty() ? "" : "  (" + row.reason + ")");
  }
  out += "lower bounds:\n";
  for (const LowerBound& b : r.bounds) out += fmt::format("  {:<46} {:.2f}\n", b.name, b.value);
  return out;
}

std::string render_csv(const GapReport& r) {
  // weighted_latency_s last: the columns before it keep their places for readers by position.
  std::string out = "method,makespan_s,total_distance_m,status,gap_pct,gap_to,runtime_s,weighted_latency_s\n";
  for (const GapRow& row : r.rows)
    out += fmt::format("{},{},{},{},{},\"{}\",{:.3f},{}\n", row.method, number(row.makespan_s),
                       number(row.total_distance_m), to_string(row.status), number(row.gap_pct), r.reference_name,
                       row.runtime_s, number(row.weighted_latency_s));
  return out;
}

std::string render_json(const GapReport& r) {
  using nlohmann::json;
  const auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json rows = json::array(), bounds = json::array();
  for (const GapRow& row : r.rows)
    rows.push_back({{"method", row.method}, {"makespan_s", num(row.makespan_s)},
                    {"total_distance_m", num(row.total_distance_m)},
                    {"weighted_latency_s", num(row.weighted_latency_s)}, {"status", to_string(row.status)},
                    {"reason", row.reason}, {"gap_pct", num(row.gap_pct)}, {"runtime_s", row.runtime_s}});
  for (const LowerBound& b : r.bounds) bounds.push_back({{"name", b.name}, {"value", num(b.value)}});
  json out = {{"scenario", r.scenario}, {"objective", to_string(r.objective)}, {"rows", rows}, {"lower_bounds", bounds},
              {"optimum", r.optimum ? json(*r.optimum) : json(nullptr)}, {"gap_reference", r.reference_name},
              {"gap_reference_value", num(r.reference)}};
  return out.dump(2) + "\n";
}

}  // namespace rescueplan::exact
