// `rescueplan solve`: the pipeline (pipeline/solve.h) on one scenario; writes the plan, pictures and a summary.

#include <chrono>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/curvature_chart.h"
#include "app/output_files.h"
#include "app/plan_picture.h"
#include "app/timeline_picture.h"
#include "app/plan_summary.h"
#include "app/scenario_input.h"
#include "app/solve_options_cli.h"
#include "formulation/atomic_file.h"
#include "formulation/plan_io.h"
#include "pipeline/solve.h"

namespace rescueplan::app {

void add_solve_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto options = std::make_shared<pipeline::SolveOptions>();
  auto out = std::make_shared<std::string>();
  auto picture = std::make_shared<std::string>();
  auto timeline = std::make_shared<std::string>();
  auto curvature = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("solve", "plan a mission: allocate, sequence, build paths, validate, write");
  input->add_to(*cmd);
  add_method_options(*cmd, *options);
  cmd->add_option("--out", *out, "plan file to write (docs/formats.md)");
  cmd->add_option("--picture", *picture, "map of the plan, .png or .svg");
  cmd->add_option("--timeline-picture", *timeline, "Gantt chart: one row per vehicle, sorties, arrivals, deadlines; .png or .svg");
  cmd->add_option("--curvature-picture", *curvature, "curvature along the UGV paths against their limits, .png or .svg");
  add_smoothing_choice(*cmd, *options);
  cmd->callback([&run, input, options, out, picture, timeline, curvature] {
    run = [input, options, out, picture, timeline, curvature] {
      // The time limit covers the whole command, reading the scenario included; solve() leaves part of it
      // for writing what follows (pipeline/stage_budget.h).
      const auto started = std::chrono::steady_clock::now();
      check_outputs({{"", input->path}}, {{"--out", *out}, {"--picture", *picture, OutputKind::picture}, {"--timeline-picture", *timeline, OutputKind::picture},
                                           {"--curvature-picture", *curvature, OutputKind::picture}});
      const Instance instance = input->load();
      // Stage times on stderr, so that a long run shows where it is while stdout stays the plan's summary.
      const auto progress = [started](const pipeline::StageReport& stage) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        std::cerr << fmt::format("[{:7.2f} s] {} ({:.2f} s): {}\n", s, stage.name, stage.wall_s, stage.text);
      };
      const pipeline::Solved solved = pipeline::solve(instance, *options, progress, started);
      const Plan& plan = solved.plan;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (!out->empty()) write_plan(*out, plan);
      if (!picture->empty()) draw_plan(instance, plan, *picture);
      if (!timeline->empty()) draw_timeline(instance, plan, *timeline);
      if (!curvature->empty()) draw_curvature(instance, plan, *curvature);
      print_plan_summary(instance, plan, seconds, std::cout);
      for (const std::string& w : solved.warnings) std::cerr << "warning: " << w << "\n";
      for (const paths::LegReport& r : solved.rrt_legs) std::cout << "  rrt leg " << paths::brief_report(r) << "\n";
      if (!out->empty()) std::cout << "plan written to " << *out << "\n";
      return plan.status == PlanStatus::optimal || plan.status == PlanStatus::feasible ? 0 : 1;
    };
  });
}

}  // namespace rescueplan::app
