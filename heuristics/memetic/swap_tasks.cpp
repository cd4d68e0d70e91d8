#include "heuristics/memetic/swap_tasks.h"

#include <algorithm>

namespace rescueplan::heuristics::memetic {

void SwapTasks::apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const {
  std::vector<std::size_t>& ta = ta_;
  s.tasks_of(ru, ta);
  if (ru == rv) {
    std::swap(ta[i - 1], ta[j - 1]);
    s.set_route(ru, ta);
    return;
  }
  std::vector<std::size_t>& tb = tb_;
  s.tasks_of(rv, tb);
  std::swap(ta[i - 1], tb[j - 1]);
  s.set_route(ru, ta);
  s.set_route(rv, tb);
}

}  // namespace rescueplan::heuristics::memetic
