#pragma once
// The memetic solver's local search: first improvement over granular neighbourhoods (task u and each of its
// nearest tasks v) with Relocate (u after v, u before v), SwapTasks, OrOpt (segments of 2 and 3, both
// directions), TwoOpt (same route) and TwoOptStar (different routes); TransferTask of u into every route of
// another kind and into one empty vehicle per type; then ResequenceRoute (Held-Karp) on short routes.
// Repeats until no move improves the evaluator's cost by more than 1e-9.

#include <cstdint>

#include "formulation/random.h"
#include "heuristics/memetic/cost_evaluator.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

struct LocalSearchOptions {
  int held_karp_max_tasks = 10;
};

struct LocalSearchStats {
  std::int64_t moves = 0;       // improving moves applied
  std::int64_t evaluations = 0;  // moves evaluated
};

// Deterministic for a given generator state (the visiting order of tasks and neighbours is shuffled).
LocalSearchStats local_search(SearchSolution& s, const CostEvaluator& ce, const LocalSearchOptions& options, Rng& rng);

}  // namespace rescueplan::heuristics::memetic
