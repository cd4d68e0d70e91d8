#pragma once
// Relocate: the task at position i of route ru goes right after position j of route rv (j = 0: first),
// within a route or between two (of the same or another kind).

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class Relocate {
 public:
  // Change of cost; 0 for the identity move (j == i or j == i - 1 in the same route). When the change is not
  // below `limit`, any value not below it may be returned instead (SearchSolution::delta with a limit).
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t rv,
                  std::size_t j, double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const;

 private:
  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

}  // namespace rescueplan::heuristics::memetic
