#include "smoothing/ipopt_cross_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "smoothing/cost_terms.h"
#include "smoothing/second_derivatives.h"
#include "smoothing/waypoint_problem.h"

namespace rescueplan::smoothing {
namespace {

using geometry::Point;
using Ipopt::Index;
using Ipopt::Number;

constexpr int kMaxResiduals = 2;
constexpr int kMaxVariables = 8;  // four waypoints

// One cost functor behind a uniform interface: values, Jacobian, and Hessian per residual.
class Term {
 public:
  virtual ~Term() = default;
  virtual int residuals() const = 0;
  virtual void values(const double* x, double* r) const = 0;
  virtual void first(const double* x, double* r, double* jacobian) const = 0;
  virtual void second(const double* x, double* r, double* jacobian, double* hessian) const = 0;
};

template <int Blocks, int Residuals, class Functor>
class TermOf final : public Term {
 public:
  explicit TermOf(Functor f) : derivatives_(std::move(f)) {}
  int residuals() const override { return Residuals; }
  void values(const double* x, double* r) const override { derivatives_.values(x, r); }
  void first(const double* x, double* r, double* jacobian) const override { derivatives_.first(x, r, jacobian); }
  void second(const double* x, double* r, double* jacobian, double* hessian) const override {
    derivatives_.second(x, r, jacobian, hessian);
  }

 private:
  detail::FunctorDerivatives<Functor, Blocks, Residuals> derivatives_;
};

template <int Blocks, int Residuals, class Functor>
std::unique_ptr<Term> term(Functor f) {
  return std::make_unique<TermOf<Blocks, Residuals, Functor>>(std::move(f));
}

// A term and the waypoints it reads, with where each pair of its free coordinates lands in the Hessian.
struct Block {
  std::unique_ptr<Term> term;
  std::vector<std::size_t> waypoints;
  std::vector<int> hessian_entry;  // (i, j) local coordinates -> entry of the lower triangle, or -1
  double start_multiplier = 0.0;   // constraints: the multiplier the penalty implies at the start
};

struct Buffers {
  double x[kMaxVariables], r[kMaxResiduals], jacobian[kMaxResiduals * kMaxVariables],
      hessian[kMaxResiduals * kMaxVariables * kMaxVariables];
};

class WaypointNlp final : public Ipopt::TNLP {
 public:
  WaypointNlp(const detail::WaypointProblem& problem, std::vector<Point> start, double clearance_weight,
              double curvature_weight)
      : problem_(problem), w_(std::move(start)) {
    const std::size_t n = w_.size();
    variable_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
      if (!problem_.fixed[i]) variable_[i] = static_cast<int>(free_count_++);
    for (std::size_t i = 1; i + 1 < n; ++i)
      add(objective_, term<3, 2>(terms::SecondDifference(std::sqrt(problem_.smoothness_weight))), {i - 1, i, i + 1});
    for (std::size_t i = 1; i < n; ++i)
      add(objective_, term<2, 2>(terms::SegmentVector(std::sqrt(problem_.length_weight))), {i - 1, i});
    for (std::size_t i = 0; i < n; ++i)
      if (!problem_.fixed[i])
        add(objective_, term<1, 2>(terms::ReferencePull(problem_.reference[i], std::sqrt(problem_.reference_weight))), {i});
    for (const detail::ClearanceTerm& t : problem_.point_terms)
      add(constraints_, term<1, 1>(terms::PointClearance(t.center, t.target, 1.0, false)), {t.index}, clearance_weight);
    for (const detail::ClearanceTerm& t : problem_.midpoint_terms)
      add(constraints_, term<2, 1>(terms::MidpointClearance(t.center, t.target, 1.0, false)), {t.index, t.index + 1},
          clearance_weight);
    const double r = problem_.curvature_radius;
    if (r > 0.0 && n >= 3) {
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const bool head = i == 0, tail = i + 2 == n;
        if (head && tail) continue;
        if (head) add(constraints_, term<3, 1>(terms::EndSegmentCurvature(r, 1.0, false)), {2, 1, 0}, curvature_weight);
        else if (tail)
          add(constraints_, term<3, 1>(terms::EndSegmentCurvature(r, 1.0, false)), {i - 1, i, i + 1}, curvature_weight);
        else
          add(constraints_, term<4, 1>(terms::SegmentCurvature(r, 1.0, false)), {i - 1, i, i + 1, i + 2}, curvature_weight);
      }
    }
    index_hessian(objective_);
    index_hessian(constraints_);
  }

