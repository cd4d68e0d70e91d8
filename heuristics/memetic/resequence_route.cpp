#include "heuristics/memetic/resequence_route.h"

#include "formulation/exact/held_karp.h"
#include "formulation/route_cost.h"

namespace rescueplan::heuristics::memetic {

std::vector<std::size_t> ResequenceRoute::held_karp_order(const DistanceMatrix& m, std::span<const std::size_t> nodes) {
  std::vector<std::size_t> tasks(nodes.size());  // exact::held_karp speaks 0-based task indices
  for (std::size_t k = 0; k < nodes.size(); ++k) tasks[k] = nodes[k] - 1;
  const exact::Tour tour = exact::held_karp(m, tasks);
  if (tour.order.size() != nodes.size()) return {nodes.begin(), nodes.end()};  // no finite tour: keep the order
  std::vector<std::size_t> order;
  for (std::size_t t : tour.order) order.push_back(t + 1);
  return order;
}

std::vector<std::size_t> ResequenceRoute::optimal_order(const SearchSolution& s, std::size_t r) {
  const SearchRoute& route = s.route(r);
  return held_karp_order(route.matrix(), std::span<const std::size_t>(route.nodes.data() + 1, route.size()));
}

namespace {
double tour_length(const DistanceMatrix& m, const std::vector<std::size_t>& nodes) {
  if (nodes.empty()) return 0.0;
  double total = m(0, nodes.front()) + m(nodes.back(), 0);
  for (std::size_t i = 1; i < nodes.size(); ++i) total += m(nodes[i - 1], nodes[i]);
  return total;
}
}  // namespace

double ResequenceRoute::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t r) const {
  RouteStats st = s.route(r).stats();
  const double length = tour_length(s.route(r).matrix(), optimal_order(s, r));
  if (!(length < st.length_m)) return 0.0;
  st.length_m = length;
  return s.delta(ce, r, st);
}

void ResequenceRoute::apply(SearchSolution& s, std::size_t r) const {
  const std::vector<std::size_t> order = optimal_order(s, r);
  if (tour_length(s.route(r).matrix(), order) < s.route(r).stats().length_m) s.set_route(r, order);
}

}  // namespace rescueplan::heuristics::memetic
