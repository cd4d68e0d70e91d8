#include "formulation/exact/lower_bounds.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "formulation/exact/held_karp.h"
#include "formulation/exact/route_table.h"
#include "formulation/exact/serves_alone.h"
#include "formulation/exact/walk_bound.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// min c'x s.t. row_lo <= A x <= row_hi, 0 <= x <= 1, A given by columns (each a list of rows, coefficient 1),
// solved by Ipopt's interior point. Only the constraint multipliers are used, in a Lagrangian bound.
struct ColumnLp {
  std::vector<double> cost;
  std::vector<std::vector<int>> rows_of;  // by column
  std::vector<double> row_lo, row_hi;
};

class IpoptLp : public Ipopt::TNLP {
 public:
  explicit IpoptLp(const ColumnLp& lp) : lp_(lp) {
    for (const auto& rows : lp_.rows_of) nnz_ += static_cast<int>(rows.size());
  }
  std::vector<double> multipliers;  // Ipopt's lambda, one per row

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(lp_.cost.size());
    m = static_cast<Ipopt::Index>(lp_.row_lo.size());
    nnz_jac = nnz_;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    std::fill(x_l, x_l + n, 0.0);
    std::fill(x_u, x_u + n, 1.0);
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = std::isfinite(lp_.row_lo[r]) ? lp_.row_lo[r] : -1e19;
      g_u[r] = std::isfinite(lp_.row_hi[r]) ? lp_.row_hi[r] : 1e19;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    std::fill(x, x + n, 0.5);
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.0;
    for (Ipopt::Index c = 0; c < n; ++c) f += lp_.cost[c] * x[c];
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* g) override {
    std::copy(lp_.cost.begin(), lp_.cost.begin() + n, g);
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    std::fill(g, g + m, 0.0);
    for (Ipopt::Index c = 0; c < n; ++c)
      for (int r : lp_.rows_of[c]) g[r] += x[c];
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    for (Ipopt::Index c = 0; c < n; ++c)
      for (int r : lp_.rows_of[c]) {
        if (values == nullptr) {
          i_row[k] = r;
          j_col[k] = c;
        } else {
          values[k] = 1.0;
        }
        ++k;
      }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number, Ipopt::Index, const Ipopt::Number*, bool,
              Ipopt::Index, Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    multipliers.assign(lambda, lambda + m);

  }

 private:
  const ColumnLp& lp_;
  Ipopt::Index nnz_ = 0;
};

// The Lagrangian dual value L(y) = sum_r min(y_r lo_r, y_r hi_r) + sum_c min(0, c_c - sum_{r in c} y_r) over
// x in [0, 1]: a valid lower bound on the LP (hence on the integer optimum) for every y with y_r <= 0 on rows
// without a finite lower side and y_r >= 0 on rows without a finite upper side. Ipopt's multipliers, with
// either sign convention and clipped to those signs, are just two choices of y; the larger value is kept.
// Rounding: the sums are widened by 1e-12 of the absolute sum of their terms.
double lagrangian_bound(const ColumnLp& lp, const std::vector<double>& lambda) {
  double best = -inf;
  for (double sign : {1.0, -1.0}) {
    std::vector<double> y(lambda.size());
    double value = 0.0, magnitude = 0.0;
    for (std::size_t r = 0; r < y.size(); ++r) {
      y[r] = sign * lambda[r];
      if (!std::isfinite(lp.row_lo[r])) y[r] = std::min(y[r], 0.0);
      if (!std::isfinite(lp.row_hi[r])) y[r] = std::max(y[r], 0.0);
      const double term = y[r] >= 0.0 ? y[r] * lp.row_lo[r] : y[r] * lp.row_hi[r];
      if (y[r] != 0.0) {
        value += term;
        magnitude += std::abs(term);
      }
    }
    for (std::size_t c = 0; c < lp.cost.size(); ++c) {
      double reduced = lp.cost[c];
      for (int r : lp.rows_of[c]) reduced -= y[static_cast<std::size_t>(r)];
      magnitude += std::abs(lp.cost[c]) + std::abs(reduced);
      value += std::min(0.0, reduced);
    }
    best = std::max(best, value - 1e-12 * magnitude);
  }
  return best;
}

