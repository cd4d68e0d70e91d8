#include "heuristics/memetic/relocate.h"

namespace rescueplan::heuristics::memetic {

void Relocate::apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const {
  const std::size_t u = s.route(ru).nodes[i];
  if (ru == rv) {
    if (j == i || j + 1 == i) return;
    std::vector<std::size_t>& t = ta_;  // task k sits at node position k + 1
    s.tasks_of(ru, t);
    t.erase(t.begin() + static_cast<std::ptrdiff_t>(i - 1));
    const std::size_t at = j < i ? j : j - 1;  // insert after the node that was at position j
    t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), u);
    s.set_route(ru, t);
    return;
  }
  std::vector<std::size_t>&ta = ta_, &tb = tb_;
  s.tasks_of(ru, ta);
  s.tasks_of(rv, tb);
  ta.erase(ta.begin() + static_cast<std::ptrdiff_t>(i - 1));
  tb.insert(tb.begin() + static_cast<std::ptrdiff_t>(j), u);
  s.set_route(ru, ta);
  s.set_route(rv, tb);
}

}  // namespace rescueplan::heuristics::memetic
