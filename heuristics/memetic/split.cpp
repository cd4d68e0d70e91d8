#include "heuristics/memetic/split.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
                const StateSpace& st, std::vector<Arc>& arcs) {
  const std::size_t n = tour.size();
  const std::size_t types = data.num_types();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < types; ++k) {
      if (st.cap[k] == 0) continue;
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
        a.hard = s.load_kg <= p.payload_kg && s.length_m <= p.range_m;
        arcs.push_back(a);
      }
    }
  }
}

// Under the mission model: every segment [i, j) for every type, scored by its best cut into sorties
// (mission_route.h); "hard" when a cut keeps every limit and deadline. A segment may carry up to twice what
// the type's sorties can (payload x sorties), as the paper model's segments may carry twice the payload.
void mission_arcs(const SearchData& data, const CostEvaluator& ce, std::span<const std::size_t> tour,
                  const StateSpace& st, std::vector<Arc>& arcs) {
  const Instance& instance = data.instance();
  const std::size_t n = tour.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < data.num_types(); ++k) {
      if (st.cap[k] == 0) continue;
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

}  // namespace

std::optional<std::vector<std::vector<std::size_t>>> split_giant_tour(const SearchData& data, const CostEvaluator& ce,
                                                                      std::span<const std::size_t> tour) {
  const std::size_t n = tour.size();
  const std::size_t types = data.num_types();
  StateSpace st;
  st.cap.resize(types);
  st.stride.resize(types);
  for (std::size_t k = 0; k < types; ++k) {
    st.cap[k] = std::min<std::size_t>(static_cast<std::size_t>(data.type_count(k)), n);
    st.stride[k] = st.size;
    st.size *= st.cap[k] + 1;
  }
  const bool soft = ce.objective() == Objective::distance;

  std::vector<Arc> arcs;
  if (data.mission()) mission_arcs(data, ce, tour, st, arcs);
  else paper_arcs(data, ce, tour, st, arcs);
  std::stable_sort(arcs.begin(), arcs.end(), [](const Arc& a, const Arc& b) { return a.from < b.from; });

  std::optional<std::vector<const Arc*>> chosen;
  if (n == 0) chosen.emplace();
  else if (data.mission() && ce.objective() == Objective::latency) {
    chosen = additive(
        arcs, st, n, [](const Arc& a) { return a.latency + a.penalty; }, [](const Arc& a) { return a.duration; },
        [](const Arc&) { return true; });
  } else if (soft) {
    chosen = additive(
        arcs, st, n, [](const Arc& a) { return a.length + a.penalty; }, [](const Arc& a) { return a.duration; },
        [](const Arc&) { return true; });
  } else {
    const auto all = [](const Arc&) { return true; };
    const double t_hard = bottleneck(arcs, st, n, [](const Arc& a) { return a.duration; }, [](const Arc& a) { return a.hard; });
    if (t_hard < inf) {
      chosen = additive(
          arcs, st, n, [](const Arc& a) { return a.length; }, [](const Arc&) { return 0.0; },
          [t_hard](const Arc& a) { return a.hard && a.duration <= t_hard; });
    } else {
      const double t_soft = bottleneck(arcs, st, n, [](const Arc& a) { return a.duration + a.penalty; }, all);
      if (t_soft < inf)
        chosen = additive(
            arcs, st, n, [](const Arc& a) { return a.length + a.penalty; }, [](const Arc&) { return 0.0; },
            [t_soft](const Arc& a) { return a.duration + a.penalty <= t_soft; });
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
