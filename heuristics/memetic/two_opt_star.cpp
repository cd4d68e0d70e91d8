#include "heuristics/memetic/two_opt_star.h"

namespace rescueplan::heuristics::memetic {

void TwoOptStar::apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const {
  if (ru == rv) return;
  // The new routes from the old nodes (tasks at positions 1..size), into kept buffers.
  const auto& a = s.route(ru).nodes;
  const auto& b = s.route(rv).nodes;
  std::vector<std::size_t>&na = ta_, &nb = tb_;
  na.assign(a.begin() + 1, a.begin() + 1 + static_cast<std::ptrdiff_t>(i));
  na.insert(na.end(), b.begin() + 1 + static_cast<std::ptrdiff_t>(j), b.end() - 1);
  nb.assign(b.begin() + 1, b.begin() + 1 + static_cast<std::ptrdiff_t>(j));
  nb.insert(nb.end(), a.begin() + 1 + static_cast<std::ptrdiff_t>(i), a.end() - 1);
  s.set_route(ru, na);
  s.set_route(rv, nb);
}

void TwoOptStar::apply_reversed(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const {
  if (ru == rv) return;
  const auto& a = s.route(ru).nodes;
  const auto& b = s.route(rv).nodes;
  std::vector<std::size_t>&na = ta_, &nb = tb_;
  na.assign(a.begin() + 1, a.begin() + 1 + static_cast<std::ptrdiff_t>(i));
  for (std::size_t k = j; k >= 1; --k) na.push_back(b[k]);
  nb.clear();
  for (std::size_t k = a.size() - 2; k > i; --k) nb.push_back(a[k]);
  nb.insert(nb.end(), b.begin() + 1 + static_cast<std::ptrdiff_t>(j), b.end() - 1);
  s.set_route(ru, na);
  s.set_route(rv, nb);
}

}  // namespace rescueplan::heuristics::memetic
