// Heuristics timings (docs/BENCHMARKS.md, "Heuristics"): GA and EGA time per generation on the paper's
// setups (15 and 30 tasks with 10 UAVs + 5 UGVs, 60 tasks with 20 + 10; no obstacles, Euclidean), and
// CMA-ES sequencing time per route. Fixed seeds; the default options of each method unless stated.
#include <benchmark/benchmark.h>

#include "formulation/scenario_generator.h"
#include "formulation/travel_matrices.h"
#include "heuristics/genetic_algorithm.h"
#include "heuristics/random_allocation.h"
#include "heuristics/sequencing.h"

namespace {

using namespace rescueplan;
using namespace rescueplan::heuristics;

Instance paper_instance(int tasks) {
  GeneratorOptions o;
  o.tasks = tasks;
  o.uavs = tasks >= 60 ? 20 : 10;
  o.ugvs = tasks >= 60 ? 10 : 5;
  o.obstacles = 0;
  o.seed = 1;
  return generate_scenario(o);
}

constexpr int generations = 50;

template <bool Enhanced>
void BM_GeneticAlgorithm(benchmark::State& state) {
  const Instance instance = paper_instance(static_cast<int>(state.range(0)));
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  double distance = 0.0;
  for (auto _ : state) {
    Rng rng(1);
    EvolutionResult r;
    if constexpr (Enhanced) {
      EgaOptions o;
      o.ga.stop.max_generations = generations;
      r = allocate_ega(instance, travel, o, rng);
    } else {
      GaOptions o;
      o.stop.max_generations = generations;
      r = allocate_ga(instance, travel, o, rng);
    }
    distance = r.result.cost.total_distance_m;
    benchmark::DoNotOptimize(r);
  }
  // Seconds per generation (population 100; the initial population counts as part of the run).
  state.counters["per_generation"] =
      benchmark::Counter(static_cast<double>(generations), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["total_distance_m"] = distance;
}
BENCHMARK(BM_GeneticAlgorithm<false>)->Name("GA")->Arg(15)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeneticAlgorithm<true>)->Name("EGA")->Arg(15)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);

// One route of n tasks (the first n tasks of the 60-task instance, in index order) sequenced with the
// default budget of 200 n^2 evaluations.
void BM_SequenceRoute(benchmark::State& state) {
  const Instance instance = paper_instance(60);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  std::vector<std::size_t> route(static_cast<std::size_t>(state.range(0)));
  for (std::size_t i = 0; i < route.size(); ++i) route[i] = i;
  double before = 0.0, after = 0.0;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    Rng rng(1);
    const RouteSequence s = sequence_route(travel.air, route, {}, rng);
    before = s.length_before;
    after = s.length_after;
    evaluations = s.evaluations;
    benchmark::DoNotOptimize(s);
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["improvement_pct"] = 100.0 * (before - after) / before;
}
BENCHMARK(BM_SequenceRoute)->Name("CmaesSequenceRoute")->Arg(4)->Arg(7)->Arg(10)->Arg(15)->Unit(benchmark::kMillisecond);

// Sequencing a whole Random allocation of the 15-task instance (every vehicle's route), per route.
void BM_SequenceAssignment(benchmark::State& state) {
  const Instance instance = paper_instance(static_cast<int>(state.range(0)));
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  Rng arng(1);
  const SolveResult allocated = allocate_random(instance, travel, {}, arng);
  std::size_t busy = 0;
  for (const auto& r : allocated.assignment.routes) busy += r.size() >= 2;
  double before = allocated.cost.total_distance_m, after = 0.0;
  for (auto _ : state) {
    Rng rng(1);
    SequencingResult s = sequence_with_cmaes(instance, travel, allocated.assignment, {}, rng);
    after = assignment_cost(instance, travel, s.assignment).total_distance_m;
    benchmark::DoNotOptimize(s);
  }
  state.counters["routes_2plus"] = static_cast<double>(busy);
  state.counters["per_route_2plus"] =
      benchmark::Counter(static_cast<double>(busy), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["improvement_pct"] = 100.0 * (before - after) / before;
}
BENCHMARK(BM_SequenceAssignment)->Name("CmaesSequenceRandomAssignment")->Arg(15)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
