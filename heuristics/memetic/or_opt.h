#pragma once
// Or-opt: the segment of `length` tasks starting at position i of route ru goes right after position j of
// route rv (j = 0: first), forward or reversed. Within a route j must lie outside [i - 1, i + length - 1].

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class OrOpt {
 public:
  // 0 for an identity or invalid move (segment past the route's end, j inside the segment). When the change
  // is not below `limit`, any value not below it may be returned instead.
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t length,
                  std::size_t rv, std::size_t j, bool reversed, double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t length, std::size_t rv, std::size_t j,
             bool reversed) const;
  static bool valid(const SearchSolution& s, std::size_t ru, std::size_t i, std::size_t length, std::size_t rv,
                    std::size_t j);

 private:
  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

}  // namespace rescueplan::heuristics::memetic
