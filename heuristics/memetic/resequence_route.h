#pragma once
// Resequence: route r is visited in the Held-Karp optimal order of its own tasks (same tasks, same load and
// service, length never longer), by exact::held_karp (formulation/exact/held_karp.h), remembered across
// local searches in the SearchData's ResequenceCache (resequence_cache.h), which answers exactly what
// held_karp_order would.

#include <span>

#include "core/distance_matrix.h"
#include "heuristics/memetic/resequence_cache.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class ResequenceRoute {
 public:
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t r) const;
  void apply(SearchSolution& s, std::size_t r) const;
  // Route r's task nodes in the order held_karp_order gives them, by way of the cache.
  static std::vector<std::size_t> optimal_order(const SearchSolution& s, std::size_t r);
  // Task nodes (not 0) in their Held-Karp order by m, ties broken as exact::held_karp breaks them for this
  // input order; the nodes unchanged when no finite tour exists. Uncached.
  static std::vector<std::size_t> held_karp_order(const DistanceMatrix& m, std::span<const std::size_t> nodes);
};

}  // namespace rescueplan::heuristics::memetic
