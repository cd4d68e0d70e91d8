#pragma once
// The memetic solver's local search: first improvement over granular neighbourhoods (task u and each of its
// nearest tasks v) with Relocate (u after v, u before v), SwapTasks, OrOpt (segments of 2 and 3, both
// directions), TwoOpt (same route) and TwoOptStar (different routes); TransferTask of u into the routes of
// another type that serve u's neighbours and into one empty vehicle per type; then ResequenceRoute
// (Held-Karp) on short routes changed since their last try. With swap_star, after each pass over the tasks,
// SWAP* (swap_star.h) between every two non-empty routes whose sectors around the base overlap and one of
// which changed since the last try; not under the mission model, where a route's cost is not a function of
// its length and SWAP*'s cheapest positions mean nothing.
// Repeats until no move improves the evaluator's cost by more than improvement_tolerance (relative), or until
// the termination condition holds.

#include <cstdint>

#include "core/random.h"
#include "formulation/termination.h"
#include "heuristics/memetic/cost_evaluator.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

// A move is applied only when its cost change is below -improvement_tolerance * max(1, |cost|). Relative,
// because the penalty weights grow to 1e6 cost units per kg and more: the rounding of a move's computed
// change then exceeds 1e-9, and with that absolute threshold moves that change nothing looked improving, so
// the search cycled for ever (measured: cost 24819873.646500859 unchanged over 36,781 applied moves).
// Relative 1e-9 is far above the rounding (tests/memetic/local_search_test.cpp checks 100x).
inline constexpr double improvement_tolerance = 1e-9;

struct LocalSearchOptions {
  int held_karp_max_tasks = 10;
  bool swap_star = true;
};

struct LocalSearchStats {
  std::int64_t moves = 0;       // improving moves applied
  std::int64_t evaluations = 0;  // moves evaluated
  bool stopped = false;          // `stop` held before a local optimum was reached
};

// Deterministic for a given generator state (the visiting order of tasks and neighbours is shuffled).
// `stop` is asked (with the caller's `progress`, which the search does not advance) after each task's
// neighbourhood and each route's resequencing, so only a deadline in it can end the search early; s is then
// a valid solution, improved as far as the search got.
LocalSearchStats local_search(SearchSolution& s, const CostEvaluator& ce, const LocalSearchOptions& options, Rng& rng,
                              const Termination& stop = {}, const Progress& progress = {});

}  // namespace rescueplan::heuristics::memetic
