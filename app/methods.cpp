#include "app/methods.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "app/seed_option.h"

#include "formulation/constructive_check.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/milp.h"
#include "formulation/random.h"
#include "heuristics/genetic_algorithm.h"
#include "heuristics/memetic/memetic.h"
#include "heuristics/random_allocation.h"

namespace rescueplan::app {
namespace {

// A seed as the plan records it: a signed integer where it fits, else unsigned (above 2^63 - 1).
void record_seed(MethodRecord& record, const std::string& key, std::uint64_t seed) {
  if (seed <= static_cast<std::uint64_t>(INT64_MAX))
    set_method(record, key, static_cast<std::int64_t>(seed));
  else
    set_method(record, key, seed);
}

SolveResult constructive(const Instance& instance, const TravelMatrices& travel) {
  SolveResult r;
  const ConstructiveResult c = constructive_assignment(instance, travel);
  r.assignment.routes = c.routes;
  r.status = c.feasible ? PlanStatus::feasible : PlanStatus::infeasible;
  r.reason = c.reason;
  r.cost = assignment_cost(instance, travel, r.assignment);
  set_method(r.method, "allocation", std::string("constructive"));
  return r;
}

heuristics::Objective objective_of(const MethodChoice& c) {
  return c.objective == "distance" ? heuristics::Objective::total_distance : heuristics::Objective::makespan;
}

// What is left of the command's time limit for the allocation (0: no limit); never 0 once a limit is set,
// so that a method with nothing left stops at its first check rather than running unbounded.
double allocation_budget_s(const MethodChoice& c, std::chrono::steady_clock::time_point started) {
  if (!(c.time_limit_s > 0)) return 0.0;
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return std::max(c.time_limit_s - spent, 1e-3);
}

MethodRun allocate(const Instance& instance, const TravelMatrices& travel, const MethodChoice& c, Rng& rng,
                   double budget_s) {
  const std::int64_t seed = recorded_seed(c.seed);
  MethodRun run;
  if (c.allocation == "constructive") {
    run.result = constructive(instance, travel);
  } else if (c.allocation == "exact") {
    exact::ExactDpOptions o;
    o.objective = c.objective == "distance" ? exact::Objective::distance : exact::Objective::makespan;
    run.result = exact::solve_exact_dp(instance, travel, o);
  } else if (c.allocation == "milp") {
    exact::MilpOptions o;
    o.objective = c.objective == "distance" ? exact::Objective::distance : exact::Objective::makespan;
    if (budget_s > 0) o.time_limit_s = budget_s;
    exact::MilpResult m = exact::solve_milp(instance, travel, o);
    if (std::isfinite(m.best_bound)) run.milp_best_bound = m.best_bound;
    run.result = std::move(m.solve);
  } else if (c.allocation == "memetic") {
    heuristics::memetic::MemeticOptions o = c.memetic;
    o.objective = objective_of(c);
    o.seed = seed;
    if (budget_s > 0) o.time_limit_s = budget_s;
    run.result = heuristics::memetic::solve_memetic(instance, travel, o, rng);
  } else if (c.allocation == "random") {
    heuristics::RandomOptions o;
    o.seed = seed;
    run.result = heuristics::allocate_random(instance, travel, o, rng);
  } else if (c.allocation == "kmeans") {
    heuristics::KMeansOptions o = c.kmeans;
    o.seed = seed;
    run.result = heuristics::allocate_kmeans(instance, travel, o, rng);
  } else if (c.allocation == "ga") {
    heuristics::GaOptions o = c.ga;
    o.objective = objective_of(c);
    o.seed = seed;
    if (budget_s > 0) o.stop.time_limit_s = budget_s;
    heuristics::EvolutionResult e = heuristics::allocate_ga(instance, travel, o, rng);
    run.result = std::move(e.result);
    run.convergence = std::move(e.convergence);
  } else {
    heuristics::EgaOptions o = c.ega;
    o.ga.objective = objective_of(c);
    o.ga.seed = seed;
    if (budget_s > 0) o.ga.stop.time_limit_s = budget_s;
    heuristics::EvolutionResult e = heuristics::allocate_ega(instance, travel, o, rng);
    run.result = std::move(e.result);
    run.convergence = std::move(e.convergence);
  }
  return run;
}

}  // namespace

std::string default_sequencing(const std::string& allocation) {
  return allocation == "ega" || allocation == "ga" || allocation == "kmeans" || allocation == "random" ? "cmaes" : "none";
}

std::int64_t recorded_seed(std::uint64_t seed) {
  return seed <= static_cast<std::uint64_t>(INT64_MAX) ? static_cast<std::int64_t>(seed) : -1;
}

const std::vector<std::string>& allocation_names() {
  static const std::vector<std::string> names{"constructive", "exact", "milp", "random", "kmeans", "ga", "ega", "memetic"};
  return names;
}

void MethodChoice::add_to(CLI::App& command) {
  command.add_option("--allocation", allocation, "task allocation method")
      ->check(CLI::IsMember(allocation_names()))
      ->capture_default_str();
  command.add_option("--sequencing", sequencing,
                     "none, or cmaes (random-key CMA-ES per vehicle); default cmaes after ega, ga, kmeans and random, "
                     "none after exact, milp, memetic and constructive, which order their routes themselves")
      ->check(CLI::IsMember({"none", "cmaes"}));
  command.add_option("--paths", paths, "geodesic (exact), or rrt (OMPL Informed-RRT* per leg)")
      ->check(CLI::IsMember({"geodesic", "rrt"}))
      ->capture_default_str();
  command.add_option("--rrt-iterations", rrt.iterations, "RRT*: iterations per leg (reproducible); 0: use --rrt-time")
      ->capture_default_str();
  command.add_option("--rrt-time", rrt.time_budget_s, "RRT*: seconds per leg when --rrt-iterations is 0 (not reproducible)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--objective", objective, "makespan or distance")
      ->check(CLI::IsMember({"makespan", "distance"}))
      ->capture_default_str();
  command.add_option("--distances", distances, "what allocation sees: geodesic, or euclidean (the paper's Eq. 5)")
      ->check(CLI::IsMember({"geodesic", "euclidean"}))
      ->capture_default_str();
  add_seed_option(command, seed);
  command.add_option("--time-limit", time_limit_s,
                     "seconds for the whole command, 0 for none: the allocation (ga, ega, memetic, milp) gets what is "
                     "left after reading the scenario and the distance matrices; sequencing, paths and smoothing are "
                     "bounded by their own iteration budgets, not by this (a run it stops is not reproducible)")
      ->check(CLI::NonNegativeNumber);
  // The GA and the EGA keep their own defaults (docs/heuristics.md); an option given sets both.
  const auto both = [this](auto field) {
    return [this, field](const auto& value) {
      ga.*field = value;
      ega.ga.*field = value;
    };
  };
  command.add_option_function<int>("--population", both(&heuristics::GaOptions::population), "GA/EGA population size")
      ->default_str(std::to_string(ga.population));
  command.add_option_function<int>("--generations", [this](int g) { ga.stop.max_generations = ega.ga.stop.max_generations = g; },
                                   "GA/EGA generations (G)")
      ->default_str(std::to_string(ga.stop.max_generations));
  command.add_option_function<int>("--tournament", both(&heuristics::GaOptions::tournament_size), "GA/EGA tournament size")
      ->default_str(std::to_string(ga.tournament_size));
  command.add_option_function<double>("--crossover-rate", both(&heuristics::GaOptions::crossover_rate),
                                      "GA/EGA PMX crossover probability")
      ->default_str(fmt::format("{}", ga.crossover_rate));
  command.add_option_function<double>("--mutation-rate", both(&heuristics::GaOptions::mutation_rate),
                                      "GA mutation probability; EGA: mu0")
      ->default_str(fmt::format("GA {}, EGA {}", ga.mutation_rate, ega.ga.mutation_rate));
  command.add_option("--alpha", ega.alpha, "EGA mutation decay: mu(g) = mu0 exp(-alpha g / G)")->capture_default_str();
  command.add_option("--elite", ega.elite_percent, "EGA elite share E, percent")->capture_default_str();
  command.add_option("--memetic-iterations", memetic.max_iterations, "memetic: offspring before it stops")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--memetic-stall", memetic.max_iterations_no_improvement,
                     "memetic: offspring without improvement before it stops")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--cmaes-sigma", cmaes.sigma0, "CMA-ES initial step in key space")->capture_default_str();
}

