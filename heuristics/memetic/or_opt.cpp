#include "heuristics/memetic/or_opt.h"

#include <algorithm>
#include <array>
#include <span>

namespace rescueplan::heuristics::memetic {

bool OrOpt::valid(const SearchSolution& s, std::size_t ru, std::size_t i, std::size_t length, std::size_t rv,
                  std::size_t j) {
  if (length == 0 || i < 1 || i + length - 1 > s.route(ru).size()) return false;
  if (j > s.route(rv).size()) return false;
  return ru != rv || j + 1 < i || j > i + length - 1;
}

double OrOpt::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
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

void OrOpt::apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t length, std::size_t rv,
                  std::size_t j, bool reversed) const {
  if (!valid(s, ru, i, length, rv, j)) return;
  std::vector<std::size_t>& ta = ta_;
  s.tasks_of(ru, ta);
  const auto from = ta.begin() + static_cast<std::ptrdiff_t>(i - 1);
  std::array<std::size_t, 3> kept{};  // the segment; lengths 2 and 3 are tried, and no more fits
  std::vector<std::size_t> longer;
  std::span<std::size_t> segment;
  if (length <= kept.size()) {
    std::copy(from, from + static_cast<std::ptrdiff_t>(length), kept.begin());
    segment = std::span(kept).first(length);
  } else {
    longer.assign(from, from + static_cast<std::ptrdiff_t>(length));
    segment = longer;
  }
  if (reversed) std::reverse(segment.begin(), segment.end());
  ta.erase(from, from + static_cast<std::ptrdiff_t>(length));
  if (ru == rv) {
    const std::size_t at = j < i ? j : j - length;  // after the node that was at position j
    ta.insert(ta.begin() + static_cast<std::ptrdiff_t>(at), segment.begin(), segment.end());
    s.set_route(ru, ta);
    return;
  }
  std::vector<std::size_t>& tb = tb_;
  s.tasks_of(rv, tb);
  tb.insert(tb.begin() + static_cast<std::ptrdiff_t>(j), segment.begin(), segment.end());
  s.set_route(ru, ta);
  s.set_route(rv, tb);
}

}  // namespace rescueplan::heuristics::memetic
