#include "heuristics/memetic/swap_star.h"

#include <cmath>

namespace rescueplan::heuristics::memetic {

namespace {

// Length change of removing the task at position i of r (its edges from SearchRoute::edge, the matrix's
// numbers).
double removal(const SearchRoute& r, std::size_t i) {
  const auto& n = r.nodes;
  const DistanceMatrix& m = r.matrix();
  return m(n[i - 1], n[i + 1]) - r.edge[i - 1] - r.edge[i];
}

// A position to put a task after, and the change of length.
struct Cheapest {
  double cost = std::numeric_limits<double>::infinity();
  std::size_t after = no_position;
};

}  // namespace

void SwapStar::ThreeBest::add(double c, std::size_t position) {
  if (!(c < cost[2])) return;  // also drops NaN (an unreachable leg)
  std::size_t k = 2;
  for (; k > 0 && c < cost[k - 1]; --k) {
    cost[k] = cost[k - 1];
    after[k] = after[k - 1];
  }
  cost[k] = c;
  after[k] = position;
}

SwapStar::RouteCache& SwapStar::cache(const SearchSolution& s, std::size_t r, std::int64_t version) {
  RouteCache& c = routes_[r];
  if (c.version != version) {
    c.version = version;
    c.insertions.clear();
    const auto& n = s.route(r).nodes;
    c.sector = CircleSector(n.size() > 2 ? s.data().angle(n[1]) : 0);
    for (std::size_t k = 2; k + 1 < n.size(); ++k) c.sector.extend(s.data().angle(n[k]));
  }
  return c;
}

const SwapStar::ThreeBest& SwapStar::insertions(const SearchSolution& s, RouteCache& c, std::size_t r,
                                                std::size_t node) {
  auto [it, added] = c.insertions.try_emplace(node);
  if (added) {
    // Putting `node` after position p costs m(n[p], node) + m(node, n[p + 1]) - edge[p]. On a symmetric
    // matrix the first term is m(node, n[p]), so both come from node's row and each position reads one new
    // number of it; the sums are the same bit for bit.
    const SearchRoute& route = s.route(r);
    const auto& n = route.nodes;
    const DistanceMatrix& m = route.matrix();
    if (route.profile->symmetric) {
      const double* row = m.values().data() + node * m.size();
      double to_here = row[n[0]];
      for (std::size_t p = 0; p + 1 < n.size(); ++p) {
        const double to_next = row[n[p + 1]];
        it->second.add(to_here + to_next - route.edge[p], p);
        to_here = to_next;
      }
    } else {
      for (std::size_t p = 0; p + 1 < n.size(); ++p) it->second.add(m(n[p], node) + m(node, n[p + 1]) - route.edge[p], p);
    }
  }
  return it->second;
}

bool SwapStar::sectors_overlap(const SearchSolution& s, std::size_t ra, std::int64_t version_a, std::size_t rb,
                               std::int64_t version_b) {
  if (routes_.size() < s.num_routes()) routes_.resize(s.num_routes());
  const CircleSector a = cache(s, ra, version_a).sector;
  return overlap(a, cache(s, rb, version_b).sector);
}

namespace {

// The cheapest position for x in r once the task at position j leaves (j = 0: none leaves), from x's three
// cheapest insertions into r as it stands: j spoils only the two positions beside it, and j's own place
// (between its neighbours) is priced apart.
template <class Best>
Cheapest cheapest_without(const SearchRoute& r, const Best& best, std::size_t x, std::size_t j) {
  Cheapest out;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t p = best.after[k];
    if (p == no_position) break;
    if (j != 0 && (p == j - 1 || p == j)) continue;
    out = {best.cost[k], p};
    break;
  }
  if (j != 0) {
    const auto& n = r.nodes;
    const DistanceMatrix& m = r.matrix();
    const double c = m(n[j - 1], x) + m(x, n[j + 1]) - m(n[j - 1], n[j + 1]);
    if (out.after == no_position || c < out.cost) out = {c, j - 1};
  }
  return out;
}

}  // namespace

