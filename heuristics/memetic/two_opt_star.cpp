#include "heuristics/memetic/two_opt_star.h"

#include <iterator>

namespace rescueplan::heuristics::memetic {

void TwoOptStar::make(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j, bool reversed) const {
  if (ru == rv) return;
  // The new routes from the old nodes (tasks at positions 1..size), into kept buffers.
  const auto& a = s.route(ru).nodes;
  const auto& b = s.route(rv).nodes;
  const auto a_tail = a.begin() + 1 + static_cast<std::ptrdiff_t>(i);
  const auto b_tail = b.begin() + 1 + static_cast<std::ptrdiff_t>(j);
  std::vector<std::size_t>&na = ta_, &nb = tb_;
  na.assign(a.begin() + 1, a_tail);
  if (reversed) {  // ru: a's head, then b's head backwards; rv: a's tail backwards, then b's tail
    na.insert(na.end(), std::make_reverse_iterator(b_tail), std::make_reverse_iterator(b.begin() + 1));
    nb.assign(std::make_reverse_iterator(a.end() - 1), std::make_reverse_iterator(a_tail));
    nb.insert(nb.end(), b_tail, b.end() - 1);
  } else {  // the tails exchanged
    na.insert(na.end(), b_tail, b.end() - 1);
    nb.assign(b.begin() + 1, b_tail);
    nb.insert(nb.end(), a_tail, a.end() - 1);
  }
  s.set_route(ru, na);
  s.set_route(rv, nb);
}

}  // namespace rescueplan::heuristics::memetic
