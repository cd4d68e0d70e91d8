#include "pipeline/methods.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "formulation/constructive_check.h"
#include "formulation/exact/branch_and_price.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/milp.h"
#include "formulation/obvious_infeasibility.h"
#include "heuristics/genetic_algorithm.h"
#include "heuristics/memetic/memetic.h"
#include "heuristics/mission_insertion.h"
#include "heuristics/route_score.h"
#include "heuristics/random_allocation.h"

namespace rescueplan::pipeline {
namespace {

// A seed as the plan records it: a signed integer where it fits, else unsigned (above 2^63 - 1).
void record_seed(MethodRecord& record, const std::string& key, std::uint64_t seed) {
  if (seed <= static_cast<std::uint64_t>(INT64_MAX))
    set_method(record, key, static_cast<std::int64_t>(seed));
  else
    set_method(record, key, seed);
}

// The seed as the heuristics record it: -1 (not recorded) when it does not fit their signed field.
std::int64_t recorded_seed(std::uint64_t seed) {
  return seed <= static_cast<std::uint64_t>(INT64_MAX) ? static_cast<std::int64_t>(seed) : -1;
}

// One allocation method: what it needs of the options, and the budget left (0: none).
struct Context {
  const Instance& instance;
  const TravelMatrices& travel;
  const SolveOptions& options;
  Rng& rng;
  double budget_s;
};

// The methods that only allocate and order (random, k-means, constructive) cut their routes into sorties for
// the run's objective, not for the makespan their own code assumes; feasibility does not depend on it.
void cut_for_objective(const Context& c, SolveResult& r) {
  r.assignment.sortie_sizes.clear();
  r.assignment = with_best_sortie_cuts(c.instance, c.travel, std::move(r.assignment), c.options.objective);
  r.cost = assignment_cost(c.instance, c.travel, r.assignment);
}

void run_constructive(const Context& c, MethodRun& run) {
  SolveResult& r = run.result;
  if (heuristics::needs_mission_timing(c.instance, c.options.objective)) {
    // Timed routes: insertion by the run's objective under every rule, deadlines included.
    const heuristics::MissionInsertion made = heuristics::mission_insertion(c.instance, c.travel, c.options.objective);
    r.assignment.routes = made.routes;
    cut_for_objective(c, r);
    r.status = r.cost.feasible ? PlanStatus::feasible : PlanStatus::infeasible;
    r.reason = r.cost.reason;
    set_method(r.method, "allocation", std::string("constructive"));
    set_method(r.method, "constructive.rule", std::string("mission insertion"));
    if (made.forced > 0) set_method(r.method, "constructive.forced_tasks", static_cast<std::int64_t>(made.forced));
    return;
  }
  const ConstructiveResult made = constructive_assignment(c.instance, c.travel);
  r.assignment.routes = made.routes;
  cut_for_objective(c, r);
  // The constructive pass checks one sortie per route and no deadlines; the cost of its cut routes decides.
  r.status = r.cost.feasible ? PlanStatus::feasible : PlanStatus::infeasible;
  r.reason = r.cost.feasible ? "" : (made.reason.empty() ? r.cost.reason : made.reason);
  set_method(r.method, "allocation", std::string("constructive"));
}

void run_exact(const Context& c, MethodRun& run) {
  exact::ExactDpOptions o;
  o.objective = c.options.objective;
  run.result = exact::solve_exact_dp(c.instance, c.travel, o);
}

void run_milp(const Context& c, MethodRun& run) {
  exact::MilpOptions o;
  o.objective = c.options.objective;
  if (c.budget_s > 0) {
    o.time_limit_s = c.budget_s;
    o.max_nodes = 0;  // the clock alone, as asked; without it the node budget keeps runs reproducible
  }
  o.seed = recorded_seed(c.options.seed);
  exact::MilpResult m = exact::solve_milp(c.instance, c.travel, o);
  if (std::isfinite(m.best_bound)) {
    run.method_bound = m.best_bound;
    run.method_bound_name = "milp-cbc best bound";
  }
  run.result = std::move(m.solve);
}

// Branch-and-price minimises total distance; for another objective, or deadlines it cannot time, it refuses
// (std::invalid_argument) as the MILP does. Without a time limit it gets 60 s after its start plan.
void run_bnp(const Context& c, MethodRun& run) {
  if (const std::string why = exact::branch_and_price_unsupported(c.instance, c.options.objective); !why.empty())
    throw std::invalid_argument("--allocation bnp: " + why);
  const double budget_s = c.budget_s > 0 ? c.budget_s : 60.0;
  const auto began = Clock::now();
  // A plan to start from, so that a search the limit ends still returns a good one and prunes from the root.
  heuristics::memetic::MemeticOptions m = heuristics::memetic::start_plan_options(c.options.memetic, budget_s);
  m.seed = recorded_seed(c.options.seed);
  const SolveResult start = heuristics::memetic::solve_memetic(c.instance, c.travel, m, c.rng);
  exact::BranchAndPriceOptions o;
  // Without a limit, 60 s of its own: the plan records the limit, and a search that ends before it must write
  // the same bytes on every run (the rest of a budget after the start would differ by microseconds).
  o.time_limit_s = c.budget_s > 0 ? std::max(budget_s - std::chrono::duration<double>(Clock::now() - began).count(), 1e-3)
                                  : 60.0;
  exact::BranchAndPriceResult b = exact::solve_branch_and_price(c.instance, c.travel, o, &start.assignment);
  set_method(b.solve.method, "bnp.start", std::string("memetic"));
  set_method(b.solve.method, "bnp.start_distance_m", start.cost.total_distance_m);
  if (std::isfinite(b.bound)) {
    run.method_bound = b.bound;
    run.method_bound_name = "branch-and-price bound";
  }
  run.result = std::move(b.solve);
}

void run_memetic(const Context& c, MethodRun& run) {
  heuristics::memetic::MemeticOptions o = c.options.memetic;
  o.objective = c.options.objective;
  o.seed = recorded_seed(c.options.seed);
  if (c.budget_s > 0) o.time_limit_s = c.budget_s;
  run.result = heuristics::memetic::solve_memetic(c.instance, c.travel, o, c.rng);
}

void run_random(const Context& c, MethodRun& run) {
  heuristics::RandomOptions o;
  o.seed = recorded_seed(c.options.seed);
  run.result = heuristics::allocate_random(c.instance, c.travel, o, c.rng);
  cut_for_objective(c, run.result);
}

void run_kmeans(const Context& c, MethodRun& run) {
  heuristics::KMeansOptions o = c.options.kmeans;
  o.seed = recorded_seed(c.options.seed);
  run.result = heuristics::allocate_kmeans(c.instance, c.travel, o, c.rng);
  cut_for_objective(c, run.result);
}

void run_ga(const Context& c, MethodRun& run) {
  heuristics::GaOptions o = c.options.ga;
  o.objective = c.options.objective;
  o.seed = recorded_seed(c.options.seed);
  if (c.budget_s > 0) o.stop.time_limit_s = c.budget_s;
  heuristics::EvolutionResult e = heuristics::allocate_ga(c.instance, c.travel, o, c.rng);
  run.result = std::move(e.result);
  run.convergence = std::move(e.convergence);
}

void run_ega(const Context& c, MethodRun& run) {
  heuristics::EgaOptions o = c.options.ega;
  o.ga.objective = c.options.objective;
  o.ga.seed = recorded_seed(c.options.seed);
  if (c.budget_s > 0) o.ga.stop.time_limit_s = c.budget_s;
  heuristics::EvolutionResult e = heuristics::allocate_ega(c.instance, c.travel, o, c.rng);
  run.result = std::move(e.result);
  run.convergence = std::move(e.convergence);
}

struct Method {
  Allocation allocation;
  const char* name;
  Sequencing default_sequencing;  // cmaes only where the method leaves orders CMA-ES may shorten
  void (*run)(const Context&, MethodRun&);
};

constexpr std::array<Method, 9> kMethods{{
    {Allocation::constructive, "constructive", Sequencing::none, run_constructive},
    {Allocation::exact, "exact", Sequencing::none, run_exact},
    {Allocation::milp, "milp", Sequencing::none, run_milp},
    {Allocation::bnp, "bnp", Sequencing::none, run_bnp},
    {Allocation::random, "random", Sequencing::cmaes, run_random},
    {Allocation::kmeans, "kmeans", Sequencing::cmaes, run_kmeans},
    {Allocation::ga, "ga", Sequencing::cmaes, run_ga},
    {Allocation::ega, "ega", Sequencing::cmaes, run_ega},
    {Allocation::memetic, "memetic", Sequencing::none, run_memetic},
}};

const Method& method_of(Allocation allocation) {
  return *std::find_if(kMethods.begin(), kMethods.end(), [&](const Method& m) { return m.allocation == allocation; });
}

// What is left of the time limit for the allocation (0: no limit); never 0 once a limit is set, so that a
// method with nothing left stops at its first check rather than running unbounded.
double allocation_budget_s(const SolveOptions& options, Clock::time_point started) {
  if (!(options.time_limit_s > 0)) return 0.0;
  const double spent = std::chrono::duration<double>(Clock::now() - started).count();
  return std::max(options.time_limit_s - spent, 1e-3);
}

}  // namespace

const char* name_of(Allocation allocation) { return method_of(allocation).name; }

std::optional<Allocation> allocation_from_name(const std::string& name) {
  for (const Method& m : kMethods)
    if (name == m.name) return m.allocation;
  return std::nullopt;
}

const std::vector<std::string>& allocation_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Method& m : kMethods) n.emplace_back(m.name);
    return n;
  }();
  return names;
}

