#include "heuristics/memetic/relocate.h"

namespace rescueplan::heuristics::memetic {

double Relocate::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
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
