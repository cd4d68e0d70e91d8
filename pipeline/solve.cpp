#include "pipeline/solve.h"

#include <fmt/format.h>
#include <optional>

#include "formulation/geometry_profiles.h"
#include "formulation/plan_builder.h"
#include "heuristics/solve_result.h"
#include "pipeline/certificate.h"
#include "pipeline/legs.h"
#include "pipeline/plan_status.h"
#include "pipeline/smooth_safely.h"
#include "pipeline/stage_budget.h"

namespace rescueplan::pipeline {
namespace {

// Times one stage and hands its report to the observer.
class Stages {
 public:
  Stages(std::vector<StageReport>& reports, const StageObserver& observer) : reports_(reports), observer_(observer) {}
  void start() { started_ = Clock::now(); }
  void done(const std::string& name, std::string text) {
    reports_.push_back({name, std::chrono::duration<double>(Clock::now() - started_).count(), std::move(text)});
    if (observer_) observer_(reports_.back());
    started_ = Clock::now();
  }

 private:
  std::vector<StageReport>& reports_;
  const StageObserver& observer_;
  Clock::time_point started_ = Clock::now();
};

}  // namespace

Solved solve(const Instance& instance, const SolveOptions& options, const StageObserver& observer,
             Clock::time_point started, const GeometryProfiles* same_map) {
  Solved out;
  Stages stages(out.stages, observer);
  StageBudget budget(options, started);
  const bool geodesic_seen = options.distances == DistanceModel::geodesic;

  // Each kind's graph and geodesic matrix, built once: the allocation (geodesic model), the certificate
  // (always in the geodesic model) and the legs all read them.
  stages.start();
  const auto geometry_started = Clock::now();
  const GeometryProfiles profiles = same_map ? GeometryProfiles(instance, *same_map) : GeometryProfiles(instance);
  const TravelMatrices travel = travel_matrices(instance, profiles, options.distances);
  stages.done("geometry", fmt::format("{} distance matrices", geodesic_seen ? "geodesic" : "euclidean"));

  const auto allocation_started = Clock::now();
  budget.share_out(allocation_started, std::chrono::duration<double>(allocation_started - geometry_started).count());
  Rng rng(options.seed);
  MethodRun run = allocate_within(instance, travel, options, rng, budget.seconds_for(Stage::allocation));
  stages.done("allocation", fmt::format("{}: {}", name_of(options.allocation), heuristics::brief_report(run.result)));
  sequence(instance, travel, options, rng, run, budget.end_of(Stage::sequencing));
  run.result.runtime_s = std::chrono::duration<double>(Clock::now() - allocation_started).count();
  record_method(options, run.result);
  const MethodValue* cut = find_method(run.result.method, "cmaes.routes_stopped_by_time_limit");
  stages.done("sequencing", cut ? fmt::format("{}, stopped by the time limit on {} route(s)", name_of(sequencing_of(options)),
                                              std::get<std::int64_t>(*cut))
                                : std::string(name_of(sequencing_of(options))));

  // The proof is about the geodesic model, whatever the allocation saw.
  CertificateInput proof;
  proof.objective = options.objective;
  proof.allocation = &run.allocation;
  proof.final = &run.result;
  proof.proven_optimal_here = (options.allocation == Allocation::exact || options.allocation == Allocation::bnp) &&
                              geodesic_seen && run.allocation.status == PlanStatus::optimal;
  if (options.allocation == Allocation::bnp) proof.proven_by = "branch-and-price";
  if (geodesic_seen) {
    proof.extra_bound = run.method_bound;
    proof.extra_bound_name = run.method_bound_name;
  }
  proof.deadline = budget.end_of(Stage::certificate);
  std::optional<Certificate> certificate;
  if (!options.certificate) {
    stages.done("certificate", "none: not asked for");
  } else if (run.infeasible_on_its_face.empty()) {
    certificate = geodesic_seen ? certify(instance, travel, proof)
                                : certify(instance, travel_matrices(instance, profiles, DistanceModel::geodesic), proof);
    stages.done("certificate", fmt::format("lower bound: {}", certificate->lower_bound_name));
  } else {
    stages.done("certificate", "none: no plan can exist");
  }

  Plan plan;
  {
    const ChosenLegs legs(instance, profiles, options);
    plan = build_plan(instance, run.result, legs.legs());
    out.rrt_legs = legs.rrt_reports();
  }
  plan.certificate = certificate;
  stages.done("paths", name_of(options.paths));

  if (options.smoothing == Smoothing::ceres) {
    smoothing::PlanSmoothingOptions smoothing_options = options.smoothing_options;
    smoothing_options.smoothing.deadline = budget.end_of(Stage::smoothing);
    SmoothingStep step = smooth_safely(instance, plan, smoothing_options);
    plan = std::move(step.plan);
    out.smoothing_report = std::move(step.report);
    out.warnings.insert(out.warnings.end(), step.warnings.begin(), step.warnings.end());
    stages.done("smoothing", fmt::format("ceres, {} route(s){}", plan.routes.size(),
                                         step.warnings.empty() ? "" : "; " + step.warnings.front()));
  } else {
    stages.done("smoothing", "none");
  }

  const validation::ValidationReport verdict = apply_validation(instance, plan);
  stages.done("validation", verdict.valid() ? std::string("valid")
                                            : fmt::format("{} violation(s)", verdict.violations.size()));
  out.plan = std::move(plan);
  return out;
}

}  // namespace rescueplan::pipeline
