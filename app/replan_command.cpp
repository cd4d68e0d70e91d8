// `rescueplan replan`: continue a plan from the fleet's state at a time, after the events up to it
// (replanning/replan.h).

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/scenario_input.h"
#include "app/solve_options_cli.h"
#include "formulation/input_error.h"
#include "formulation/plan_io.h"
#include "replanning/replan.h"
#include "validation/validate.h"

namespace rescueplan::app {

void add_replan_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto options = std::make_shared<pipeline::SolveOptions>();
  auto plan_path = std::make_shared<std::string>();
  auto events_path = std::make_shared<std::string>();
  auto at = std::make_shared<double>(0.0);
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("replan", "continue a plan from the fleet's state at --at, after the events up to then");
  input->add_to(*cmd);
  cmd->add_option("plan", *plan_path, "the plan being flown (docs/formats.md)")->required();
  cmd->add_option("--at", *at, "mission time (s) to replan from")->required();
  cmd->add_option("--events", *events_path, "events file (docs/formats.md, \"Events\"); those after --at are ignored");
  cmd->add_option("--out", *out, "new plan to write")->required();
  add_method_options(*cmd, *options,
                     "seconds for the whole command, 0 for none: one deadline for reading the inputs and every solve of the "
                     "remaining problem (a solve again after relaxing it, the replan with carried tasks handed over), each "
                     "getting what the ones before it left and sharing it among its stages as in solve "
                     "(docs/time-limits.md). A run it stops is not reproducible");
  cmd->callback([&run, input, options, plan_path, events_path, at, out] {
    run = [input, options, plan_path, events_path, at, out] {
      const auto started = std::chrono::steady_clock::now();
      std::vector<NamedPath> inputs{{"", input->path}, {"", *plan_path}};
      if (!events_path->empty()) inputs.push_back({"--events", *events_path});
      check_outputs(inputs, {{"--out", *out}});
      if (!std::isfinite(*at) || *at < 0.0 || *at > max_time_s)
        throw InputError(fmt::format("--at: must be a time between 0 and {:g} s, got {:g}", max_time_s, *at));
      const Instance scenario = input->load();
      const Plan plan = read_plan(*plan_path);
      const MissionEvents events = events_path->empty() ? MissionEvents{} : read_events(*events_path, scenario);
      std::size_t future = 0;
      for (const MissionEvent& e : events) future += e.time_s > *at;
      if (future > 0) std::cerr << fmt::format("warning: {} event(s) after {:g} s are not known yet and are ignored\n", future, *at);
      const replanning::Replanned r = replanning::replan(scenario, events, plan, *at, *options, *plan_path, started);
      write_plan(*out, r.plan);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      for (const std::string& w : r.warnings) std::cerr << "warning: " << w << "\n";
      std::cout << fmt::format("replanned at {:g} s: {} ({} task(s) left for {} ready vehicle(s)); status {}\n", *at,
                               r.kept ? "the plan as it was still holds and is no worse" : "new routes",
                               r.remaining_tasks, r.ready_vehicles, to_string(r.plan.status));
      std::cout << fmt::format("makespan {:.1f} s, distance {:.1f} m, weighted latency {:.1f} s, late {}, failed {}\n",
                               r.plan.summary.makespan_s, r.plan.summary.total_distance_m,
                               r.plan.summary.weighted_latency_s.value_or(0.0), r.plan.summary.late_tasks.value_or(0),
                               r.failed.size());
      for (const Violation& v : r.report.violations) std::cout << "  " << validation::format_violation(v) << "\n";
      std::cout << fmt::format("wall {:.3f} s; plan written to {}\n", seconds, *out);
      return r.report.valid() ? 0 : 1;
    };
  });
}

}  // namespace rescueplan::app
