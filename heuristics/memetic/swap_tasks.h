#pragma once
// Swap: the tasks at position i of route ru and position j of route rv exchange places (within a route or
// between two).

#include <algorithm>

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class SwapTasks {
 public:
  // Change of cost; when it is not below `limit`, any value not below it may be returned instead.
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t rv,
                  std::size_t j, double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const;

 private:
  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

// Inline: the local search evaluates millions of moves, almost all rejected, and a call with this many
// arguments cost about as much as the evaluation's own arithmetic.

inline double SwapTasks::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                           std::size_t rv, std::size_t j, double limit) const {
  if (ru == rv) {
    if (i == j) return 0.0;
    const SearchRoute& a = s.route(ru);
    const auto& n = a.nodes;
    const DistanceMatrix& m = a.matrix();
    const auto& e = a.edge;  // the route's own edges (SearchRoute::edge), the same numbers as from m
    const std::size_t p = std::min(i, j), q = std::max(i, j);
    const std::size_t x = n[p], y = n[q];
    RouteStats sa = a.stats();
    if (q == p + 1) {
      sa.length_m += m(n[p - 1], y) + m(y, x) + m(x, n[q + 1]) - e[p - 1] - e[p] - e[q];
    } else {
      sa.length_m += m(n[p - 1], y) + m(y, n[p + 1]) + m(n[q - 1], x) + m(x, n[q + 1]) - e[p - 1] - e[p] -
                     e[q - 1] - e[q];
    }
    return s.delta(ce, limit, ru, sa);
  }
  const SearchRoute& a = s.route(ru);
  const SearchRoute& b = s.route(rv);
  const auto& na = a.nodes;
  const auto& nb = b.nodes;
  const DistanceMatrix& ma = a.matrix();
  const DistanceMatrix& mb = b.matrix();
  const std::size_t x = na[i], y = nb[j];
  RouteStats sa = a.stats(), sb = b.stats();
  sa.length_m += ma(na[i - 1], y) + ma(y, na[i + 1]) - a.edge[i - 1] - a.edge[i];
  sb.length_m += mb(nb[j - 1], x) + mb(x, nb[j + 1]) - b.edge[j - 1] - b.edge[j];
  // Most moves are settled by their lengths alone, before the loads are summed.
  if (const double bound = s.settling_bound(ce, limit, ru, sa.length_m, rv, sb.length_m); !std::isnan(bound)) return bound;
  const double dl = s.data().demand(y) - s.data().demand(x);
  const double ds = s.data().service(y) - s.data().service(x);
  sa.load_kg += dl;
  sa.service_s += ds;
  sb.load_kg -= dl;
  sb.service_s -= ds;
  return s.delta(ce, ru, sa, rv, sb);  // the bound above did not settle it
}

}  // namespace rescueplan::heuristics::memetic