// A dual-feasible point built without any solver, so that the bound never depends on Ipopt converging:
// y_r = min over the columns c covering row r of cost_c / (number of equality rows c covers), on the
// equality rows only (0 elsewhere). Every column's reduced cost is then >= 0. Needs cost >= 0.
std::vector<double> share_dual(const ColumnLp& lp) {
  std::vector<double> y(lp.row_lo.size(), inf);
  for (std::size_t c = 0; c < lp.cost.size(); ++c) {
    int covered = 0;
    for (int r : lp.rows_of[c]) covered += lp.row_lo[r] == lp.row_hi[r];
    for (int r : lp.rows_of[c])
      if (lp.row_lo[r] == lp.row_hi[r]) y[r] = std::min(y[r], lp.cost[c] / covered);
  }
  for (std::size_t r = 0; r < y.size(); ++r)
    if (!std::isfinite(y[r]) || lp.row_lo[r] != lp.row_hi[r]) y[r] = 0.0;
  return y;
}

std::vector<double> ipopt_multipliers(const ColumnLp& lp, bool adaptive) {
  Ipopt::SmartPtr<IpoptLp> nlp = new IpoptLp(lp);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetNumericValue("tol", 1e-9);
  app->Options()->SetIntegerValue("max_iter", 500);
  if (adaptive) app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
  try {
    app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));  // whatever its status, the multipliers give a valid bound
  } catch (...) {
    return {};
  }
  if (nlp->multipliers.size() != lp.row_lo.size()) return {};
  for (double y : nlp->multipliers)
    if (!std::isfinite(y)) return {};
  return nlp->multipliers;
}

// The best Lagrangian value over: Ipopt's multipliers (monotone mu), if they are missing or not finite a
// second Ipopt run with the adaptive mu strategy, and for nonnegative costs the solver-free share dual.
// Each is a valid bound by itself, so the maximum is.
double solve_lagrangian(const ColumnLp& lp) {
  double best = -inf;
  std::vector<double> y = ipopt_multipliers(lp, false);
  if (y.empty()) y = ipopt_multipliers(lp, true);
  if (!y.empty()) best = lagrangian_bound(lp, y);
  if (std::all_of(lp.cost.begin(), lp.cost.end(), [](double c) { return c >= 0.0; }))
    best = std::max(best, lagrangian_bound(lp, share_dual(lp)));
  return best;
}

// Set-partitioning rows: task i covered once (rows 0..n-1), at most max_routes routes of each type.
ColumnLp partition_rows(const RouteTable& table) {
  ColumnLp lp;
  lp.row_lo.assign(table.num_tasks(), 1.0);
  lp.row_hi.assign(table.num_tasks(), 1.0);
  for (const TypeRoutes& type : table.types()) {
    lp.row_lo.push_back(-inf);
    lp.row_hi.push_back(type.max_routes);
  }
  return lp;
}

void add_routes(ColumnLp& lp, const RouteTable& table, double limit, bool with_cost) {
  const std::size_t n = table.num_tasks();
  for (std::size_t slot = 0; slot < table.types().size(); ++slot) {
    const TypeRoutes& type = table.types()[slot];
    for (std::size_t s = 1; s < type.duration_s.size(); ++s) {
      if (!std::isfinite(type.duration_s[s]) || type.duration_s[s] > limit) continue;  // infeasible, or too long
      std::vector<int> rows;
      for (std::size_t t = 0; t < n; ++t)
        if (s >> t & 1) rows.push_back(static_cast<int>(t));
      rows.push_back(static_cast<int>(n + slot));
      lp.rows_of.push_back(std::move(rows));
      lp.cost.push_back(with_cost ? type.length_m[s] : 0.0);
    }
  }
}

