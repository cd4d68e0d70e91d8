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

// Inline: the local search evaluates millions of moves, almost all rejected, and a call with this many
// arguments cost about as much as the evaluation's own arithmetic.

inline bool OrOpt::valid(const SearchSolution& s, std::size_t ru, std::size_t i, std::size_t length, std::size_t rv,
                  std::size_t j) {
  if (length == 0 || i < 1 || i + length - 1 > s.route(ru).size()) return false;
  if (j > s.route(rv).size()) return false;
  return ru != rv || j + 1 < i || j > i + length - 1;
}

inline double OrOpt::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                       std::size_t length, std::size_t rv, std::size_t j, bool reversed, double limit) const {
  if (!valid(s, ru, i, length, rv, j)) return 0.0;
  const SearchRoute& a = s.route(ru);
  const auto& n = a.nodes;
  const DistanceMatrix& ma = a.matrix();
  const std::size_t e = i + length - 1;  // last position of the segment
  // The routes' own edges from SearchRoute::edge, the same numbers as from the matrix.
  const double removed = ma(n[i - 1], n[e + 1]) - a.edge[i - 1] - a.edge[e] - a.segment_length(i, e, ma, false);
  const SearchRoute& b = s.route(rv);
  const DistanceMatrix& mb = b.matrix();
  const std::size_t first = reversed ? n[e] : n[i], last = reversed ? n[i] : n[e];
  const double inserted = mb(b.nodes[j], first) + mb(last, b.nodes[j + 1]) - b.edge[j] +
                          a.segment_length(i, e, mb, reversed);
  RouteStats sa = a.stats();
  if (ru == rv) {
    sa.length_m += removed + inserted;
    return s.delta(ce, limit, ru, sa);
  }
  RouteStats sb = b.stats();
  sa.length_m += removed;
  sb.length_m += inserted;
  // Most moves are settled by their lengths alone, before the loads are summed.
  if (const double bound = s.settling_bound(ce, limit, ru, sa.length_m, rv, sb.length_m); !std::isnan(bound)) return bound;
  const double load = a.segment_load(i, e), service = a.segment_service(i, e);
  sa.load_kg -= load;
  sa.service_s -= service;
  sb.load_kg += load;
  sb.service_s += service;
  return s.delta(ce, ru, sa, rv, sb);  // the bound above did not settle it
}

}  // namespace rescueplan::heuristics::memetic
