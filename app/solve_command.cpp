// `rescueplan solve`: allocate, sequence, build paths, validate, write the plan, print a summary.

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "app/certificate_step.h"
#include "app/commands.h"
#include "app/methods.h"
#include "heuristics/rrt/rrt_legs.h"
#include "app/curvature_chart.h"
#include "app/output_files.h"
#include "app/plan_picture.h"
#include "app/plan_summary.h"
#include "app/scenario_input.h"
#include "app/smoothing_step.h"
#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "formulation/leg_paths.h"
#include "formulation/plan_builder.h"
#include "formulation/plan_io.h"
#include "app/validation_step.h"

namespace rescueplan::app {
namespace {

// Stage times on stderr, so that a long run shows where it is while stdout stays the plan's summary.
class Progress {
 public:
  explicit Progress(std::chrono::steady_clock::time_point start) : start_(start) {}
  void say(const std::string& stage) const {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::cerr << fmt::format("[{:7.2f} s] {}\n", s, stage);
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

void add_solve_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto opt = std::make_shared<MethodChoice>();
  auto out = std::make_shared<std::string>();
  auto picture = std::make_shared<std::string>();
  auto curvature = std::make_shared<std::string>();
  auto smooth = std::make_shared<std::string>("ceres");
  auto smoothing_choice = std::make_shared<SmoothingChoice>();
  CLI::App* cmd = app.add_subcommand("solve", "plan a mission: allocate, sequence, build paths, validate, write");
  input->add_to(*cmd);
  opt->add_to(*cmd);
  cmd->add_option("--out", *out, "plan file to write (FORMATS.md)");
  cmd->add_option("--picture", *picture, "map of the plan, .png or .svg");
  cmd->add_option("--curvature-picture", *curvature, "curvature along the UGV paths against their limits, .png or .svg");
  cmd->add_option("--smooth", *smooth, "ceres (smoothed paths with a speed profile) or none")
      ->check(CLI::IsMember({"ceres", "none"}))
      ->capture_default_str();
  smoothing_choice->add_to(*cmd);
  cmd->callback([&run, input, opt, out, picture, curvature, smooth, smoothing_choice] {
    run = [input, opt, out, picture, curvature, smooth, smoothing_choice] {
      // The time limit covers the whole command, reading the scenario included.
      const auto started = std::chrono::steady_clock::now();
      require_picture_path(*picture, "--picture");
      require_picture_path(*curvature, "--curvature-picture");
      require_writable_folder(*out);
      const Instance instance = input->load();
      Progress progress(started);
      const TravelMatrices travel = travel_matrices(instance, opt->distance_model());
      progress.say(fmt::format("{} distance matrices", opt->distances));
      const MethodRun run = solve_with(instance, travel, *opt, started);
      const std::string sequencing = opt->sequencing.empty() ? default_sequencing(opt->allocation) : opt->sequencing;
      progress.say(fmt::format("allocation {}, sequencing {}", opt->allocation, sequencing));
      CertificateInput proof;
      proof.objective = opt->objective == "distance" ? exact::Objective::distance : exact::Objective::makespan;
      proof.allocation = &run.allocation;
      proof.final = &run.result;
      proof.proven_optimal_here = opt->allocation == "exact" && opt->distance_model() == DistanceModel::geodesic &&
                                  run.allocation.status == PlanStatus::optimal;
      if (opt->distance_model() == DistanceModel::geodesic) proof.extra_bound = run.milp_best_bound;
      const Certificate certificate =
          opt->distance_model() == DistanceModel::geodesic
              ? certify(instance, travel, proof)
              : certify(instance, travel_matrices(instance, DistanceModel::geodesic), proof);
      progress.say(fmt::format("certificate: {}", certificate.lower_bound_name));
      std::unique_ptr<LegPaths> legs;
      heuristics::RrtLegs* rrt = nullptr;
      if (opt->paths == "rrt") {
        heuristics::RrtOptions o = opt->rrt;
        o.seed = opt->seed;
        auto made = std::make_unique<heuristics::RrtLegs>(instance, o);
        rrt = made.get();
        legs = std::move(made);
      } else {
        legs = geodesic_legs(instance);
      }
      Plan plan = build_plan(instance, run.result, *legs);
      plan.certificate = certificate;
      progress.say(fmt::format("{} paths", opt->paths));
      if (*smooth == "ceres") {
        plan = smooth_safely(instance, plan, smoothing_choice->options).plan;
        progress.say("smoothing");
      }
      apply_validation(instance, plan);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (!out->empty()) write_file_atomically(*out, plan_to_json(plan));
      if (!picture->empty()) draw_plan(instance, plan, *picture);
      if (!curvature->empty()) draw_curvature(instance, plan, *curvature);
      print_plan_summary(instance, plan, seconds, std::cout);
      if (rrt)
        for (const heuristics::LegReport& r : rrt->reports()) std::cout << "  rrt leg " << heuristics::brief_report(r) << "\n";
      if (!out->empty()) std::cout << "plan written to " << *out << "\n";
      return plan.status == PlanStatus::optimal || plan.status == PlanStatus::feasible ? 0 : 1;
    };
  });
}

}  // namespace rescueplan::app