// Is the LP relaxation with only routes of duration <= limit certainly infeasible? Phase one: a slack of
// cost 1 per task row; a Lagrangian bound > 0 on its optimum is a certificate.
bool certainly_infeasible(const RouteTable& table, double limit) {
  ColumnLp lp = partition_rows(table);
  add_routes(lp, table, limit, false);
  for (std::size_t t = 0; t < table.num_tasks(); ++t) {
    lp.rows_of.push_back({static_cast<int>(t)});
    lp.cost.push_back(1.0);
  }
  return solve_lagrangian(lp) > 0.0;
}

// Shortest paths (Floyd-Warshall): the bounds below need the triangle inequality, which a raw matrix may lack.
DistanceMatrix shortest_paths(DistanceMatrix m) {
  const std::size_t n = m.size();
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) m(i, j) = std::min(m(i, j), m(i, k) + m(k, j));
  return m;
}

// Per vehicle type (with count > 0): its closed matrix and the data the size-free bounds read.
struct TypeData {
  const VehicleType* type = nullptr;
  DistanceMatrix closed;
};

// Can type `k` carry task set {i, j} on one route? Its shortest such tour (either order, closed matrix), or
// +infinity when the pair overloads the payload or no such tour fits the range.
double pair_tour(const TypeData& k, const std::vector<Task>& tasks, std::size_t i, std::size_t j) {
  if (tasks[i].demand_kg + tasks[j].demand_kg > k.type->payload_kg) return inf;
  const DistanceMatrix& c = k.closed;
  const double a = c(0, i + 1) + c(i + 1, j + 1) + c(j + 1, 0);
  const double b = c(0, j + 1) + c(j + 1, i + 1) + c(i + 1, 0);
  const double tour = std::min(a, b);
  return std::isfinite(tour) && tour <= k.type->range_m ? tour : inf;
}