const char* name_of(Sequencing sequencing) { return sequencing == Sequencing::cmaes ? "cmaes" : "none"; }
const char* name_of(LegKind paths) { return paths == LegKind::rrt ? "rrt" : "geodesic"; }
const char* name_of(Smoothing smoothing) { return smoothing == Smoothing::ceres ? "ceres" : "none"; }

Sequencing default_sequencing(Allocation allocation) { return method_of(allocation).default_sequencing; }

Sequencing sequencing_of(const SolveOptions& options) {
  return options.sequencing ? *options.sequencing : default_sequencing(options.allocation);
}

MethodRun allocate(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options, Rng& rng,
                   Clock::time_point started) {
  return allocate_within(instance, travel, options, rng, allocation_budget_s(options, started));
}

MethodRun allocate_within(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options, Rng& rng,
                          double budget_s) {
  MethodRun run;
  // An instance that cannot have a plan gets its infeasible plan at once, with the reason, whatever the
  // method: a search would only run to its limit (or, unbounded, for ever) and could not name the cause.
  run.infeasible_on_its_face = obvious_infeasibility(instance, travel);
  if (!run.infeasible_on_its_face.empty()) {
    SolveResult& r = run.result;
    r.status = PlanStatus::infeasible;
    for (const std::string& why : run.infeasible_on_its_face) r.reason += (r.reason.empty() ? "" : "; ") + why;
    r.assignment.routes.assign(instance.vehicles().size(), {});
    r.cost = assignment_cost(instance, travel, r.assignment);
    set_method(r.method, "allocation", std::string(name_of(options.allocation)));
    run.allocation = run.result;
    return run;
  }
  method_of(options.allocation).run({instance, travel, options, rng, budget_s}, run);
  run.allocation = run.result;
  return run;
}