  const std::vector<Point>& waypoints() const { return w_; }
  std::size_t constraint_count() const { return constraints_.size(); }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = static_cast<Index>(2 * free_count_);
    m = static_cast<Index>(constraints_.size());
    nnz_jac_g = 0;
    for (const Block& b : constraints_)
      for (std::size_t i : b.waypoints) nnz_jac_g += variable_[i] >= 0 ? 2 : 0;
    nnz_h_lag = static_cast<Index>(hessian_rows_.size());
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    std::fill(x_l, x_l + n, -1e19);
    std::fill(x_u, x_u + n, 1e19);
    std::fill(g_l, g_l + m, -1e19);
    std::fill(g_u, g_u + m, 0.0);
    return true;
  }
  bool get_starting_point(Index, bool init_x, Number* x, bool, Number*, Number*, Index m, bool init_lambda,
                          Number* lambda) override {
    if (init_x)
      for (std::size_t i = 0; i < w_.size(); ++i)
        if (variable_[i] >= 0) {
          x[2 * variable_[i]] = w_[i].x;
          x[2 * variable_[i] + 1] = w_[i].y;
        }
    if (init_lambda)
      for (Index j = 0; j < m; ++j) lambda[j] = constraints_[static_cast<std::size_t>(j)].start_multiplier;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    load(x);
    obj_value = 0.0;
    Buffers b;
    for (const Block& block : objective_) {
      gather(block, b.x);
      block.term->values(b.x, b.r);
      obj_value += 0.5 * (b.r[0] * b.r[0] + b.r[1] * b.r[1]);
    }
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    load(x);
    std::fill(grad_f, grad_f + n, 0.0);
    Buffers b;
    for (const Block& block : objective_) {
      gather(block, b.x);
      block.term->first(b.x, b.r, b.jacobian);
      const int vars = static_cast<int>(2 * block.waypoints.size());
      for (int i = 0; i < vars; ++i)
        if (const int v = variable_of(block, i); v >= 0)
          grad_f[v] += b.r[0] * b.jacobian[i] + b.r[1] * b.jacobian[vars + i];
    }
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    load(x);
    Buffers b;
    for (Index j = 0; j < m; ++j) {
      const Block& block = constraints_[static_cast<std::size_t>(j)];
      gather(block, b.x);
      block.term->values(b.x, &g[j]);
    }
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col, Number* values) override {
    Index at = 0;
    if (values == nullptr) {
      for (std::size_t j = 0; j < constraints_.size(); ++j)
        for (int i = 0; i < static_cast<int>(2 * constraints_[j].waypoints.size()); ++i)
          if (const int v = variable_of(constraints_[j], i); v >= 0) {
            i_row[at] = static_cast<Index>(j);
            j_col[at++] = v;
          }
      return true;
    }
    load(x);
    Buffers b;
    for (const Block& block : constraints_) {
      gather(block, b.x);
      block.term->first(b.x, b.r, b.jacobian);
      for (int i = 0; i < static_cast<int>(2 * block.waypoints.size()); ++i)
        if (variable_of(block, i) >= 0) values[at++] = b.jacobian[i];
    }
    return true;
  }
  // The Lagrangian's Hessian, lower triangle: obj_factor * sum over objective residuals of
  // (J_k J_k^T + r_k H_k), plus lambda_j H_j over the constraints.
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool, Index, Index* i_row,
              Index* j_col, Number* values) override {
    if (values == nullptr) {
      std::copy(hessian_rows_.begin(), hessian_rows_.end(), i_row);
      std::copy(hessian_cols_.begin(), hessian_cols_.end(), j_col);
      return true;
    }
    load(x);
    std::fill(values, values + hessian_rows_.size(), 0.0);
    Buffers b;
    for (const Block& block : objective_) accumulate_hessian(block, obj_factor, true, b, values);
    for (Index j = 0; j < m; ++j) accumulate_hessian(constraints_[static_cast<std::size_t>(j)], lambda[j], false, b, values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    load(x);
  }

 private:
  void add(std::vector<Block>& to, std::unique_ptr<Term> t, std::vector<std::size_t> waypoints, double weight = 0.0) {
    if (std::none_of(waypoints.begin(), waypoints.end(), [&](std::size_t i) { return variable_[i] >= 0; }))
      return;  // every waypoint fixed: nothing to optimise or constrain
    Block block{std::move(t), std::move(waypoints), {}, 0.0};
    if (weight > 0.0) {
      double x[kMaxVariables], g = 0.0;
      gather(block, x);
      block.term->values(x, &g);
      block.start_multiplier = weight * std::max(g, 0.0);  // d/dg of w/2 max(g, 0)^2
    }
    to.push_back(std::move(block));
  }
  int variable_of(const Block& block, int local) const {
    const int v = variable_[block.waypoints[static_cast<std::size_t>(local / 2)]];
    return v < 0 ? -1 : 2 * v + local % 2;
  }
  void index_hessian(std::vector<Block>& blocks) {
    for (Block& block : blocks) {
      const int vars = static_cast<int>(2 * block.waypoints.size());
      block.hessian_entry.assign(static_cast<std::size_t>(vars * vars), -1);
      for (int i = 0; i < vars; ++i)
        for (int j = 0; j < vars; ++j) {
          const int vi = variable_of(block, i), vj = variable_of(block, j);
          if (vi < 0 || vj < 0 || vi < vj) continue;
          const auto [it, inserted] = hessian_index_.try_emplace({vi, vj}, static_cast<int>(hessian_rows_.size()));
          if (inserted) {
            hessian_rows_.push_back(vi);
            hessian_cols_.push_back(vj);
          }
          block.hessian_entry[static_cast<std::size_t>(i * vars + j)] = it->second;
        }
    }
  }
  void accumulate_hessian(const Block& block, double factor, bool least_squares, Buffers& b, Number* values) const {
    if (factor == 0.0) return;
    gather(block, b.x);
    block.term->second(b.x, b.r, b.jacobian, b.hessian);
    const int vars = static_cast<int>(2 * block.waypoints.size());
    for (int i = 0; i < vars; ++i)
      for (int j = 0; j < vars; ++j) {
        const int entry = block.hessian_entry[static_cast<std::size_t>(i * vars + j)];
        if (entry < 0) continue;
        double h = 0.0;
        for (int k = 0; k < block.term->residuals(); ++k) {
          const double second = b.hessian[(k * vars + i) * vars + j];
          h += least_squares ? b.jacobian[k * vars + i] * b.jacobian[k * vars + j] + b.r[k] * second : second;
        }
        values[entry] += factor * h;
      }
  }
  void load(const Number* x) {
    for (std::size_t i = 0; i < w_.size(); ++i)
      if (variable_[i] >= 0) w_[i] = {x[2 * variable_[i]], x[2 * variable_[i] + 1]};
  }
  void gather(const Block& block, double* x) const {
    for (std::size_t k = 0; k < block.waypoints.size(); ++k) {
      x[2 * k] = w_[block.waypoints[k]].x;
      x[2 * k + 1] = w_[block.waypoints[k]].y;
    }
  }

  const detail::WaypointProblem& problem_;
  std::vector<Point> w_;
  std::vector<int> variable_;
  std::size_t free_count_ = 0;
  std::vector<Block> objective_, constraints_;
  std::map<std::pair<int, int>, int> hessian_index_;
  std::vector<Index> hessian_rows_, hessian_cols_;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const char* status_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "solved";
    case Ipopt::Solved_To_Acceptable_Level: return "acceptable";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction too small";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum iterations";
    case Ipopt::Restoration_Failed: return "restoration failed";
    case Ipopt::Error_In_Step_Computation: return "error in step computation";
    default: return "failed";
  }
}

}  // namespace