SwapStarMove SwapStar::best(const SearchSolution& s, const CostEvaluator& ce, std::size_t ra, std::int64_t version_a,
                            std::size_t rb, std::int64_t version_b) {
  if (routes_.size() < s.num_routes()) routes_.resize(s.num_routes());  // before references into it are held
  RouteCache& ca = cache(s, ra, version_a);
  RouteCache& cb = cache(s, rb, version_b);
  const SearchRoute& a = s.route(ra);
  const SearchRoute& b = s.route(rb);
  const SearchData& d = s.data();
  const std::size_t na = a.size(), nb = b.size();
  // A task's insertions are looked up (and computed, when its route changed) only for a pair the filter
  // below lets through: at 1,000 customers computing them for every task of both routes was a sixth of the
  // search's time.
  of_a_.assign(na + 1, nullptr);
  of_b_.assign(nb + 1, nullptr);
  auto into_b_of = [&](std::size_t i) -> const ThreeBest& {
    if (!of_a_[i]) of_a_[i] = &insertions(s, cb, rb, a.nodes[i]);
    return *of_a_[i];
  };
  auto into_a_of = [&](std::size_t j) -> const ThreeBest& {
    if (!of_b_[j]) of_b_[j] = &insertions(s, ca, ra, b.nodes[j]);
    return *of_b_[j];
  };

  SwapStarMove out;
  out.route_a = ra;
  out.route_b = rb;
  const RouteStats sa0 = a.stats(), sb0 = b.stats();
  const SearchSolution::PairDelta delta_of(s, ce, ra, rb);  // s.delta(ce, limit, ra, ., rb, .), bit for bit
  // Task x leaves `from` (its length changes by `removed`) and enters `to` at `inserted` more length.
  auto shift = [&](std::size_t x, double removed, double inserted, RouteStats& from, RouteStats& to) {
    from.length_m += removed;
    from.load_kg -= d.demand(x);
    from.service_s -= d.service(x);
    to.length_m += inserted;
    to.load_kg += d.demand(x);
    to.service_s += d.service(x);
  };
  // Called only once rem_a_ and rem_b_ (below) hold every task's removal change.
  auto consider = [&](std::size_t i, std::size_t j, const Cheapest& into_b, const Cheapest& into_a) {
    RouteStats sa = sa0, sb = sb0;
    if (i != 0) shift(a.nodes[i], rem_a_[i], into_b.cost, sa, sb);
    if (j != 0) shift(b.nodes[j], rem_b_[j], into_a.cost, sb, sa);
    // With the best so far as the limit: a pair that cannot beat it may be settled by a bound (which is then
    // not below it either, so it is not taken; SearchSolution::delta).
    const double delta = delta_of(out.delta, sa, sb);
    // Fixed order and strict comparison: the first of equal moves wins, on any machine.
    if (delta < out.delta) {
      out.delta = delta;
      out.i = i;
      out.j = j;
      out.into_b_after = i != 0 ? into_b.after : no_position;
      out.into_a_after = j != 0 ? into_a.after : no_position;
    }
  };
  // HGS-CVRP's filter: with the triangle inequality no insertion shortens a route, and the cost grows with
  // the routes' lengths, so the change with the removals alone bounds a pair's change from below; a pair
  // whose bound gains no more than the best pair so far is not priced further. Where the inequality fails
  // (rounded distances) it may skip a pair that would gain; it never lets a move through.
  rem_a_.assign(na + 1, 0.0);
  rem_b_.assign(nb + 1, 0.0);
  for (std::size_t i = 1; i <= na; ++i) rem_a_[i] = removal(a, i);
  for (std::size_t j = 1; j <= nb; ++j) rem_b_[j] = removal(b, j);
  // `limit`: only whether the bound is below it matters (SearchSolution::delta with a limit).
  auto bound = [&](std::size_t i, std::size_t j, double limit) {
    const std::size_t u = a.nodes[i], v = b.nodes[j];
    const double dl = d.demand(v) - d.demand(u), ds = d.service(v) - d.service(u);
    const RouteStats sa{sa0.length_m + rem_a_[i], sa0.load_kg + dl, sa0.service_s + ds};
    const RouteStats sb{sb0.length_m + rem_b_[j], sb0.load_kg - dl, sb0.service_s - ds};
    return delta_of(limit, sa, sb);
  };
  // The same bound for a task that moves alone (i = 0 or j = 0: none leaves that route).
  auto one_sided_bound = [&](std::size_t i, std::size_t j, double limit) {
    const std::size_t x = i != 0 ? a.nodes[i] : b.nodes[j];
    const double dl = i != 0 ? -d.demand(x) : d.demand(x), ds = i != 0 ? -d.service(x) : d.service(x);
    const RouteStats sa{sa0.length_m + (i != 0 ? rem_a_[i] : 0.0), sa0.load_kg + dl, sa0.service_s + ds};
    const RouteStats sb{sb0.length_m + (j != 0 ? rem_b_[j] : 0.0), sb0.load_kg - dl, sb0.service_s - ds};
    return delta_of(limit, sa, sb);
  };
  for (std::size_t i = 1; i <= na; ++i) {
    for (std::size_t j = 1; j <= nb; ++j) {
      const double limit = std::min(out.delta, 0.0);
      if (!(bound(i, j, limit) < limit)) continue;
      const Cheapest into_b = cheapest_without(b, into_b_of(i), a.nodes[i], j);
      const Cheapest into_a = cheapest_without(a, into_a_of(j), b.nodes[j], i);
      if (into_b.after == no_position || into_a.after == no_position) continue;
      consider(i, j, into_b, into_a);
    }
  }
  for (std::size_t i = 1; i <= na; ++i) {
    const double limit = std::min(out.delta, 0.0);
    if (!(one_sided_bound(i, 0, limit) < limit)) continue;
    const ThreeBest& best = into_b_of(i);
    if (best.after[0] != no_position) consider(i, 0, {best.cost[0], best.after[0]}, {});
  }
  for (std::size_t j = 1; j <= nb; ++j) {
    const double limit = std::min(out.delta, 0.0);
    if (!(one_sided_bound(0, j, limit) < limit)) continue;
    const ThreeBest& best = into_a_of(j);
    if (best.after[0] != no_position) consider(0, j, {}, {best.cost[0], best.after[0]});
  }
  if (!std::isfinite(out.delta)) return SwapStarMove{};
  return out;
}

