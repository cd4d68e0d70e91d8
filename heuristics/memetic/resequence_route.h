#pragma once
// Resequence: route r is visited in the Held-Karp optimal order of its own tasks (same tasks, same load and
// service, length never longer): exact::held_karp's order (formulation/exact/held_karp.h).

#include <span>

#include "core/distance_matrix.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class ResequenceRoute {
 public:
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t r) const;
  void apply(SearchSolution& s, std::size_t r) const;
  static std::vector<std::size_t> optimal_order(const SearchSolution& s, std::size_t r);
  // Task nodes (not 0) in the order exact::held_karp returns for them in this input order; unchanged when
  // no finite tour exists.
  static std::vector<std::size_t> held_karp_order(const DistanceMatrix& m, std::span<const std::size_t> nodes);
};

}  // namespace rescueplan::heuristics::memetic