// The distinct-vehicles bound (makespan), docs/exact.md: for a task set I, either two tasks of I share a
// vehicle (makespan >= the least pair duration over I) or they are all on distinct vehicles (makespan >= the
// least T at which I can be matched to distinct vehicles able to serve each alone within T). Sets are found
// greedily as independent sets of the "can share a route within T" graph that violate Hall's condition;
// singletons give the round-trip bound, so the result is never below it.
double distinct_vehicles_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks, double floor) {
  const std::size_t n = tasks.size(), nk = types.size();
  if (n == 0 || nk == 0 || nk > 16) return floor;
  std::vector<double> alone(n * nk, inf);  // alone[i * nk + k]: duration of i's round trip on type k
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nk; ++k) {
      const TypeData& t = types[k];
      if (detail::serves_alone(t.closed, t.type->payload_kg, t.type->range_m, tasks[i], i))
        alone[i * nk + k] = (t.closed(0, i + 1) + t.closed(i + 1, 0)) / t.type->speed_mps + tasks[i].service_time_s;
    }
  std::vector<double> pair(n * n, inf);  // least duration of any route serving both i and j
  std::vector<double> thresholds;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double best = inf;
      for (const TypeData& t : types)
        best = std::min(best, pair_tour(t, tasks, i, j) / t.type->speed_mps + tasks[i].service_time_s + tasks[j].service_time_s);
      pair[i * n + j] = pair[j * n + i] = best;
      if (std::isfinite(best) && best >= floor) thresholds.push_back(best);
    }
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  const std::size_t subsets = std::size_t{1} << nk;
  std::vector<double> capacity(subsets, 0.0);
  for (std::size_t q = 1; q < subsets; ++q)
    for (std::size_t k = 0; k < nk; ++k)
      if (q >> k & 1) capacity[q] += std::min<double>(types[k].type->count, static_cast<double>(n));
  // Which types can serve i alone within T, as a bit set.
  const auto servers = [&](std::size_t i, double T) {
    std::size_t q = 0;
    for (std::size_t k = 0; k < nk; ++k)
      if (alone[i * nk + k] <= T) q |= std::size_t{1} << k;
    return q;
  };
  // Hall's condition for matching `set` to distinct vehicles of types able to serve each task alone within T.
  const auto matchable = [&](const std::vector<std::size_t>& set, double T) {
    std::vector<double> within(subsets, 0.0);  // tasks whose servers lie inside q
    for (std::size_t i : set) {
      const std::size_t own = servers(i, T);
      for (std::size_t q = 0; q < subsets; ++q)
        if ((own & ~q) == 0) within[q] += 1.0;
    }
    for (std::size_t q = 0; q < subsets; ++q)
      if (within[q] > capacity[q]) return false;
    return true;
  };
  // The value a set proves: min(least pair duration inside it, least T at which it is matchable).
  const auto proven = [&](const std::vector<std::size_t>& set) {
    double least_pair = inf;
    for (std::size_t a = 0; a < set.size(); ++a)
      for (std::size_t b = a + 1; b < set.size(); ++b) least_pair = std::min(least_pair, pair[set[a] * n + set[b]]);
    std::vector<double> candidates;
    for (std::size_t i : set)
      for (std::size_t k = 0; k < nk; ++k)
        if (alone[i * nk + k] < least_pair) candidates.push_back(alone[i * nk + k]);
    std::sort(candidates.begin(), candidates.end());
    for (double T : candidates)
      if (matchable(set, T)) return T;
    return least_pair;
  };
  double best = floor;
  for (std::size_t i = 0; i < n; ++i) best = std::max(best, proven({i}));  // the round trips, summed as `floor` is
  for (double T : thresholds) {
    if (T < best) continue;  // a set independent at T proves more than T only; nothing to gain below best
    for (std::size_t q = 0; q < subsets; ++q) {
      // Candidates: tasks served alone within T by types in q only; greedy independent set, least degree first.
      std::vector<std::size_t> pool;
      for (std::size_t i = 0; i < n; ++i)
        if ((servers(i, T) & ~q) == 0) pool.push_back(i);
      if (static_cast<double>(pool.size()) <= capacity[q]) continue;
      std::vector<int> degree(n, 0);
      for (std::size_t a : pool)
        for (std::size_t b : pool)
          if (a != b && pair[a * n + b] <= T) ++degree[a];
      std::stable_sort(pool.begin(), pool.end(), [&](std::size_t a, std::size_t b) { return degree[a] < degree[b]; });
      std::vector<std::size_t> set;
      for (std::size_t a : pool) {
        bool free = true;
        for (std::size_t b : set)
          if (pair[a * n + b] <= T) free = false;
        if (free) set.push_back(a);
      }
      if (static_cast<double>(set.size()) > capacity[q]) best = std::max(best, proven(set));
    }
  }
  // Lowered by 1e-12 relative: a route's duration may be summed in another order than the pair's here.
  return std::max(floor, best * (1.0 - 1e-12));
}

