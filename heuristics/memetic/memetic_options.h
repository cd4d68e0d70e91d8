#pragma once
// Options of the memetic solver (heuristics/memetic/memetic.h), with documented defaults (docs/heuristics.md,
// "Memetic"). Ceres' IsValid habit: invalid_reason() says what is wrong, record() writes every option.

#include <cstdint>
#include <string>

#include "formulation/plan.h"
#include "heuristics/fitness.h"

namespace rescueplan::heuristics::memetic {

struct MemeticOptions {
  // makespan: min-max of route durations, ties broken by total distance; total_distance: the sum of route
  // lengths, ties broken by makespan; latency: the sum of priority x arrival, ties broken by makespan (always
  // under the mission model, docs/heuristics.md). The tie-break enters the search cost as tie_weight * secondary.
  Objective objective = Objective::makespan;
  double tie_weight = 1e-6;  // cost units per unit of the secondary objective (s per m, or m per s)

  // Stop at the first of these (0: none). The clock is read only between offspring, so a run that is not
  // stopped by the time limit is identical on any machine.
  double time_limit_s = 2.0;
  std::int64_t max_iterations = 0;                  // offspring generated
  std::int64_t max_iterations_no_improvement = 0;   // offspring since the best feasible solution improved

  // Population (HGS-CVRP's defaults): each subpopulation (feasible, infeasible) holds min_population to
  // min_population + generation_size individuals; biased fitness = cost rank + (1 - elite / size) *
  // diversity rank, diversity the mean broken-pairs distance to the `close` nearest individuals.
  int min_population = 25;
  int generation_size = 40;
  int initial_individuals = 100;  // random giant tours decoded and improved at each (re)start ...
  int initial_batch = 4;          // ... this many before the first offspring, the others one per offspring
  int elite = 4;
  int close = 5;
  std::int64_t restart_after = 5000;  // offspring without improvement of the best before a restart (0: never)

  // Local search: granular neighbourhoods of the `granular_neighbours` nearest tasks; routes of at most
  // held_karp_max_tasks tasks are resequenced exactly (Held-Karp) when the moves are exhausted.
  int granular_neighbours = 20;
  int held_karp_max_tasks = 10;
  // SWAP* between routes whose sectors around the base overlap (heuristics/memetic/swap_star.h); not under
  // the mission model.
  bool swap_star = true;

  // Penalties for payload and range excess, adapted every penalty_update_interval local searches towards
  // target_feasible feasible local-search outcomes; infeasible outcomes are repaired with probability
  // repair_probability under ten times the weights.
  double target_feasible = 0.2;
  int penalty_update_interval = 100;
  double repair_probability = 0.5;

  // Islands (docs/heuristics.md, "Islands"): with islands > 1, that many populations evolve in parallel, each
  // on its own generator drawn from the caller's, and after every migration_interval offspring of each, the
  // best feasible solution of all is copied into the others. The offspring budget is shared among them; the
  // stall count is checked at these points only. islands = 1 is the single population on the caller's
  // generator. Results depend on the seed and on islands, not on the machine (unless the clock stops them).
  int islands = 1;
  std::int64_t migration_interval = 100;

  // Offspring in batches (docs/heuristics.md, "Offspring in batches"): each batch draws offspring_batch
  // offspring from the population as it stands, every draw from the island's generator in a fixed order
  // (parents, crossover, then one generator seed per offspring for its local search), educates them apart,
  // up to `threads` at once, and admits them in the order drawn. So the plan depends on offspring_batch and
  // the seed, never on `threads`. offspring_batch = 1 is the serial search, draw for draw.
  int offspring_batch = 2;
  // Threads per island that educate a batch (0: one per offspring of a batch, at most the hardware's).
  // With islands > 1 each island runs on one thread. Not recorded: it changes the time, not the plan.
  int threads = 0;

  std::int64_t seed = -1;  // recorded only (the Rng passed in must come from it); -1: not recorded

  std::string invalid_reason() const;
  void record(MethodRecord& method, const std::string& prefix) const;
};

// `base` bounded to give an exact search its start plan for total distance (`solve --allocation bnp`,
// `exact_bench bnp`): 2,000 offspring, or 500 without improvement, so that the run repeats, and at most a
// tenth of the exact search's budget, a safety on large instances (a run the clock stops does not repeat).
MemeticOptions start_plan_options(MemeticOptions base, double budget_s);

}  // namespace rescueplan::heuristics::memetic
