#include "heuristics/memetic/split.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/tolerance.h"
#include "heuristics/memetic/mission_route.h"

namespace rescueplan::heuristics::memetic {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct Arc {
  std::size_t from = 0, to = 0, type = 0;  // tour positions [from, to)
  double length = 0.0, duration = 0.0, penalty = 0.0, latency = 0.0;
  bool hard = true;  // payload and range respected
};

// Mixed-radix states over types: digit k in 0..cap_k.
struct StateSpace {
  std::vector<std::size_t> cap, stride;
  std::size_t size = 1;
  std::size_t digit(std::size_t s, std::size_t k) const { return (s / stride[k]) % (cap[k] + 1); }
};

struct Label {
  double first = inf, second = inf;
  std::size_t arc = 0, prev = 0;
};

bool lex_less(double a1, double a2, double b1, double b2) {
  return a1 < b1 || (a1 == b1 && a2 < b2);
}

// Bottleneck DP: least max(value(arc)) over complete splits using `allowed` arcs.
template <class Value, class Allowed>
double bottleneck(const std::vector<Arc>& arcs, const StateSpace& st, std::size_t n, Value value, Allowed allowed) {
  std::vector<double> best((n + 1) * st.size, inf);
  best[0] = -inf;
  for (const Arc& a : arcs) {  // arcs are sorted by `from`
    if (!allowed(a)) continue;
    const double v = value(a);
    for (std::size_t s = 0; s < st.size; ++s) {
      const double b = best[a.from * st.size + s];
      if (b == inf || st.digit(s, a.type) == st.cap[a.type]) continue;
      const std::size_t to = a.to * st.size + s + st.stride[a.type];
      best[to] = std::min(best[to], std::max(b, v));
    }
  }
  return *std::min_element(best.begin() + static_cast<std::ptrdiff_t>(n * st.size), best.end());
}

// Additive DP, lexicographic on (sum of first(arc), max of second(arc)); returns the arcs of the best split.
template <class First, class Second, class Allowed>
std::optional<std::vector<const Arc*>> additive(const std::vector<Arc>& arcs, const StateSpace& st, std::size_t n,
                                                First first, Second second, Allowed allowed) {
  std::vector<Label> label((n + 1) * st.size);
  label[0].first = 0.0;
  label[0].second = 0.0;
  for (std::size_t ai = 0; ai < arcs.size(); ++ai) {
    const Arc& a = arcs[ai];
    if (!allowed(a)) continue;
    const double f = first(a), g = second(a);
    for (std::size_t s = 0; s < st.size; ++s) {
      const Label& l = label[a.from * st.size + s];
      if (l.first == inf || st.digit(s, a.type) == st.cap[a.type]) continue;
      const std::size_t s2 = s + st.stride[a.type];
      Label& t = label[a.to * st.size + s2];
      const double nf = l.first + f, ng = std::max(l.second, g);
      if (lex_less(nf, ng, t.first, t.second)) t = {nf, ng, ai, s};
    }
  }
  std::size_t best = n * st.size;
  for (std::size_t s = 0; s < st.size; ++s) {
    const Label& l = label[n * st.size + s];
    if (lex_less(l.first, l.second, label[best].first, label[best].second)) best = n * st.size + s;
  }
  if (label[best].first == inf) return std::nullopt;
  std::vector<const Arc*> out;
  for (std::size_t at = best; at != 0;) {
    const Label& l = label[at];
    out.push_back(&arcs[l.arc]);
    at = arcs[l.arc].from * st.size + l.prev;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

// The paper model: every segment [i, j) for every type, by its length, load and service time.
void paper_arcs(const SearchData& data, const CostEvaluator& ce, std::span<const std::size_t> tour,
                const std::vector<std::size_t>& cap, std::vector<Arc>& arcs) {
  const std::size_t n = tour.size();
  const std::size_t types = data.num_types();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < types; ++k) {
      if (cap[k] == 0) continue;
      const VehicleProfile& p = data.type_profile(k);
      const DistanceMatrix& m = *p.matrix;
      RouteStats s;
      double inner = 0.0;
      for (std::size_t j = i; j < n; ++j) {
        if (j > i) inner += m(tour[j - 1], tour[j]);
        s.load_kg += data.demand(tour[j]);
        s.service_s += data.service(tour[j]);
        if (s.load_kg > 2.0 * p.payload_kg && j > i) break;
        s.length_m = m(0, tour[i]) + inner + m(tour[j], 0);
        if (!std::isfinite(s.length_m)) continue;
        Arc a;
        a.from = i;
        a.to = j + 1;
        a.type = k;
        a.length = s.length_m;
        a.duration = CostEvaluator::duration(s, p);
        a.penalty = ce.route_penalty(s, p);
        a.hard = within_limit(s.load_kg, p.payload_kg) && within_limit(s.length_m, p.range_m);
        arcs.push_back(a);
      }
    }
  }
}

// Under the mission model: every segment [i, j) for every type, scored by its best cut into sorties
// (mission_route.h); "hard" when a cut keeps every limit and deadline. A segment may carry up to twice what
// the type's sorties can (payload x sorties), as the paper model's segments may carry twice the payload.
void mission_arcs(const SearchData& data, const CostEvaluator& ce, std::span<const std::size_t> tour,
                  const std::vector<std::size_t>& cap, std::vector<Arc>& arcs) {
  const Instance& instance = data.instance();
  const std::size_t n = tour.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < data.num_types(); ++k) {
      if (cap[k] == 0) continue;
      const VehicleProfile& p = data.type_profile(k);
      const VehicleType& type = instance.vehicle_types()[k];
      double load = 0.0;
      for (std::size_t j = i; j < n; ++j) {
        load += data.demand(tour[j]);
        if (load > 2.0 * p.payload_kg * type.sorties && j > i) break;
        const MissionRouteScore& r = data.mission_score(k, tour.subspan(i, j - i + 1));
        if (!std::isfinite(r.time_excess_m) || !std::isfinite(r.distance_m)) continue;
        Arc a;
        a.from = i;
        a.to = j + 1;
        a.type = k;
        a.length = r.distance_m;
        a.duration = r.duration_s;
        a.latency = r.weighted_latency_s;
        a.penalty = ce.penalty(r.load_excess_kg, r.time_excess_m);
        a.hard = r.feasible;
        arcs.push_back(a);
      }
    }
  }
}