// The assignment bound (distance), docs/exact.md: every task has one predecessor and one successor, base
// copies stand for routes (copy 0 must start a route). Solved by the Hungarian method; the value reported is
// the Lagrangian dual sum_j v_j + sum_i min_j (c_ij - v_j) of its column potentials, valid for any v.
double assignment_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks) {
  const std::size_t n = tasks.size();
  if (n == 0) return 0.0;
  double fleet = 0.0;
  for (const TypeData& t : types) fleet += t.type->count;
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
  // Hungarian method (shortest augmenting paths with potentials), rows a, columns b, 1-based internals.
  std::vector<double> u(N + 1, 0.0), v(N + 1, 0.0);
  std::vector<std::size_t> match(N + 1, 0), way(N + 1, 0);
  for (std::size_t row = 1; row <= N; ++row) {
    match[0] = row;
    std::size_t col0 = 0;
    std::vector<double> minv(N + 1, inf);
    std::vector<char> used(N + 1, 0);
    do {
      used[col0] = 1;
      const std::size_t r = match[col0];
      double delta = inf;
      std::size_t col1 = 0;
      for (std::size_t col = 1; col <= N; ++col)
        if (!used[col]) {
          const double cur = cost[(r - 1) * N + (col - 1)] - u[r] - v[col];
          if (cur < minv[col]) {
            minv[col] = cur;
            way[col] = col0;
          }
          if (minv[col] < delta) {
            delta = minv[col];
            col1 = col;
          }
        }
      for (std::size_t col = 0; col <= N; ++col)
        if (used[col]) {
          u[match[col]] += delta;
          v[col] -= delta;
        } else {
          minv[col] -= delta;
        }
      col0 = col1;
    } while (match[col0] != 0);
    do {
      const std::size_t col1 = way[col0];
      match[col0] = match[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  // Lagrangian dual with the column constraints relaxed: valid for every v, whatever the rounding above.
  double value = 0.0, magnitude = 0.0;
  for (std::size_t b = 1; b <= N; ++b) {
    value += v[b];  // the Hungarian method keeps u_a + v_b <= c_ab
    magnitude += std::abs(v[b]);
  }
  for (std::size_t a = 0; a < N; ++a) {
    double least = inf;
    for (std::size_t b = 0; b < N; ++b) least = std::min(least, cost[a * N + b] - v[b + 1]);
    value += least;
    magnitude += std::abs(least);
  }
  return value - 1e-12 * magnitude;
}

}  // namespace

std::string LowerBoundOptions::invalid_reason() const {
  if (max_enumerated_tasks > held_karp_max_tasks)
    return fmt::format("max_enumerated_tasks {} exceeds {}", max_enumerated_tasks, held_karp_max_tasks);
  if (std::isnan(upper_bound)) return "upper_bound is not a number";
  return {};
}

LowerBoundReport lower_bounds(const Instance& instance, const TravelMatrices& travel, const LowerBoundOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("lower bounds: " + why);
  const std::size_t n = instance.num_tasks();
  const auto& tasks = instance.tasks();
  LowerBoundReport report;
  const auto add = [&report](double value, std::string name) { report.bounds.push_back({value, std::move(name)}); };

  // Per type: its matrix closed under shortest paths; which tasks it could serve on a route of its own.
  std::vector<std::size_t> types;
  std::vector<DistanceMatrix> closed;
  for (std::size_t k = 0; k < instance.vehicle_types().size(); ++k)
    if (instance.vehicle_types()[k].count > 0) {
      types.push_back(k);
      closed.push_back(shortest_paths(travel.of(instance.vehicle_types()[k].kind)));
    }
  const auto eligible = [&](std::size_t slot, std::size_t t) {
    const VehicleType& type = instance.vehicle_types()[types[slot]];
    return detail::serves_alone(closed[slot], type.payload_kg, type.range_m, tasks[t], t);
  };

  const auto type_data = [&] {
    std::vector<TypeData> data;
    for (std::size_t slot = 0; slot < types.size(); ++slot) data.push_back({&instance.vehicle_types()[types[slot]], closed[slot]});
    return data;
  };

  if (options.objective == Objective::makespan) {
    // Round trip: the route through t is at least the shortest round trip of a type able to serve t.
    // Workload: every task is entered once, by the vehicle that serves it; the busiest vehicle works at
    // least the average of the least entry time plus service.
    double round_trip = 0.0, work = 0.0;
    int fleet = 0;
    for (std::size_t slot = 0; slot < types.size(); ++slot) fleet += instance.vehicle_types()[types[slot]].count;
    for (std::size_t t = 0; t < n; ++t) {
      double trip = inf, entry = inf;
      for (std::size_t slot = 0; slot < types.size(); ++slot) {
        if (!eligible(slot, t)) continue;
        const double speed = instance.vehicle_types()[types[slot]].speed_mps;
        trip = std::min(trip, (closed[slot](0, t + 1) + closed[slot](t + 1, 0)) / speed);
        for (std::size_t i = 0; i <= n; ++i)
          if (i != t + 1) entry = std::min(entry, closed[slot](i, t + 1) / speed);
      }
      round_trip = std::max(round_trip, trip + tasks[t].service_time_s);
      work += entry + tasks[t].service_time_s;
    }
    add(round_trip, "round-trip");
    add(n == 0 ? 0.0 : work / fleet, "workload");
    add(distinct_vehicles_bound(type_data(), tasks, round_trip), "distinct-vehicles");
  } else {
    // Cheapest entry: every task is entered once and the base at least once, by some eligible type.
    double entries = 0.0, home = n == 0 ? 0.0 : inf;
    for (std::size_t t = 0; t < n; ++t) {
      double entry = inf;
      for (std::size_t slot = 0; slot < types.size(); ++slot) {
        if (!eligible(slot, t)) continue;
        for (std::size_t i = 0; i <= n; ++i)
          if (i != t + 1) entry = std::min(entry, closed[slot](i, t + 1));
        home = std::min(home, closed[slot](t + 1, 0));
      }
      entries += entry;
    }
    add(entries + home, "cheapest-entry");
    add(assignment_bound(type_data(), tasks), "assignment (Hungarian, dual)");
    std::vector<detail::WalkType> walk_types;
    for (std::size_t slot = 0; slot < types.size(); ++slot) {
      const VehicleType& type = instance.vehicle_types()[types[slot]];
      walk_types.push_back({&closed[slot], type.payload_kg, type.range_m, type.count});
    }
    const double floor = std::max(report.bounds[0].value, report.bounds[1].value);
    add(detail::walk_lagrangian_bound(walk_types, tasks, std::isfinite(floor) ? floor : 0.0, options.upper_bound),
        "walk relaxation (Lagrangian)");
  }

  if (n > 0 && n <= options.max_enumerated_tasks) {
    const RouteTable table(instance, travel);
    if (options.objective == Objective::distance) {
      ColumnLp lp = partition_rows(table);
      add_routes(lp, table, inf, true);
      add(solve_lagrangian(lp), "set-partitioning LP (Ipopt, Lagrangian dual)");
    } else {
      // The least route duration T whose LP relaxation is not certified infeasible; the optimum is itself a
      // route duration, so every value certified infeasible lifts the bound to the next duration.
      std::vector<double> durations;
      for (const TypeRoutes& type : table.types())
        for (std::size_t s = 1; s < type.duration_s.size(); ++s)
          if (type.duration_s[s] < inf) durations.push_back(type.duration_s[s]);
      std::sort(durations.begin(), durations.end());
      durations.erase(std::unique(durations.begin(), durations.end()), durations.end());
      const double cheap = std::max(report.bounds[0].value, report.bounds[1].value);
      std::size_t lo = static_cast<std::size_t>(std::lower_bound(durations.begin(), durations.end(), cheap) - durations.begin());
      std::size_t top = durations.empty() ? 0 : durations.size() - 1;
      const auto above = std::upper_bound(durations.begin(), durations.end(), options.upper_bound);
      if (above != durations.begin()) top = std::min(top, static_cast<std::size_t>(above - durations.begin()) - 1);
      if (lo >= durations.size()) {
        add(inf, "set-partitioning LP (Ipopt, Lagrangian dual)");
      } else {
        // Invariant: the optimum is at least durations[lo] (the cheap bounds, or a certificate at lo - 1).
        top = std::max(top, lo);
        while (lo < top) {
          const std::size_t mid = lo + (top - lo) / 2;
          if (certainly_infeasible(table, durations[mid]))
            lo = mid + 1;
          else
            top = mid;
        }
        add(durations[lo], "set-partitioning LP (Ipopt, Lagrangian dual)");
      }
    }
  }
  report.best = report.bounds.front();
  for (const LowerBound& b : report.bounds)
    if (b.value > report.best.value) report.best = b;
  return report;
}

}  // namespace rescueplan::exact