std::vector<std::size_t> SwapStar::tasks_after(const SearchSolution& s, const SwapStarMove& m, bool route_a) {
  const SearchRoute& r = s.route(route_a ? m.route_a : m.route_b);
  const std::size_t leaving = route_a ? m.i : m.j;
  const std::size_t after = route_a ? m.into_a_after : m.into_b_after;
  const std::size_t entering = after == no_position ? 0 : route_a ? s.route(m.route_b).nodes[m.j] : s.route(m.route_a).nodes[m.i];
  std::vector<std::size_t> tasks;
  tasks.reserve(r.size() + 1);
  for (std::size_t k = 0; k <= r.size(); ++k) {
    if (k >= 1 && k != leaving) tasks.push_back(r.nodes[k]);
    if (k == after) tasks.push_back(entering);
  }
  return tasks;
}

double SwapStar::exact_delta(const SearchSolution& s, const CostEvaluator& ce, const SwapStarMove& m) {
  if (!m.found()) return std::numeric_limits<double>::infinity();
  auto stats_of = [&](std::size_t r, const std::vector<std::size_t>& tasks) {
    const DistanceMatrix& mat = s.route(r).matrix();
    RouteStats st;
    std::size_t prev = 0;
    for (std::size_t x : tasks) {  // in set_route's order, so the sums round alike
      st.length_m += mat(prev, x);
      st.load_kg += s.data().demand(x);
      st.service_s += s.data().service(x);
      prev = x;
    }
    st.length_m += mat(prev, 0);
    return st;
  };
  return s.delta(ce, m.route_a, stats_of(m.route_a, tasks_after(s, m, true)), m.route_b,
                 stats_of(m.route_b, tasks_after(s, m, false)));
}

void SwapStar::apply(SearchSolution& s, const SwapStarMove& m) {
  const std::vector<std::size_t> ta = tasks_after(s, m, true), tb = tasks_after(s, m, false);
  s.set_route(m.route_a, ta);
  s.set_route(m.route_b, tb);
}

}  // namespace rescueplan::heuristics::memetic
