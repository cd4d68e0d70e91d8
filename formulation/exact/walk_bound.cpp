#include "formulation/exact/walk_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "formulation/exact/serves_alone.h"

namespace rescueplan::exact::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

// One type's pricing data: the tasks it can serve alone, and a resource that every feasible route of the
// type keeps within `capacity`: load in whole units of `unit` kg (each demand rounded down, the payload
// rounded down: the rounded demands of a route that fits still fit), or, where some demand would round to
// zero units or the units would be too many for the DP, the number of tasks (at most as many as the
// smallest demands that fit the payload together). Every step uses at least one unit, so walks are finite.
struct Pricing {
  const WalkType* type = nullptr;
  std::vector<std::size_t> eligible;  // task indices (matrix index - 1)
  std::vector<std::size_t> use;       // resource per eligible task, >= 1
  std::size_t capacity = 0;
  // A second resource where the range is finite: length in units of range / length_capacity, each arc
  // rounded down (a route within the range has rounded arcs within length_capacity). 0: not used.
  std::size_t length_capacity = 0;
  std::vector<std::size_t> length_units;  // (m + 1) x (m + 1), index 0 the base, a + 1 eligible task a
};

constexpr std::size_t kMaxLengthUnits = 100;
constexpr double kLengthLabelBudget = 5e5;  // (load layers) x (length layers) x m^2 per pricing, at most

constexpr std::size_t kMaxLoadUnits = 400;

Pricing pricing_of(const WalkType& type, const std::vector<Task>& tasks) {
  Pricing p;
  p.type = &type;
  const DistanceMatrix& c = *type.closed;
  std::vector<double> demands;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (serves_alone(c, type.payload_kg, type.range_m, tasks[t], t)) {
      p.eligible.push_back(t);
      demands.push_back(tasks[t].demand_kg);
    }
  }
  if (demands.empty()) return p;
  const double least = *std::min_element(demands.begin(), demands.end());
  if (least > 0.0 && type.payload_kg / least <= static_cast<double>(kMaxLoadUnits)) {
    // The largest unit that keeps every demand at one unit or more: the least demand itself.
    p.capacity = static_cast<std::size_t>(std::floor(type.payload_kg / least));
    for (double d : demands) p.use.push_back(std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(d / least))));
    return p;
  }
  std::vector<double> sorted = demands;
  std::sort(sorted.begin(), sorted.end());
  double load = 0.0;
  for (double d : sorted) {
    if (load + d > type.payload_kg) break;
    load += d;
    ++p.capacity;
  }
  p.use.assign(demands.size(), 1);
  return p;
}

void add_length_resource(Pricing& p) {
  const std::size_t m = p.eligible.size();
  if (m == 0 || !std::isfinite(p.type->range_m)) return;
  const double per_layer = static_cast<double>(p.capacity + 1) * static_cast<double>(m) * static_cast<double>(m);
  const auto units = static_cast<std::size_t>(std::min<double>(kMaxLengthUnits, kLengthLabelBudget / per_layer));
  if (units < 8) return;  // too coarse to cut anything
  p.length_capacity = units;
  const double unit = p.type->range_m / static_cast<double>(units);
  const DistanceMatrix& c = *p.type->closed;
  const auto node = [&](std::size_t k) { return k == 0 ? 0 : p.eligible[k - 1] + 1; };
  p.length_units.assign((m + 1) * (m + 1), 0);
  for (std::size_t i = 0; i <= m; ++i)
    for (std::size_t j = 0; j <= m; ++j) {
      const double d = c(node(i), node(j));
      // Rounded down, and a hair more, so that a quotient just below an integer never rounds up.
      p.length_units[i * (m + 1) + j] =
          std::isfinite(d) ? static_cast<std::size_t>(std::floor(d / unit * (1.0 - 1e-12))) : units + 1;
    }
}

// The least reduced cost of a walk base -> tasks -> base within the type's resource capacity and without a
// 2-cycle (i -> j -> i), over the type's eligible tasks, with each visit of task t priced at -y[t]. Every
// feasible route of the type is such a walk with the same reduced cost, so the least over walks is at most
// the least over routes. `visits` holds the best walk's visit count per task (the subgradient).
struct Walk {
  double reduced_cost = inf;
  double magnitude = 0.0;  // the sum of the absolute values of its terms, for rounding
  std::vector<int> visits;
};

