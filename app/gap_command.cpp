// `rescueplan gap`: every method beside the proven optimum or, where none is known, the best valid bound
// (pipeline/gap.h).

#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/number_checks.h"
#include "app/output_files.h"
#include "app/scenario_input.h"
#include "app/solve_options_cli.h"
#include "pipeline/gap.h"

namespace rescueplan::app {
namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

}  // namespace

void add_gap_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto settings = std::make_shared<pipeline::GapSettings>();
  auto methods = std::make_shared<std::string>(joined(settings->methods));
  auto format = std::make_shared<std::string>("table");
  CLI::App* cmd = app.add_subcommand("gap", "each method beside the proven optimum or the best valid lower bound");
  input->add_to(*cmd);
  // gap runs each heuristic on its own (pipeline/gap.h): the limit is each one's allocation, not the command's.
  add_method_options(*cmd, settings->heuristics,
                     "seconds for each heuristic row's allocation (ga, ega, memetic), 0 for none; the exact rows and "
                     "the bounds have their own limits below, and CMA-ES after a heuristic runs to its evaluation "
                     "budget (a run it stops is not reproducible)");
  cmd->add_option("--methods", *methods,
                  "comma-separated: exact, milp, bnp and any --allocation method (milp: CBC for --milp-time-limit "
                  "seconds; bnp: branch-and-price, total distance, for --bnp-time-limit seconds)")
      ->capture_default_str();
  cmd->add_option("--format", *format, "table, csv or json")->check(CLI::IsMember({"table", "csv", "json"}));
  cmd->add_option("--milp-time-limit", settings->milp_time_limit_s, "seconds for CBC")
      ->check(positive_number)
      ->capture_default_str();
  cmd->add_option("--bnp-time-limit", settings->bnp_time_limit_s, "seconds for branch-and-price")
      ->check(positive_number)
      ->capture_default_str();
  cmd->add_option("--cg-time-limit", settings->column_generation_time_limit_s,
                  "seconds for the column-generation bound, 0 to leave it out")
      ->check(non_negative_number)
      ->capture_default_str();
  cmd->callback([&run, input, settings, methods, format] {
    run = [input, settings, methods, format] {
      check_outputs({{"", input->path}}, {});
      settings->methods = split(*methods);
      if (const std::string why = settings->invalid_reason(); !why.empty()) throw std::invalid_argument(why);
      const Instance instance = input->load();
      const exact::GapReport report = pipeline::gap(instance, *settings);
      if (*format == "csv")
        std::cout << exact::render_csv(report);
      else if (*format == "json")
        std::cout << exact::render_json(report);
      else
        std::cout << exact::render_table(report);
      return pipeline::any_solved(report) ? 0 : 1;  // a negative result when no method found an allocation
    };
  });
}

}  // namespace rescueplan::app
