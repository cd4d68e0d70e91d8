#include "formulation/exact/latency_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/exact/hungarian.h"
#include "formulation/exact/serves_alone.h"

namespace rescueplan::exact::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

bool eligible(const TypeData& k, const std::vector<Task>& tasks, std::size_t t) {
  return serves_alone(k.closed, k.type->payload_kg, k.type->range_m, tasks[t], t);
}

// Per type, per task: the direct arrival from the base and the cheapest entry from anywhere (base or task),
// in seconds; +infinity where the type cannot serve the task alone.
struct Arrivals {
  std::vector<double> direct, entry;
};

Arrivals arrivals_of(const TypeData& k, const std::vector<Task>& tasks) {
  const std::size_t n = tasks.size();
  Arrivals a{std::vector<double>(n, inf), std::vector<double>(n, inf)};
  for (std::size_t t = 0; t < n; ++t) {
    if (!eligible(k, tasks, t)) continue;
    a.direct[t] = k.closed(0, t + 1) / k.type->speed_mps;
    double entry = inf;
    for (std::size_t i = 0; i <= n; ++i)
      if (i != t + 1) entry = std::min(entry, k.closed(i, t + 1));
    a.entry[t] = entry / k.type->speed_mps;
  }
  return a;
}

// The Hungarian method on a rows x cols matrix (rows <= cols, every row assigned to a distinct column),
// returning the Lagrangian dual of the column constraints at its column potentials: for every mu >= 0,
// sum_r min_c (cost_rc + mu_c) - sum_c mu_c is a lower bound on the assignment's optimum; mu_c = -v_c.
double assignment_dual(const std::vector<double>& cost, std::size_t rows, std::size_t cols) {
  const std::vector<double> v = hungarian_column_potentials(cost, rows, cols);
  double value = 0.0, magnitude = 0.0;
  std::vector<double> mu(cols, 0.0);
  for (std::size_t c = 0; c < cols; ++c) {
    mu[c] = std::max(0.0, -v[c]);
    value -= mu[c];
    magnitude += mu[c];
  }
  for (std::size_t r = 0; r < rows; ++r) {
    double least = inf;
    for (std::size_t c = 0; c < cols; ++c) least = std::min(least, cost[r * cols + c] + mu[c]);
    value += least;
    magnitude += std::abs(least);
  }
  return value - 1e-12 * magnitude;
}

}  // namespace

double earliest_arrival_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks) {
  double total = 0.0;
  std::vector<double> earliest(tasks.size(), inf);
  for (const TypeData& k : types) {
    const Arrivals a = arrivals_of(k, tasks);
    for (std::size_t t = 0; t < tasks.size(); ++t) earliest[t] = std::min(earliest[t], a.direct[t]);
  }
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (!std::isfinite(earliest[t])) return inf;
    total += tasks[t].priority * earliest[t];
  }
  // Lowered by 1e-12 relative: the evaluator sums arrivals leg by leg, in another order.
  return total * (1.0 - 1e-12);
}

double positional_latency_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks) {
  const std::size_t n = tasks.size();
  if (n == 0) return 0.0;
  // Columns: per type, min(count, n) vehicles x positions 1..n. A task at position j of a vehicle of type k
  // arrives no earlier than (docs/exact.md, "Positional assignment"):
  //   its direct trip;
  //   the entries and services of the j - 1 tasks before it (at least the j - 1 least of entry + service
  //   over the type's tasks) plus its own entry;
  //   for j >= 2, the bound at position j - 1 of the task i just before it, plus i's service and the way
  //   from i to it (through the base when i ended the previous sortie: no shorter on the closed matrix).
  std::vector<std::vector<double>> slot_cost;  // by column: per task, the arrival bound
  for (const TypeData& k : types) {
    const Arrivals a = arrivals_of(k, tasks);
    std::vector<double> work;
    for (std::size_t t = 0; t < n; ++t)
      if (std::isfinite(a.entry[t])) work.push_back(a.entry[t] + tasks[t].service_time_s);
    std::sort(work.begin(), work.end());
    const std::size_t vehicles = std::min<std::size_t>(static_cast<std::size_t>(std::max(k.type->count, 0)), n);
    double before = 0.0;  // the least work of j - 1 tasks
    std::vector<double> previous;  // the bound of each task at position j - 1
    for (std::size_t j = 1; j <= std::min(n, work.size()); ++j) {
      std::vector<double> column(n, inf);
      for (std::size_t t = 0; t < n; ++t) {
        if (!std::isfinite(a.direct[t])) continue;
        column[t] = std::max(a.direct[t], before + a.entry[t]);
        if (j == 1) continue;
        double via = inf;
        for (std::size_t i = 0; i < n; ++i)
          if (i != t && std::isfinite(previous[i]))
            via = std::min(via, previous[i] + tasks[i].service_time_s + k.closed(i + 1, t + 1) / k.type->speed_mps);
        column[t] = std::max(column[t], via);
      }
      for (std::size_t v = 0; v < vehicles; ++v) slot_cost.push_back(column);
      previous = column;
      before += work[j - 1];
    }
  }
  const std::size_t cols = slot_cost.size();
  std::vector<double> cost(n * cols, inf);
  double largest = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    bool any = false;
    for (std::size_t c = 0; c < cols; ++c) {
      const double arrival = slot_cost[c][t];
      if (!std::isfinite(arrival)) continue;
      any = true;
      cost[t * cols + c] = tasks[t].priority * arrival;
      largest = std::max(largest, cost[t * cols + c]);
    }
    if (!any) return inf;  // no type serves t
  }
  if (cols < n) return inf;  // fewer slots than tasks: no vehicle can take them all
  // Forbidden slots cost `big`: lowering a cost only relaxes, so the bound stays valid (and finite).
  const double big = 1e3 * (largest + 1.0) * static_cast<double>(n);
  for (double& c : cost)
    if (!std::isfinite(c)) c = big;
  return std::max(0.0, assignment_dual(cost, n, cols));
}

}  // namespace rescueplan::exact::detail
