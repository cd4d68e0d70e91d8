#include "app/methods.h"

#include <chrono>

#include "formulation/constructive_check.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/milp.h"
#include "formulation/random.h"
#include "heuristics/genetic_algorithm.h"
#include "heuristics/memetic/memetic.h"
#include "heuristics/random_allocation.h"

namespace rescueplan::app {
namespace {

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

Objective objective_of(const MethodChoice& c) {
  return c.objective == "distance" ? Objective::distance : Objective::makespan;
}

MethodRun allocate(const Instance& instance, const TravelMatrices& travel, const MethodChoice& c, Rng& rng) {
  const auto seed = static_cast<std::int64_t>(c.seed);
  if (c.allocation == "constructive") return {constructive(instance, travel), {}};
  if (c.allocation == "exact") {
    exact::ExactDpOptions o;
    o.objective = c.objective == "distance" ? Objective::distance : Objective::makespan;
    return {exact::solve_exact_dp(instance, travel, o), {}};
  }
  if (c.allocation == "milp") {
    exact::MilpOptions o;
    o.objective = c.objective == "distance" ? Objective::distance : Objective::makespan;
    if (c.time_limit_s > 0) {
      o.time_limit_s = c.time_limit_s;
      o.max_nodes = 0;  // the clock alone, as asked; without it the node budget keeps runs reproducible
    }
    o.seed = seed;
    return {exact::solve_milp(instance, travel, o).solve, {}};
  }
  if (c.allocation == "memetic") {
    heuristics::memetic::MemeticOptions o = c.memetic;
    o.objective = objective_of(c);
    o.seed = seed;
    if (c.time_limit_s > 0) o.time_limit_s = c.time_limit_s;
    return {heuristics::memetic::solve_memetic(instance, travel, o, rng), {}};
  }
  if (c.allocation == "random") {
    heuristics::RandomOptions o;
    o.seed = seed;
    return {heuristics::allocate_random(instance, travel, o, rng), {}};
  }
  if (c.allocation == "kmeans") {
    heuristics::KMeansOptions o = c.kmeans;
    o.seed = seed;
    return {heuristics::allocate_kmeans(instance, travel, o, rng), {}};
  }
  heuristics::EgaOptions o = c.ega;
  o.ga.objective = objective_of(c);
  o.ga.seed = seed;
  if (c.time_limit_s > 0) o.ga.stop.time_limit_s = c.time_limit_s;
  heuristics::EvolutionResult e = c.allocation == "ga" ? heuristics::allocate_ga(instance, travel, o.ga, rng)
                                                       : heuristics::allocate_ega(instance, travel, o, rng);
  return {std::move(e.result), std::move(e.convergence)};
}

}  // namespace

const std::vector<std::string>& allocation_names() {
  static const std::vector<std::string> names{"constructive", "exact", "milp", "random", "kmeans", "ga", "ega", "memetic"};
  return names;
}

void MethodChoice::add_to(CLI::App& command) {
  command.add_option("--allocation", allocation, "task allocation method")
      ->check(CLI::IsMember(allocation_names()))
      ->capture_default_str();
  command.add_option("--sequencing", sequencing, "none, or cmaes (random-key CMA-ES per vehicle)")
      ->check(CLI::IsMember({"none", "cmaes"}))
      ->capture_default_str();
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
  command.add_option("--seed", seed, "random seed")->capture_default_str();
  command.add_option("--time-limit", time_limit_s, "GA/EGA/MILP seconds, 0 for the default (a run it stops is not reproducible)")
      ->check(CLI::NonNegativeNumber);
  heuristics::GaOptions& ga = ega.ga;
  command.add_option("--population", ga.population, "GA/EGA population size")->capture_default_str();
  command.add_option("--generations", ga.stop.max_generations, "GA/EGA generations (G)")->capture_default_str();
  command.add_option("--tournament", ga.tournament_size, "GA/EGA tournament size")->capture_default_str();
  command.add_option("--crossover-rate", ga.crossover_rate, "GA/EGA PMX crossover probability")->capture_default_str();
  command.add_option("--mutation-rate", ga.mutation_rate, "GA mutation probability; EGA: mu0")->capture_default_str();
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

MethodRun solve_with(const Instance& instance, const TravelMatrices& travel, const MethodChoice& choice) {
  const auto started = std::chrono::steady_clock::now();
  Rng rng(choice.seed);
  MethodRun run = allocate(instance, travel, choice, rng);
  if (choice.sequencing == "cmaes") {
    heuristics::SequencingOptions o = choice.cmaes;
    o.seed = static_cast<std::int64_t>(choice.seed);
    run.result = heuristics::sequence_solution(instance, travel, run.result, o, rng);
  }
  run.result.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  MethodRecord record{{"allocation", choice.allocation}, {"sequencing", choice.sequencing},
                      {"paths", choice.paths}, {"smoothing", std::string("none")},
                      {"objective", choice.objective}, {"distances", choice.distances},
                      {"seed", static_cast<std::int64_t>(choice.seed)}};
  if (choice.time_limit_s > 0) set_method(record, "time_limit_s", choice.time_limit_s);
  if (choice.paths == "rrt") {
    if (choice.rrt.iterations > 0)
      set_method(record, "rrt.iterations", static_cast<std::int64_t>(choice.rrt.iterations));
    else
      set_method(record, "rrt.time_budget_s", choice.rrt.time_budget_s);
    set_method(record, "rrt.seed", static_cast<std::int64_t>(choice.seed));
    set_method(record, "rrt.range_factor", choice.rrt.range_factor);
    set_method(record, "rrt.goal_bias", choice.rrt.goal_bias);
  }
  for (auto& [k, v] : run.result.method) set_method(record, k, v);
  run.result.method = std::move(record);
  return run;
}

}  // namespace rescueplan::app
