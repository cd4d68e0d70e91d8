// `rescueplan gap`: every method beside the proven optimum or, where none is known, the best valid bound.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/methods.h"
#include "app/scenario_input.h"
#include "formulation/exact/gap_report.h"

namespace rescueplan::app {
namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

bool is_exact(const std::string& m) { return m == "exact" || m == "milp"; }

// A heuristic's row: its assignment measured by the same geodesic matrices as the exact rows.
exact::GapRow heuristic_row(const Instance& instance, const TravelMatrices& travel, MethodChoice choice,
                            const std::string& method, const exact::GapReport& report) {
  choice.allocation = method;
  const MethodRun run = solve_with(instance, travel, choice);
  const AssignmentCost cost = assignment_cost(instance, travel, run.result.assignment);
  exact::GapRow row;
  const std::string sequencing = choice.sequencing.empty() ? default_sequencing(method) : choice.sequencing;
  row.method = sequencing == "cmaes" ? method + "+cmaes" : method;
  row.status = cost.feasible ? run.result.status : PlanStatus::infeasible;
  row.reason = cost.feasible ? run.result.reason : cost.reason;
  row.makespan_s = cost.makespan_s;
  row.total_distance_m = cost.total_distance_m;
  row.runtime_s = run.result.runtime_s;
  const double value = report.objective == exact::Objective::makespan ? cost.makespan_s : cost.total_distance_m;
  row.gap_pct = cost.feasible ? exact::gap_percent(value, report.reference) : std::nan("");
  return row;
}

}  // namespace

void add_gap_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto choice = std::make_shared<MethodChoice>();
  // CBC is left out by default: within a minute it proves nothing on 15 tasks that the DP and the bounds do not.
  auto methods = std::make_shared<std::string>("exact,random,kmeans,ga,ega,memetic");
  auto format = std::make_shared<std::string>("table");
  auto milp_limit = std::make_shared<double>(60.0);
  CLI::App* cmd = app.add_subcommand("gap", "each method beside the proven optimum or the best valid lower bound");
  input->add_to(*cmd);
  choice->add_to(*cmd);
  cmd->add_option("--methods", *methods, "comma-separated: exact, milp and any --allocation method (milp: CBC for --milp-time-limit seconds)")->capture_default_str();
  cmd->add_option("--format", *format, "table, csv or json")->check(CLI::IsMember({"table", "csv", "json"}));
  cmd->add_option("--milp-time-limit", *milp_limit, "seconds for CBC")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->callback([&run, input, choice, methods, format, milp_limit] {
    run = [input, choice, methods, format, milp_limit] {
      const std::vector<std::string> names = split(*methods);
      for (const std::string& m : names)
        if (!is_exact(m) && std::find(allocation_names().begin(), allocation_names().end(), m) == allocation_names().end())
          throw std::invalid_argument("--methods: unknown method \"" + m + "\"");
      const Instance instance = input->load();
      const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);

      exact::GapOptions options;
      options.objective = choice->objective == "distance" ? exact::Objective::distance : exact::Objective::makespan;
      options.time_limit_s = *milp_limit;
      options.methods.clear();
      for (const std::string& m : names)
        if (is_exact(m)) options.methods.push_back(m);
      exact::GapReport report = exact::gap_report(instance, travel, options);
      for (const std::string& m : names)
        if (!is_exact(m)) report.rows.push_back(heuristic_row(instance, travel, *choice, m, report));

      if (*format == "csv")
        std::cout << exact::render_csv(report);
      else if (*format == "json")
        std::cout << exact::render_json(report);
      else
        std::cout << exact::render_table(report);
      // A negative result when no method found a feasible allocation.
      const bool solved = std::any_of(report.rows.begin(), report.rows.end(), [](const exact::GapRow& row) {
        return row.status == PlanStatus::optimal || row.status == PlanStatus::feasible;
      });
      return solved ? 0 : 1;
    };
  });
}

}  // namespace rescueplan::app
