#pragma once
// 2-opt within a route: the tasks at positions i..j (1 <= i < j <= size) of route r are visited in reverse.

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class TwoOpt {
 public:
  // Change of cost; when it is not below `limit`, any value not below it may be returned instead.
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t r, std::size_t i, std::size_t j,
                  double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t r, std::size_t i, std::size_t j) const;

 private:
  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

}  // namespace rescueplan::heuristics::memetic