CrossCheckResult cross_check_with_ipopt(const SmoothingInput& input, const SmoothingOptions& options,
                                        const CrossCheckOptions& check) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  if (const std::string reason = input.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  if (const std::string reason = check.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  CrossCheckResult result;
  detail::WaypointProblem problem = detail::prepare_problem(input, options);
  std::vector<Point> w = problem.reference;
  auto start = std::chrono::steady_clock::now();
  const detail::CeresRun run = detail::solve_with_ceres(problem, w, input.blocking_discs, input.clearance_margin_m, options);
  result.ceres_time_s = seconds_since(start);
  result.ceres_objective = detail::base_objective(problem, w);
  result.ceres_waypoints = w;
  result.ceres_max_constraint_violation_m = std::max(run.violations.clearance_m, run.violations.curvature_m);

  // Two attempts from the same warm start (the Ceres waypoints and the multipliers its penalties imply):
  // the monotone barrier update, which on most routes converges in 1-5 iterations, with the restoration
  // phase cut short; then the adaptive update. On a route with a turning loop beside a disc (ugv-4 of
  // paper-15-turning) the monotone step computation broke down at mu = 1e-9 and the restoration phase ran
  // to max_iter for minutes, while the adaptive one converges in a few seconds; on another (ugv-5) the
  // adaptive one is the slow one.
  start = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<WaypointNlp> nlp;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  for (const bool adaptive : {false, true}) {
    nlp = new WaypointNlp(problem, w, run.clearance_weight, run.curvature_weight);
    result.constraints = static_cast<int>(nlp->constraint_count());
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    auto& o = *app->Options();
    o.SetIntegerValue("print_level", check.print_level);
    o.SetStringValue("sb", "yes");
    o.SetStringValue("hessian_approximation", check.exact_hessian ? "exact" : "limited-memory");
    // Pushed off the bounds only by a hair, with a barrier parameter small enough not to pull the iterate
    // back to the analytic centre.
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-9);
    o.SetNumericValue("warm_start_bound_frac", 1e-9);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
    o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
    o.SetNumericValue("mu_init", 1e-6);
    o.SetStringValue("mu_strategy", adaptive ? "adaptive" : "monotone");
    if (!adaptive) o.SetIntegerValue("max_resto_iter", 5);
    o.SetNumericValue("tol", check.tolerance);
    o.SetNumericValue("constr_viol_tol", check.constraint_tolerance_m);
    o.SetNumericValue("acceptable_tol", 100.0 * check.tolerance);
    o.SetIntegerValue("max_iter", check.max_iterations);
    if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
    status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
      result.ipopt_iterations += stats->IterationCount();
    result.ipopt_attempts = adaptive ? 2 : 1;
    if (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) break;
  }
  result.ipopt_time_s = seconds_since(start);
  result.ipopt_converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.ipopt_status = result.ipopt_converged ? status_name(status)
                                               : std::string(status_name(status)) + " (" + std::to_string(static_cast<int>(status)) + ")";
  result.ipopt_waypoints = nlp->waypoints();
  result.ipopt_objective = detail::base_objective(problem, result.ipopt_waypoints);
  for (std::size_t i = 0; i < w.size(); ++i)
    result.max_waypoint_difference_m = std::max(result.max_waypoint_difference_m, geometry::distance(w[i], result.ipopt_waypoints[i]));
  const detail::Violations v = detail::measure_violations(problem, result.ipopt_waypoints, input.blocking_discs, input.clearance_margin_m);
  result.ipopt_max_constraint_violation_m = std::max(v.clearance_m, v.curvature_m);
  return result;
}

}  // namespace rescueplan::smoothing
