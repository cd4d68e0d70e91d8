#pragma once
// Relocate: the task at position i of route ru goes right after position j of route rv (j = 0: first),
// within a route or between two (of the same or another kind).

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class Relocate {
 public:
  // Change of cost; 0 for the identity move (j == i or j == i - 1 in the same route). When the change is not
  // below `limit`, any value not below it may be returned instead (SearchSolution::delta with a limit).
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t rv,
                  std::size_t j, double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const;

 private:
  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

// Inline: the local search evaluates millions of moves, almost all rejected, and a call with this many
// arguments cost about as much as the evaluation's own arithmetic.

inline double Relocate::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                          std::size_t rv, std::size_t j, double limit) const {
  const SearchRoute& a = s.route(ru);
  const auto& n = a.nodes;
  const DistanceMatrix& ma = a.matrix();
  const std::size_t u = n[i];
  const auto& e = a.edge;  // the route's own edges (SearchRoute::edge), read where the matrix would be
  const double removed = ma(n[i - 1], n[i + 1]) - e[i - 1] - e[i];
  RouteStats sa = a.stats();
  if (ru == rv) {
    if (j == i || j + 1 == i) return 0.0;
    sa.length_m += removed + ma(n[j], u) + ma(u, n[j + 1]) - e[j];
    return s.delta(ce, limit, ru, sa);
  }
  const SearchRoute& b = s.route(rv);
  const DistanceMatrix& mb = b.matrix();
  const auto& nb = b.nodes;
  RouteStats sb = b.stats();
  sa.length_m += removed;
  sb.length_m += mb(nb[j], u) + mb(u, nb[j + 1]) - b.edge[j];
  // Most moves are settled by their lengths alone, before the loads are summed.
  if (const double bound = s.settling_bound(ce, limit, ru, sa.length_m, rv, sb.length_m); !std::isnan(bound)) return bound;
  sa.load_kg -= s.data().demand(u);
  sa.service_s -= s.data().service(u);
  sb.load_kg += s.data().demand(u);
  sb.service_s += s.data().service(u);
  return s.delta(ce, ru, sa, rv, sb);  // the bound above did not settle it
}

}  // namespace rescueplan::heuristics::memetic
