#pragma once
// 2-opt* between two routes (ru != rv, of any kinds): route ru keeps its positions 0..i and continues with
// the tail of rv after position j; route rv keeps 0..j and continues with the tail of ru after i.
// i in 0..size(ru), j in 0..size(rv); a tail moved to a route of the other kind is measured by that kind's matrix.

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class TwoOptStar {
 public:
  // Change of cost; when it is not below `limit`, any value not below it may be returned instead.
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t rv,
                  std::size_t j, double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const;

 private:
  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

}  // namespace rescueplan::heuristics::memetic
