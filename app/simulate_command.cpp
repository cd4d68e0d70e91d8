// `rescueplan simulate`: plan at 0, replan at each event, and compare what was flown with no replanning and
// with the offline plan that knew every event (replanning/simulate.h).

#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/plan_picture.h"
#include "app/scenario_input.h"
#include "app/solve_options_cli.h"
#include "app/timeline_picture.h"
#include "formulation/atomic_file.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "replanning/simulate.h"
#include "validation/event_rules.h"

namespace rescueplan::app {
namespace {

std::string figures_csv(const replanning::MissionFigures& f) {
  return fmt::format("{:.3f},{:.3f},{},{}", f.weighted_latency_s, f.makespan_s, f.late, f.failed);
}

std::string figures_line(const char* name, const replanning::MissionFigures& f, const replanning::MissionFigures& offline) {
  const double ratio = offline.weighted_latency_s > 0.0 ? f.weighted_latency_s / offline.weighted_latency_s : 0.0;
  return fmt::format("  {:<14} latency {:12.1f} s ({:5.3f} x offline)  makespan {:9.1f} s  served {:4}  late {:3}  failed {:3}\n",
                     name, f.weighted_latency_s, ratio, f.makespan_s, f.served, f.late, f.failed);
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto options = std::make_shared<pipeline::SolveOptions>();
  auto events_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto picture = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("simulate", "fly a mission through its events, replanning at each, against two baselines");
  input->add_to(*cmd);
  cmd->add_option("--events", *events_path, "events file (docs/formats.md, \"Events\")")->required();
  cmd->add_option("--out", *out, "run folder: executed.plan.json, plan-<k>.json, log.csv, offline.scenario.json and offline.plan.json")->required();
  cmd->add_flag("--picture", *picture, "also draw the executed plan (executed.png) and its timeline (timeline.png)");
  add_method_options(*cmd, *options,
                     "seconds for each planning run, 0 for none: the plan at 0, each replan (the whole replan, its solves "
                     "again included; docs/time-limits.md) and the offline plan each get this limit, so the command takes "
                     "several times it. A run it stops is not reproducible");
  add_smoothing_choice(*cmd, *options);  // the plan at 0; replanned continuations are geodesic
  cmd->callback([&run, input, options, events_path, out, picture] {
    run = [input, options, events_path, out, picture] {
      check_outputs({{"", input->path}, {"--events", *events_path}}, {{"--out", *out, OutputKind::folder}});
      const Instance scenario = input->load();
      const MissionEvents events = read_events(*events_path, scenario);
      const replanning::Simulation sim = replanning::simulate(scenario, events, *options);
      const std::filesystem::path dir(*out);
      std::filesystem::create_directories(dir);
      for (std::size_t k = 0; k < sim.plans.size(); ++k) write_plan(dir / fmt::format("plan-{}.json", k), sim.plans[k]);
      write_plan(dir / "executed.plan.json", sim.executed);
      if (sim.offline_scenario) {
        write_file_atomically(dir / "offline.scenario.json", scenario_to_json(*sim.offline_scenario));
        write_plan(dir / "offline.plan.json", sim.offline_plan);
      }
      std::string log = "step,time_s,events,replan_wall_s,kept,latency_before_s,makespan_before_s,late_before,failed_before,"
                        "latency_after_s,makespan_after_s,late_after,failed_after,picked_up,handed_over\n";
      for (std::size_t k = 0; k < sim.steps.size(); ++k) {
        const replanning::SimulationStep& s = sim.steps[k];
        log += fmt::format("{},{:g},{},{:.6f},{},{},{},{},{}\n", k + 1, s.at_s, s.events, s.wall_s, s.kept ? 1 : 0,
                           figures_csv(s.before), figures_csv(s.after), s.picked_up.size(), s.handed_over.size());
      }
      write_file_atomically(dir / "log.csv", log);
      const validation::ValidationReport verdict = validation::validate_with_events(scenario, events, sim.executed);
      if (*picture) {
        const Instance world = with_all_tasks(scenario, timeline_of(scenario, events));
        std::vector<MapMarker> markers;
        for (const MissionEvent& e : events) {
          const std::string when = fmt::format("{:.0f} s", e.time_s);
          if (e.type == EventType::new_task) markers.push_back({MapMarker::Kind::new_task, e.task.position, 0.0, e.task.id + " " + when});
          if (e.type == EventType::obstacle) markers.push_back({MapMarker::Kind::obstacle, e.obstacle.center, e.obstacle.radius_m, "collapse " + when});
          if (e.type == EventType::vehicle_lost)
            for (const Route& r : sim.executed.routes)
              if (r.vehicle == e.vehicle && !r.path.empty()) markers.push_back({MapMarker::Kind::vehicle_lost, r.path.back(), 0.0, e.vehicle + " lost " + when});
        }
        std::vector<TimeMarker> instants;
        for (const replanning::SimulationStep& s : sim.steps) instants.push_back({s.at_s, "replan: " + s.events});
        draw_plan(world, sim.executed, dir / "executed.png", markers);
        draw_timeline(world, sim.executed, dir / "timeline.png", instants);
      }
      // Each replan's warnings, so that no task left out or served late goes unnamed.
      for (const replanning::SimulationStep& s : sim.steps)
        for (const std::string& w : s.warnings) std::cerr << fmt::format("warning: replan at {:g} s: {}\n", s.at_s, w);
      std::cout << fmt::format("{} event(s) at {} time(s); executed mission {}\n", events.size(), sim.steps.size(),
                               verdict.valid() ? "valid under the events" : "INVALID under the events");
      for (const Violation& v : verdict.violations) std::cout << "  " << validation::format_violation(v) << "\n";
      std::cout << figures_line("replanned", sim.flown, sim.offline);
      std::cout << figures_line("no replanning", sim.no_replanning, sim.offline);
      std::cout << figures_line("offline", sim.offline, sim.offline);
      if (sim.offline.weighted_latency_s > 0.0)
        std::cout << fmt::format("  forced delay   {:12.1f} s ({:5.3f} x offline): tasks new or orphaned by a loss that no "
                                 "vehicle could reach sooner from where the fleet stood at that event\n",
                                 sim.forced_delay_s, sim.forced_delay_s / sim.offline.weighted_latency_s);
      std::cout << "run written to " << dir.string() << "\n";
      return verdict.valid() ? 0 : 1;
    };
  });
}

}  // namespace rescueplan::app