// The split for fleets whose mixed-radix state space is too large (hundreds of vehicles of several types):
// a DP over tour positions only, O(arcs) per pass, where each route of type k costs a price p_k on top of
// its own value and the counts are not in the state. Prices start at `initial` and grow on the types a
// pass uses beyond their count (a Lagrangian search on the count constraints), for at most `rounds` passes;
// the cheapest pass within the counts wins. Not exact (the prices may not close the duality gap), but it
// keeps every count and stays linear in the tour length.
template <class First, class Second, class Allowed>
std::optional<std::vector<const Arc*>> priced(const std::vector<Arc>& arcs, const std::vector<std::size_t>& cap,
                                              std::size_t n, First first, Second second, Allowed allowed,
                                              std::vector<double> price, double step, int rounds) {
  const std::size_t types = cap.size();
  std::vector<Label> label(n + 1);
  std::optional<std::vector<const Arc*>> best;
  double best_first = inf, best_second = inf;
  for (int round = 0; round < rounds; ++round) {
    std::fill(label.begin(), label.end(), Label{});
    label[0].first = label[0].second = 0.0;
    for (std::size_t ai = 0; ai < arcs.size(); ++ai) {
      const Arc& a = arcs[ai];
      const Label& l = label[a.from];
      if (l.first == inf || cap[a.type] == 0 || !allowed(a)) continue;
      Label& t = label[a.to];
      const double nf = l.first + first(a) + price[a.type], ng = std::max(l.second, second(a));
      if (lex_less(nf, ng, t.first, t.second)) t = {nf, ng, ai, 0};
    }
    if (label[n].first == inf) return best;  // no split at all: higher prices will not make one
    std::vector<const Arc*> path;
    std::vector<std::size_t> used(types, 0);
    double value = 0.0, worst = 0.0;
    for (std::size_t at = n; at != 0;) {
      const Arc& a = arcs[label[at].arc];
      path.push_back(&a);
      ++used[a.type];
      value += first(a);
      worst = std::max(worst, second(a));
      at = a.from;
    }
    bool within = true;
    for (std::size_t k = 0; k < types; ++k)
      if (used[k] > cap[k]) {
        within = false;
        price[k] = price[k] > 0.0 ? 2.0 * price[k] : step > 0.0 ? step : std::max(value / static_cast<double>(path.size()), 1.0);
      }
    if (within) {
      if (lex_less(value, worst, best_first, best_second)) {
        std::reverse(path.begin(), path.end());
        best = std::move(path);
        best_first = value;
        best_second = worst;
      }
      return best;  // prices only grow: a later pass cannot be cheaper in the objective
    }
  }
  return best;
}

