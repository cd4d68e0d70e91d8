#include "formulation/exact/assignment_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/exact/hungarian.h"
#include "formulation/exact/serves_alone.h"

namespace rescueplan::exact::detail {
namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace


// The assignment bound (distance), docs/exact.md: every task has one predecessor and one successor, base
// copies stand for routes (copy 0 must start a route). Solved by the Hungarian method; the value reported is
// the Lagrangian dual sum_j v_j + sum_i min_j (c_ij - v_j) of its column potentials, valid for any v.
double assignment_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks) {
  const std::size_t n = tasks.size();
  if (n == 0) return 0.0;
  // Base copies stand for sorties: a vehicle may fly up to its type's sorties, each a route here.
  double fleet = 0.0;
  for (const TypeData& t : types) fleet += static_cast<double>(t.type->count) * t.type->sorties;
  const std::size_t copies = static_cast<std::size_t>(std::min<double>(fleet, static_cast<double>(n)));
  if (copies == 0) return inf;
  const std::size_t N = n + copies;
  const auto alone_ok = [&](const TypeData& t, std::size_t i) {
    return detail::serves_alone(t.closed, t.type->payload_kg, t.type->range_m, tasks[i], i);
  };
  // Node a < n is task a (matrix index a + 1); a >= n is a base copy. Costs: least over the types able to use the arc.
  std::vector<double> cost(N * N, inf);
  double largest = 0.0;
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = 0; b < N; ++b) {
      double c = inf;
      if (a < n && b < n) {
        if (a == b) continue;
        for (const TypeData& t : types)
          if (std::isfinite(pair_tour(t, tasks, a, b))) c = std::min(c, t.closed(a + 1, b + 1));
      } else if (a < n) {
        for (const TypeData& t : types)
          if (alone_ok(t, a)) c = std::min(c, t.closed(a + 1, 0));
      } else if (b < n) {
        for (const TypeData& t : types)
          if (alone_ok(t, b)) c = std::min(c, t.closed(0, b + 1));
      } else if (a != n) {
        c = 0.0;  // an unused vehicle; copy 0 (a == n) always starts a route
      }
      cost[a * N + b] = c;
      if (std::isfinite(c)) largest = std::max(largest, c);
    }
  // Forbidden arcs cost `big`: lowering costs only relaxes, so the bound stays valid (and finite).
  const double big = 1e3 * (largest + 1.0) * static_cast<double>(N);
  for (double& c : cost)
    if (!std::isfinite(c)) c = big;
  const std::vector<double> v = hungarian_column_potentials(cost, N, N);
  // Lagrangian dual with the column constraints relaxed: valid for every v, whatever the rounding above.
  double value = 0.0, magnitude = 0.0;
  for (std::size_t b = 0; b < N; ++b) {
    value += v[b];  // the Hungarian method keeps u_a + v_b <= c_ab
    magnitude += std::abs(v[b]);
  }
  for (std::size_t a = 0; a < N; ++a) {
    double least = inf;
    for (std::size_t b = 0; b < N; ++b) least = std::min(least, cost[a * N + b] - v[b]);
    value += least;
    magnitude += std::abs(least);
  }
  return value - 1e-12 * magnitude;
}

}  // namespace rescueplan::exact::detail
