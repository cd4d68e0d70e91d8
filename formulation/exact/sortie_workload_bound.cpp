#include "formulation/exact/sortie_workload_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/exact/serves_alone.h"
#include "formulation/tolerance.h"

namespace rescueplan::exact::detail {
namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

// For a set Q of types, T_Q the tasks whose able types all lie in Q: only vehicles of Q serve them. Those
// vehicles' durations add up to at least the work of T_Q: per task its cheapest entry leg (from the base or
// a task) plus its service; per sortie that carries T_Q its leg home (at least the least home leg of any
// task a type of Q can serve); and a turnaround for every such sortie beyond the F_Q vehicles of Q (at least
// the least turnaround of a type of Q that may fly several). The sorties number at least the load of T_Q
// over the largest payload of Q, rounded up. The makespan is at least that work over F_Q. Entry legs end at
// tasks, home legs at the base, turnarounds are at the base: the three never overlap.
double sortie_workload_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks) {
  const std::size_t n = tasks.size(), nk = types.size();
  if (n == 0) return 0.0;
  if (nk == 0) return inf;
  std::vector<std::size_t> able(n, 0);  // bit set of the types able to serve each task alone
  std::vector<double> entry(n * nk, inf), home(nk, inf);
  for (std::size_t k = 0; k < nk; ++k) {
    const TypeData& t = types[k];
    for (std::size_t i = 0; i < n; ++i) {
      if (!serves_alone(t.closed, t.type->payload_kg, t.type->range_m, tasks[i], i)) continue;
      able[i] |= std::size_t{1} << k;
      double e = inf;
      for (std::size_t j = 0; j <= n; ++j)
        if (j != i + 1) e = std::min(e, t.closed(j, i + 1));
      entry[i * nk + k] = e / t.type->speed_mps;
      home[k] = std::min(home[k], t.closed(i + 1, 0) / t.type->speed_mps);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (able[i] == 0) return inf;
  const std::size_t subsets = nk <= 12 ? std::size_t{1} << nk : 0;
  std::vector<std::size_t> sets;
  for (std::size_t q = 1; q < subsets; ++q) sets.push_back(q);
  if (subsets == 0) sets.push_back((std::size_t{1} << nk) - 1);
  double best = 0.0;
  for (std::size_t q : sets) {
    double fleet = 0.0, sortie_capacity = 0.0, payload = 0.0, home_leg = inf, turnaround = inf;
    for (std::size_t k = 0; k < nk; ++k) {
      if (!(q >> k & 1)) continue;
      const VehicleType& t = *types[k].type;
      fleet += t.count;
      sortie_capacity += static_cast<double>(t.count) * t.sorties;
      payload = std::max(payload, t.payload_kg);
      home_leg = std::min(home_leg, home[k]);
      if (t.sorties > 1) turnaround = std::min(turnaround, t.turnaround_s);
    }
    double work = 0.0, load = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if ((able[i] & ~q) != 0) continue;
      double e = inf;
      for (std::size_t k = 0; k < nk; ++k)
        if (q >> k & 1) e = std::min(e, entry[i * nk + k]);
      work += e + tasks[i].service_time_s;
      load += tasks[i].demand_kg;
      ++count;
    }
    if (count == 0 || fleet == 0.0) continue;
    // Loads within the payload by the evaluator's tolerance (formulation/tolerance.h): divide by the payload
    // widened by it, and drop a hair before rounding up, so that no sum rounds the count up wrongly.
    const double widened = payload * (1.0 + 2.0 * kLimitRelativeTolerance);
    const double needed = std::isfinite(widened) && widened > 0.0 ? std::ceil(load / widened - 1e-9) : 1.0;
    const double sorties = std::min(static_cast<double>(count), std::max(1.0, needed));
    if (sorties > sortie_capacity) return inf;
    const double extra = std::max(0.0, sorties - fleet);
    work += sorties * home_leg + (extra > 0.0 ? extra * turnaround : 0.0);
    best = std::max(best, work / fleet);
  }
  // Lowered by 1e-12 relative: the evaluator sums a route leg by leg, in another order.
  return best * (1.0 - 1e-12);
}

}  // namespace rescueplan::exact::detail
