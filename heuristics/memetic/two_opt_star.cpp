#include "heuristics/memetic/two_opt_star.h"

namespace rescueplan::heuristics::memetic {

double TwoOptStar::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                            std::size_t rv, std::size_t j, double limit) const {
  if (ru == rv) return 0.0;
  const SearchRoute& a = s.route(ru);
  const SearchRoute& b = s.route(rv);
  const std::size_t la = a.nodes.size() - 1, lb = b.nodes.size() - 1;  // index of the closing base
  const DistanceMatrix& ma = a.matrix();
  const DistanceMatrix& mb = b.matrix();
  RouteStats sa, sb;
  sa.length_m = a.fwd[i] + ma(a.nodes[i], b.nodes[j + 1]) + b.segment_length(j + 1, lb, ma, false);
  sb.length_m = b.fwd[j] + mb(b.nodes[j], a.nodes[i + 1]) + a.segment_length(i + 1, la, mb, false);
  // Most moves are settled by their lengths alone, before the loads are summed.
  if (const double bound = s.settling_bound(ce, limit, ru, sa.length_m, rv, sb.length_m); !std::isnan(bound)) return bound;
  sa.load_kg = a.load[i] + b.segment_load(j + 1, lb);
  sb.load_kg = b.load[j] + a.segment_load(i + 1, la);
  sa.service_s = a.service[i] + b.segment_service(j + 1, lb);
  sb.service_s = b.service[j] + a.segment_service(i + 1, la);
  return s.delta(ce, ru, sa, rv, sb);  // the bound above did not settle it
}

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

}  // namespace rescueplan::heuristics::memetic