Walk cheapest_walk(const Pricing& p, const std::vector<double>& y, std::size_t n) {
  Walk best;
  best.visits.assign(n, 0);
  const std::size_t m = p.eligible.size();
  if (m == 0 || p.capacity == 0) return best;
  const DistanceMatrix& c = *p.type->closed;
  // Per state (load used q in 1..capacity, length used l in 0..length_capacity) and end task a: the best
  // and second-best values whose predecessors differ, with the predecessor (index into eligible, or none
  // for the base) and which of its labels was used.
  struct Label {
    double value = inf, magnitude = 0.0;
    std::size_t pred = none;
    int pred_rank = 0;
  };
  const std::size_t L = p.length_capacity;
  const auto length = [&](std::size_t i, std::size_t j) {  // 0 = base, a + 1 = eligible a; 0 without the resource
    return L == 0 ? std::size_t{0} : p.length_units[i * (m + 1) + j];
  };
  std::vector<std::array<Label, 2>> labels((p.capacity + 1) * (L + 1) * m);
  const auto at = [&](std::size_t q, std::size_t l, std::size_t a) -> std::array<Label, 2>& {
    return labels[(q * (L + 1) + l) * m + a];
  };
  const auto offer = [](std::array<Label, 2>& slot, const Label& l) {
    if (l.value < slot[0].value) {
      if (slot[0].pred != l.pred) slot[1] = slot[0];
      slot[0] = l;
    } else if (l.pred != slot[0].pred && l.value < slot[1].value) {
      slot[1] = l;
    }
  };
  for (std::size_t a = 0; a < m; ++a) {
    const std::size_t ta = p.eligible[a];
    const double arc = c(0, ta + 1);
    const std::size_t l = length(0, a + 1);
    if (std::isfinite(arc) && p.use[a] <= p.capacity && l <= L) offer(at(p.use[a], l, a), {arc - y[ta], arc + std::abs(y[ta]), none, 0});
  }
  for (std::size_t q = 1; q <= p.capacity; ++q)
    for (std::size_t l = 0; l <= L; ++l)
      for (std::size_t a = 0; a < m; ++a) {
        const std::array<Label, 2>& from = at(q, l, a);
        if (!std::isfinite(from[0].value)) continue;
        for (std::size_t b = 0; b < m; ++b) {
          if (a == b || q + p.use[b] > p.capacity) continue;
          const std::size_t l2 = l + length(a + 1, b + 1);
          if (l2 > L) continue;
          const int rank = from[0].pred == b ? 1 : 0;  // no 2-cycle b -> a -> b
          const Label& label = from[static_cast<std::size_t>(rank)];
          const std::size_t tb = p.eligible[b];
          const double arc = c(p.eligible[a] + 1, tb + 1);
          if (!std::isfinite(label.value) || !std::isfinite(arc)) continue;
          offer(at(q + p.use[b], l2, b), {label.value + arc - y[tb], label.magnitude + arc + std::abs(y[tb]), a, rank});
        }
      }
  std::size_t best_q = none, best_l = none, best_a = none;
  for (std::size_t q = 1; q <= p.capacity; ++q)
    for (std::size_t l = 0; l <= L; ++l)
      for (std::size_t a = 0; a < m; ++a) {
        const Label& label = at(q, l, a)[0];
        const double home = c(p.eligible[a] + 1, 0);
        if (!std::isfinite(label.value) || !std::isfinite(home) || l + length(a + 1, 0) > L) continue;
        if (label.value + home < best.reduced_cost) {
          best.reduced_cost = label.value + home;
          best.magnitude = label.magnitude + home;
          best_q = q;
          best_l = l;
          best_a = a;
        }
      }
  // Walk back for the visit counts.
  int rank = 0;
  for (std::size_t q = best_q, l = best_l, a = best_a; a != none;) {
    const Label& label = at(q, l, a)[static_cast<std::size_t>(rank)];
    ++best.visits[p.eligible[a]];
    rank = label.pred_rank;
    q -= p.use[a];
    l -= length(label.pred == none ? 0 : label.pred + 1, a + 1);
    a = label.pred;
  }
  return best;
}

}  // namespace

double walk_lagrangian_bound(const std::vector<WalkType>& types, const std::vector<Task>& tasks, double floor,
                             double upper_bound, const std::optional<std::chrono::steady_clock::time_point>& deadline) {
  const std::size_t n = tasks.size();
  if (n == 0) return 0.0;
  std::vector<Pricing> pricing;
  std::size_t work = 0;
  for (const WalkType& t : types)
    if (t.count > 0) {
      pricing.push_back(pricing_of(t, tasks));
      add_length_resource(pricing.back());
      const Pricing& p = pricing.back();
      work += (p.capacity + 1) * (p.length_capacity + 1) * p.eligible.size() * p.eligible.size() + 1;
    }
  // Steps aim at a target above the bound: the known plan's distance if given, else 30 % above the best
  // other bound (raised whenever the bound comes close to it). Only a step size: any y gives a valid value.
  double target = std::isfinite(upper_bound) ? upper_bound : 1.3 * std::max(floor, 1.0);
  // Subgradient ascent from y = 0 (where L = 0) with Polyak steps; the step rule only affects strength,
  // every y gives a valid value. A budget of about 6e8 DP steps.
  std::vector<double> y(n, 0.0);
  const std::size_t iterations = std::clamp<std::size_t>(600'000'000 / work, 20, 3000);
  double best = -inf, lambda = 1.0;
  int stalled = 0;
  for (std::size_t it = 0; it < iterations; ++it) {
    if (deadline && std::chrono::steady_clock::now() >= *deadline) break;
    double value = 0.0, magnitude = 0.0;
    for (double v : y) value += v, magnitude += std::abs(v);
    std::vector<double> g(n, 1.0);
    for (const Pricing& p : pricing) {
      const Walk w = cheapest_walk(p, y, n);
      const double copies = std::min<double>(p.type->count, static_cast<double>(n));
      magnitude += copies * w.magnitude;
      if (!(w.reduced_cost < 0.0)) continue;
      value += copies * w.reduced_cost;
      for (std::size_t t = 0; t < n; ++t) g[t] -= copies * w.visits[t];
    }
    // Rounding in the sums above is far below 1e-9 of their terms' absolute sum.
    const double valid = value - 1e-9 * magnitude;
    const bool improved = valid > best + 1e-9 * std::abs(valid);  // best starts at -inf
    best = std::max(best, valid);
    if (improved) {
      stalled = 0;
    } else if (++stalled >= 20) {
      lambda /= 2.0;
      stalled = 0;
    }
    if (!std::isfinite(upper_bound) && best > 0.98 * target) target = 1.1 * best;
    double norm2 = 0.0;
    for (double v : g) norm2 += v * v;
    if (norm2 == 0.0 || lambda < 1e-4) break;  // y is optimal for this relaxation, or steps are negligible
    const double step = lambda * std::max(target - value, 1e-3 * std::abs(target)) / norm2;
    for (std::size_t t = 0; t < n; ++t) y[t] += step * g[t];
  }
  return best;
}

}  // namespace rescueplan::exact::detail
