#pragma once
// Transfer: the task at position i of route ru goes to its cheapest position in another route rv. The local
// search uses it to hand tasks between kinds (UGV to UAV and back, wherever rv's neighbours are) and to open
// an empty vehicle of each type.

#include "heuristics/memetic/relocate.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class TransferTask {
 public:
  // Change of cost of the best insertion (ties: the first position); 0 when ru == rv. When the change is not
  // below `limit`, any value not below it may be returned instead.
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t rv,
                  double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv) const;
  // The insertion position j (insert after position j of rv) chosen by evaluate.
  static std::size_t best_position(const SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv);

 private:
  Relocate relocate_;  // its buffers are reused
};

}  // namespace rescueplan::heuristics::memetic