void sequence(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options, Rng& rng,
              MethodRun& run, std::optional<Clock::time_point> deadline) {
  if (sequencing_of(options) != Sequencing::cmaes || !run.infeasible_on_its_face.empty()) return;
  heuristics::SequencingOptions o = options.cmaes;
  o.deadline = deadline;
  o.seed = recorded_seed(options.seed);
  o.objective = options.objective;
  run.result = heuristics::sequence_solution(instance, travel, run.result, o, rng);
}

void record_method(const SolveOptions& options, SolveResult& result) {
  MethodRecord record{{"allocation", std::string(name_of(options.allocation))},
                      {"sequencing", std::string(name_of(sequencing_of(options)))},
                      {"paths", std::string(name_of(options.paths))},
                      {"smoothing", std::string("none")},
                      {"objective", std::string(to_string(options.objective))},
                      {"distances", std::string(options.distances == DistanceModel::euclidean ? "euclidean" : "geodesic")}};
  record_seed(record, "seed", options.seed);
  if (options.time_limit_s > 0) set_method(record, "time_limit_s", options.time_limit_s);
  if (options.paths == LegKind::rrt) {
    if (options.rrt.iterations > 0)
      set_method(record, "rrt.iterations", static_cast<std::int64_t>(options.rrt.iterations));
    else
      set_method(record, "rrt.time_budget_s", options.rrt.time_budget_s);
    record_seed(record, "rrt.seed", options.seed);
    set_method(record, "rrt.range_factor", options.rrt.range_factor);
    set_method(record, "rrt.goal_bias", options.rrt.goal_bias);
  }
  // The method's own entries follow; where it names a key the pipeline already recorded (the time limit it
  // was given is what was left of the command's), the command's own option is what reproduces the run.
  for (auto& [k, v] : result.method)
    if (std::none_of(record.begin(), record.end(), [&](const auto& entry) { return entry.first == k; }))
      set_method(record, k, v);
  result.method = std::move(record);
}

MethodRun run_method(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options,
                     Clock::time_point started) {
  const auto allocation_started = Clock::now();
  Rng rng(options.seed);
  MethodRun run = allocate(instance, travel, options, rng, started);
  sequence(instance, travel, options, rng, run);
  run.result.runtime_s = std::chrono::duration<double>(Clock::now() - allocation_started).count();
  record_method(options, run.result);
  return run;
}

}  // namespace rescueplan::pipeline
