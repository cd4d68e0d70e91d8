#include "heuristics/memetic/two_opt.h"

#include <algorithm>

namespace rescueplan::heuristics::memetic {

double TwoOpt::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t r, std::size_t i,
                        std::size_t j, double limit) const {
  if (j <= i) return 0.0;
  const SearchRoute& a = s.route(r);
  const auto& n = a.nodes;
  const DistanceMatrix& m = a.matrix();
  RouteStats sa = a.stats();
  sa.length_m += m(n[i - 1], n[j]) + a.segment_length(i, j, m, true) + m(n[i], n[j + 1]) - m(n[i - 1], n[i]) -
                 a.segment_length(i, j, m, false) - m(n[j], n[j + 1]);
  return s.delta(ce, limit, r, sa);
}

void TwoOpt::apply(SearchSolution& s, std::size_t r, std::size_t i, std::size_t j) const {
  if (j <= i) return;
  std::vector<std::size_t>& t = ta_;
  s.tasks_of(r, t);
  std::reverse(t.begin() + static_cast<std::ptrdiff_t>(i - 1), t.begin() + static_cast<std::ptrdiff_t>(j));
  s.set_route(r, t);
}

}  // namespace rescueplan::heuristics::memetic
