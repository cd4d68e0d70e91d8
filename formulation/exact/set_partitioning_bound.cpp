#include "formulation/exact/set_partitioning_bound.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/exact/route_table.h"

namespace rescueplan::exact::detail {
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

// Set-partitioning rows: task i covered once (rows 0..n-1), at most min(count x sorties, n) routes of each
// type: a route is a sortie, and a vehicle may fly its type's sorties (deadlines and turnarounds relaxed).
ColumnLp partition_rows(const Instance& instance, const RouteTable& table) {
  ColumnLp lp;
  lp.row_lo.assign(table.num_tasks(), 1.0);
  lp.row_hi.assign(table.num_tasks(), 1.0);
  for (const TypeRoutes& type : table.types()) {
    const VehicleType& t = instance.vehicle_types()[type.type];
    lp.row_lo.push_back(-inf);
    lp.row_hi.push_back(std::min(static_cast<double>(t.count) * t.sorties, static_cast<double>(table.num_tasks())));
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
bool certainly_infeasible(const Instance& instance, const RouteTable& table, double limit) {
  ColumnLp lp = partition_rows(instance, table);
  add_routes(lp, table, limit, false);
  for (std::size_t t = 0; t < table.num_tasks(); ++t) {
    lp.rows_of.push_back({static_cast<int>(t)});
    lp.cost.push_back(1.0);
  }
  return solve_lagrangian(lp) > 0.0;
}

}  // namespace

double set_partitioning_bound(const Instance& instance, const TravelMatrices& travel, Objective objective, double cheap,
                              double upper_bound) {
  const RouteTable table(instance, travel);
  if (objective == Objective::distance) {
    ColumnLp lp = partition_rows(instance, table);
    add_routes(lp, table, inf, true);
    return solve_lagrangian(lp);
  } else {
    // The least route duration T whose LP relaxation is not certified infeasible; the optimum is itself a
    // route duration, so every value certified infeasible lifts the bound to the next duration.
    std::vector<double> durations;
    for (const TypeRoutes& type : table.types())
      for (std::size_t s = 1; s < type.duration_s.size(); ++s)
        if (type.duration_s[s] < inf) durations.push_back(type.duration_s[s]);
    std::sort(durations.begin(), durations.end());
    durations.erase(std::unique(durations.begin(), durations.end()), durations.end());
    // With one sortie per vehicle the optimum is a route duration, so it is at least the first duration
    // from `cheap` on. With several it is a sum of sorties and turnarounds, between route durations: the
    // bisection then starts at the shortest route.
    std::size_t lo = instance.has_multiple_sorties()
                         ? 0
                         : static_cast<std::size_t>(std::lower_bound(durations.begin(), durations.end(), cheap) -
                                                    durations.begin());
    std::size_t top = durations.empty() ? 0 : durations.size() - 1;
    const auto above = std::upper_bound(durations.begin(), durations.end(), upper_bound);
    if (above != durations.begin()) top = std::min(top, static_cast<std::size_t>(above - durations.begin()) - 1);
    if (lo >= durations.size()) {
      return inf;
    } else {
      // Invariant: the optimum is at least durations[lo] (the cheap bounds, or a certificate at lo - 1).
      top = std::max(top, lo);
      while (lo < top) {
        const std::size_t mid = lo + (top - lo) / 2;
        if (certainly_infeasible(instance, table, durations[mid]))
          lo = mid + 1;
        else
          top = mid;
      }
      // Lowered by 1e-12 relative: the evaluator times a route leg by leg (formulation/sortie_schedule.h),
      // which may round above the table's length / speed + service.
      return durations[lo] * (1.0 - 1e-12);
    }
  }
}

}  // namespace rescueplan::exact::detail