// A split within the counts using allowed arcs, by the counting prices of priced_bottleneck.
template <class Allowed>
std::optional<std::vector<const Arc*>> priced_bottleneck_split(const std::vector<Arc>& arcs, const std::vector<std::size_t>& cap,
                                                               std::size_t n, Allowed allowed, int rounds) {
  std::vector<double> price(cap.size(), 0.0);
  for (std::size_t k = 0; k < cap.size(); ++k) price[k] = cap[k] > 0 ? 1.0 / static_cast<double>(cap[k]) : inf;
  const auto none = [](const Arc&) { return 0.0; };
  return priced(arcs, cap, n, none, none, allowed, price, 1.0, rounds);
}

// Least threshold T (one of the allowed arcs' `value`s) for which `priced` finds a split within the counts
// using only allowed arcs with value <= T (bisection; feasibility is monotone in T for the exact question,
// and the priced test is used as if it were). +infinity when none is found.
template <class Value, class Allowed>
double priced_bottleneck(const std::vector<Arc>& arcs, const std::vector<std::size_t>& cap, std::size_t n, Value value,
                         Allowed allowed, int rounds) {
  std::vector<double> thresholds;
  for (const Arc& a : arcs)
    if (cap[a.type] > 0 && allowed(a)) thresholds.push_back(value(a));
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  const auto feasible = [&](double t) {
    return priced_bottleneck_split(arcs, cap, n, [&](const Arc& a) { return allowed(a) && value(a) <= t; }, rounds)
        .has_value();
  };
  std::size_t lo = 0, hi = thresholds.size();  // the answer's index is in [lo, hi); hi: none
  if (thresholds.empty() || !feasible(thresholds.back())) return inf;
  hi = thresholds.size() - 1;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (feasible(thresholds[mid])) hi = mid;
    else lo = mid + 1;
  }
  return thresholds[lo];
}

}  // namespace