MethodRun solve_with(const Instance& instance, const TravelMatrices& travel, const MethodChoice& choice,
                     std::chrono::steady_clock::time_point started) {
  const auto allocation_started = std::chrono::steady_clock::now();
  const std::string sequencing = choice.sequencing.empty() ? default_sequencing(choice.allocation) : choice.sequencing;
  Rng rng(choice.seed);
  MethodRun run = allocate(instance, travel, choice, rng, allocation_budget_s(choice, started));
  run.allocation = run.result;
  if (sequencing == "cmaes") {
    heuristics::SequencingOptions o = choice.cmaes;
    o.seed = recorded_seed(choice.seed);
    run.result = heuristics::sequence_solution(instance, travel, run.result, o, rng);
  }
  run.result.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - allocation_started).count();
  MethodRecord record{{"allocation", choice.allocation}, {"sequencing", sequencing},
                      {"paths", choice.paths}, {"smoothing", std::string("none")},
                      {"objective", choice.objective}, {"distances", choice.distances}};
  record_seed(record, "seed", choice.seed);
  if (choice.time_limit_s > 0) set_method(record, "time_limit_s", choice.time_limit_s);
  if (choice.paths == "rrt") {
    if (choice.rrt.iterations > 0)
      set_method(record, "rrt.iterations", static_cast<std::int64_t>(choice.rrt.iterations));
    else
      set_method(record, "rrt.time_budget_s", choice.rrt.time_budget_s);
    record_seed(record, "rrt.seed", choice.seed);
    set_method(record, "rrt.range_factor", choice.rrt.range_factor);
    set_method(record, "rrt.goal_bias", choice.rrt.goal_bias);
  }
  for (auto& [k, v] : run.result.method) set_method(record, k, v);
  run.result.method = std::move(record);
  return run;
}

}  // namespace rescueplan::app
