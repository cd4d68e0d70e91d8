#pragma once
// Resequence: route r is visited in the Held-Karp optimal order of its own tasks (same tasks, same load and
// service, length never longer), by exact::held_karp (formulation/exact/held_karp.h).

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class ResequenceRoute {
 public:
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t r) const;
  void apply(SearchSolution& s, std::size_t r) const;
  static std::vector<std::size_t> optimal_order(const SearchSolution& s, std::size_t r);
};

}  // namespace rescueplan::heuristics::memetic