std::optional<std::vector<std::vector<std::size_t>>> split_giant_tour(const SearchData& data, const CostEvaluator& ce,
                                                                      std::span<const std::size_t> tour,
                                                                      std::size_t exact_state_limit,
                                                                      std::span<const std::size_t> route_caps) {
  const std::size_t n = tour.size();
  const std::size_t types = data.num_types();
  StateSpace st;
  st.cap.resize(types);
  st.stride.resize(types);
  for (std::size_t k = 0; k < types; ++k) {
    st.cap[k] = std::min<std::size_t>(static_cast<std::size_t>(data.type_count(k)), n);
    if (k < route_caps.size()) st.cap[k] = std::min(st.cap[k], route_caps[k]);
    st.stride[k] = st.size;
    st.size *= st.cap[k] + 1;
  }
  const bool soft = ce.objective() == Objective::distance;

  std::vector<Arc> arcs;
  if (data.mission()) mission_arcs(data, ce, tour, st.cap, arcs);
  else paper_arcs(data, ce, tour, st.cap, arcs);
  std::stable_sort(arcs.begin(), arcs.end(), [](const Arc& a, const Arc& b) { return a.from < b.from; });

  // The exact DP while its labels stay few; else the priced split over positions (linear in n).
  double labels = static_cast<double>(n + 1);
  for (std::size_t c : st.cap) labels *= static_cast<double>(c + 1);
  const bool exact = labels <= static_cast<double>(exact_state_limit);
  constexpr int rounds = 24;
  const std::vector<double> no_prices(types, 0.0);
  // First the DP over positions without counts: when its split keeps them it is optimal for the counts
  // too (a relaxation whose optimum is feasible), at O(arcs) instead of O(arcs x states). HGS-CVRP's fleets
  // rarely bind, so this is the usual case on the X set.
  const auto sum_dp = [&](auto first, auto second, auto allowed) {
    auto unlimited = priced(arcs, st.cap, n, first, second, allowed, no_prices, 0.0, 1);
    if (unlimited) return unlimited;
    return exact ? additive(arcs, st, n, first, second, allowed)
                 : priced(arcs, st.cap, n, first, second, allowed, no_prices, 0.0, rounds);
  };
  const auto max_dp = [&](auto value, auto allowed) {
    return exact ? bottleneck(arcs, st, n, value, allowed) : priced_bottleneck(arcs, st.cap, n, value, allowed, rounds);
  };

  std::optional<std::vector<const Arc*>> chosen;
  if (n == 0) chosen.emplace();
  else if (data.mission() && ce.objective() == Objective::latency) {
    chosen = sum_dp([](const Arc& a) { return a.latency + a.penalty; }, [](const Arc& a) { return a.duration; },
                    [](const Arc&) { return true; });
  } else if (soft) {
    chosen = sum_dp([](const Arc& a) { return a.length + a.penalty; }, [](const Arc& a) { return a.duration; },
                    [](const Arc&) { return true; });
  } else {
    const auto all = [](const Arc&) { return true; };
    const auto hard = [](const Arc& a) { return a.hard; };
    const auto duration = [](const Arc& a) { return a.duration; };
    const auto soft_duration = [](const Arc& a) { return a.duration + a.penalty; };
    const auto none = [](const Arc&) { return 0.0; };
    const double t_hard = max_dp(duration, hard);
    if (t_hard < inf) {
      const auto within = [t_hard](const Arc& a) { return a.hard && a.duration <= t_hard; };
      chosen = sum_dp([](const Arc& a) { return a.length; }, none, within);
      // The priced stage 2 may miss the counts that stage 1's prices met: then stage 1's split.
      if (!chosen) chosen = priced_bottleneck_split(arcs, st.cap, n, within, rounds);
    } else {
      const double t_soft = max_dp(soft_duration, all);
      if (t_soft < inf) {
        const auto within = [t_soft](const Arc& a) { return a.duration + a.penalty <= t_soft; };
        chosen = sum_dp([](const Arc& a) { return a.length + a.penalty; }, none, within);
        if (!chosen) chosen = priced_bottleneck_split(arcs, st.cap, n, within, rounds);
      }
    }
  }
  if (!chosen) return std::nullopt;
  std::vector<std::vector<std::size_t>> routes(data.num_vehicles());
  std::vector<std::size_t> used(types, 0);
  for (const Arc* a : *chosen) {
    const std::size_t v = data.vehicles_of_type(a->type)[used[a->type]++];
    routes[v].assign(tour.begin() + static_cast<std::ptrdiff_t>(a->from), tour.begin() + static_cast<std::ptrdiff_t>(a->to));
  }
  return routes;
}

}  // namespace rescueplan::heuristics::memetic
