// `rescueplan smooth`: smooth an existing plan (ours or another tool's), optionally cross-checked by Ipopt.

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
#include "smoothing/ipopt_cross_check.h"
#include "pipeline/plan_status.h"
#include "pipeline/smooth_safely.h"

namespace rescueplan::app {

void add_smooth_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto plan_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto cross_check = std::make_shared<bool>(false);
  auto picture = std::make_shared<std::string>();
  auto timeline = std::make_shared<std::string>();
  auto curvature = std::make_shared<std::string>();
  auto choice = std::make_shared<smoothing::PlanSmoothingOptions>();
  CLI::App* cmd = app.add_subcommand("smooth", "smooth the paths of a plan with Ceres and add a speed profile");
  input->add_to(*cmd);
  cmd->add_option("plan", *plan_path, "plan JSON (docs/formats.md)")->required();
  cmd->add_option("--out", *out, "smoothed plan to write")->required();
  cmd->add_flag("--cross-check", *cross_check, "also solve each route with Ipopt (hard constraints) and compare");
  cmd->add_option("--picture", *picture, "map of the smoothed plan, .png or .svg");
  cmd->add_option("--timeline-picture", *timeline, "Gantt chart: one row per vehicle, sorties, arrivals, deadlines; .png or .svg");
  cmd->add_option("--curvature-picture", *curvature, "curvature along the UGV paths against their limits, .png or .svg");
  add_smoothing_options(*cmd, *choice);
  cmd->callback([&run, input, plan_path, out, cross_check, picture, timeline, curvature, choice] {
    run = [input, plan_path, out, cross_check, picture, timeline, curvature, choice] {
      check_outputs({{"", input->path}, {"", *plan_path}}, {{"--out", *out}, {"--picture", *picture, OutputKind::picture}, {"--timeline-picture", *timeline, OutputKind::picture}, {"--curvature-picture", *curvature, OutputKind::picture}});
      const Instance instance = input->load();
      const Plan plan = read_plan(*plan_path);
      const validation::ValidationReport before = validation::validate_plan(instance, plan);
      if (!before.valid())
        std::cerr << "note: the input plan has " << before.violations.size() << " violation(s), first: "
                  << validation::format_violation(before.violations.front()) << "\n";
      pipeline::SmoothingStep step = pipeline::smooth_safely(instance, plan, *choice);
      const validation::ValidationReport after = pipeline::apply_validation(instance, step.plan);
      for (const std::string& line : step.report) std::cout << line << "\n";
      if (*cross_check)
        for (const Route& route : plan.routes) {
          if (route.tasks.empty()) continue;
          const auto result = smoothing::cross_check_with_ipopt(
              smoothing::smoothing_input(instance, route, *choice), choice->smoothing);
          std::cout << fmt::format("cross-check {}: Ceres objective {:.6g} ({:.3f} s), Ipopt {:.6g} ({:.3f} s, {}), "
                                   "largest waypoint difference {:.3g} m\n",
                                   route.vehicle, result.ceres_objective, result.ceres_time_s, result.ipopt_objective,
                                   result.ipopt_time_s, result.ipopt_status, result.max_waypoint_difference_m);
        }
      write_plan(*out, step.plan);
      if (!picture->empty()) draw_plan(instance, step.plan, *picture);
      if (!timeline->empty()) draw_timeline(instance, step.plan, *timeline);
      if (!curvature->empty()) draw_curvature(instance, step.plan, *curvature);
      print_plan_summary(instance, step.plan, 0.0, std::cout);
      std::cout << "plan written to " << *out << "\n";
      return after.valid() ? 0 : 1;
    };
  });
}

}  // namespace rescueplan::app
