// `rescueplan validate`: check any plan, ours or another tool's, against a scenario.

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/scenario_input.h"
#include "formulation/plan_io.h"
#include "validation/event_rules.h"
#include "validation/validate.h"

namespace rescueplan::app {
namespace {

nlohmann::ordered_json to_json(const Violation& v) {
  return {{"code", v.code}, {"vehicle", v.vehicle}, {"where", v.where}, {"amount", v.amount}, {"message", v.message}};
}

}  // namespace

void add_validate_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto plan_path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  auto events_path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("validate", "check a plan against a scenario: exit 0 valid, 1 violations, 2 unreadable");
  input->add_to(*cmd);
  cmd->add_option("plan", *plan_path, "plan JSON (docs/formats.md)")->required();
  cmd->add_flag("--json", *as_json, "print the report as JSON");
  cmd->add_option("--events", *events_path,
                  "events the plan was replanned under (docs/formats.md, \"Events\"): obstacles bind from their time, "
                  "lost vehicles stop, new tasks exist from theirs");
  cmd->callback([&run, input, plan_path, as_json, events_path] {
    run = [input, plan_path, as_json, events_path] {
      const Instance instance = input->load();
      const Plan plan = read_plan(*plan_path);
      const validation::ValidationReport report =
          events_path->empty() ? validation::validate_plan(instance, plan)
                               : validation::validate_with_events(instance, read_events(*events_path, instance), plan);
      if (*as_json) {
        nlohmann::ordered_json out = {{"valid", report.valid()}, {"violations", nlohmann::ordered_json::array()},
                                      {"warnings", nlohmann::ordered_json::array()}};
        for (const Violation& v : report.violations) out["violations"].push_back(to_json(v));
        for (const Violation& v : report.warnings) out["warnings"].push_back(to_json(v));
        std::cout << out.dump(2) << "\n";
      } else {
        for (const Violation& v : report.violations) std::cout << validation::format_violation(v) << "\n";
        for (const Violation& v : report.warnings) std::cout << "warning: " << validation::format_violation(v) << "\n";
        std::cout << (report.valid() ? "valid" : "invalid") << ": " << report.violations.size() << " violation(s), "
                  << report.warnings.size() << " warning(s)\n";
      }
      return report.valid() ? 0 : 1;
    };
  });
}

}  // namespace rescueplan::app
