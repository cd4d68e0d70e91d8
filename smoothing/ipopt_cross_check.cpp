#include "smoothing/ipopt_cross_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <ceres/ceres.h>

#include "smoothing/cost_terms.h"
#include "smoothing/waypoint_problem.h"

namespace rescueplan::smoothing {
namespace {

using geometry::Point;
using Ipopt::Index;
using Ipopt::Number;

// One residual block: a cost function and the waypoints it reads.
struct Block {
  std::unique_ptr<ceres::CostFunction> function;
  std::vector<std::size_t> waypoints;
};

class WaypointNlp final : public Ipopt::TNLP {
 public:
  WaypointNlp(const detail::WaypointProblem& problem, std::vector<Point> start) : problem_(problem), w_(std::move(start)) {
    const std::size_t n = w_.size();
    variable_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
      if (!problem_.fixed[i]) variable_[i] = static_cast<int>(free_count_++);
    for (std::size_t i = 1; i + 1 < n; ++i)
      objective_.push_back({std::unique_ptr<ceres::CostFunction>(terms::SecondDifference::Create(problem_.smoothness_weight)), {i - 1, i, i + 1}});
    for (std::size_t i = 1; i < n; ++i)
      objective_.push_back({std::unique_ptr<ceres::CostFunction>(terms::SegmentVector::Create(problem_.length_weight)), {i - 1, i}});
    for (std::size_t i = 0; i < n; ++i)
      if (!problem_.fixed[i])
        objective_.push_back({std::unique_ptr<ceres::CostFunction>(terms::ReferencePull::Create(problem_.reference[i], problem_.reference_weight)), {i}});
    for (const detail::ClearanceTerm& t : problem_.point_terms)
      add_constraint(terms::PointClearance::Create(t.center, t.target, 1.0, false), {t.index});
    for (const detail::ClearanceTerm& t : problem_.midpoint_terms)
      add_constraint(terms::MidpointClearance::Create(t.center, t.target, 1.0, false), {t.index, t.index + 1});
    const double r = problem_.curvature_radius;
    if (r > 0.0 && n >= 3) {
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const bool head = i == 0, tail = i + 2 == n;
        if (head && tail) continue;
        if (head) add_constraint(terms::EndSegmentCurvature::Create(r, 1.0, false), {2, 1, 0});
        else if (tail) add_constraint(terms::EndSegmentCurvature::Create(r, 1.0, false), {i - 1, i, i + 1});
        else add_constraint(terms::SegmentCurvature::Create(r, 1.0, false), {i - 1, i, i + 1, i + 2});
      }
    }
  }

  const std::vector<Point>& waypoints() const { return w_; }
  double objective() const { return objective_value_; }
  Ipopt::SolverReturn status() const { return status_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = static_cast<Index>(2 * free_count_);
    m = static_cast<Index>(constraints_.size());
    nnz_jac_g = 0;
    for (const Block& b : constraints_)
      for (std::size_t i : b.waypoints) nnz_jac_g += variable_[i] >= 0 ? 2 : 0;
    nnz_h_lag = 0;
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
  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u, Index m, bool init_lambda,
                          Number* lambda) override {
    if (init_x)
      for (std::size_t i = 0; i < w_.size(); ++i)
        if (variable_[i] >= 0) {
          x[2 * variable_[i]] = w_[i].x;
          x[2 * variable_[i] + 1] = w_[i].y;
        }
    (void)z_l;
    (void)z_u;
    (void)init_z;
    if (init_lambda) std::fill(lambda, lambda + m, 0.0);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    load(x);
    obj_value = 0.0;
    for (const Block& b : objective_) {
      double r[2];
      evaluate(b, r, nullptr);
      obj_value += 0.5 * (r[0] * r[0] + r[1] * r[1]);
    }
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    load(x);
    std::fill(grad_f, grad_f + n, 0.0);
    for (const Block& b : objective_) {
      double r[2], jac[4][4];  // at most 3 blocks, 2 residuals x 2 coordinates
      double* jacobians[4] = {jac[0], jac[1], jac[2], jac[3]};
      evaluate(b, r, jacobians);
      for (std::size_t k = 0; k < b.waypoints.size(); ++k) {
        const int v = variable_[b.waypoints[k]];
        if (v < 0) continue;
        for (int c = 0; c < 2; ++c) grad_f[2 * v + c] += r[0] * jac[k][0 * 2 + c] + r[1] * jac[k][1 * 2 + c];
      }
    }
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    load(x);
    for (Index j = 0; j < m; ++j) evaluate(constraints_[static_cast<std::size_t>(j)], &g[j], nullptr);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col, Number* values) override {
    Index at = 0;
    if (values == nullptr) {
      for (std::size_t j = 0; j < constraints_.size(); ++j)
        for (std::size_t i : constraints_[j].waypoints)
          if (const int v = variable_[i]; v >= 0)
            for (int c = 0; c < 2; ++c) {
              i_row[at] = static_cast<Index>(j);
              j_col[at++] = 2 * v + c;
            }
      return true;
    }
    load(x);
    for (const Block& b : constraints_) {
      double g, jac[4][2];
      double* jacobians[4] = {jac[0], jac[1], jac[2], jac[3]};
      evaluate(b, &g, jacobians);
      for (std::size_t k = 0; k < b.waypoints.size(); ++k)
        if (variable_[b.waypoints[k]] >= 0)
          for (int c = 0; c < 2; ++c) values[at++] = jac[k][c];
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    load(x);
    objective_value_ = obj_value;
  }

 private:
  void add_constraint(ceres::CostFunction* f, std::vector<std::size_t> waypoints) {
    for (std::size_t i : waypoints)
      if (variable_[i] >= 0) {
        constraints_.push_back({std::unique_ptr<ceres::CostFunction>(f), std::move(waypoints)});
        return;
      }
    delete f;  // every waypoint fixed: nothing to constrain
  }
  void load(const Number* x) {
    for (std::size_t i = 0; i < w_.size(); ++i)
      if (variable_[i] >= 0) w_[i] = {x[2 * variable_[i]], x[2 * variable_[i] + 1]};
  }
  void evaluate(const Block& b, double* residuals, double** jacobians) const {
    double params[4][2];
    const double* ptrs[4];
    for (std::size_t k = 0; k < b.waypoints.size(); ++k) {
      params[k][0] = w_[b.waypoints[k]].x;
      params[k][1] = w_[b.waypoints[k]].y;
      ptrs[k] = params[k];
    }
    b.function->Evaluate(ptrs, residuals, jacobians);
  }

  const detail::WaypointProblem& problem_;
  std::vector<Point> w_;
  std::vector<int> variable_;
  std::size_t free_count_ = 0;
  std::vector<Block> objective_, constraints_;
  double objective_value_ = 0.0;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string CrossCheckResult::BriefReport() const {
  std::ostringstream out;
  out << "Cross-check: Ceres " << ceres_objective << " in " << ceres_time_s << " s, Ipopt " << ipopt_objective << " in "
      << ipopt_time_s << " s (" << ipopt_status << ", " << ipopt_iterations << " iterations), largest waypoint difference "
      << max_waypoint_difference_m << " m, Ipopt violation " << ipopt_max_constraint_violation_m << " m";
  return out.str();
}

CrossCheckResult cross_check_with_ipopt(const SmoothingInput& input, const SmoothingOptions& options) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  if (const std::string reason = input.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  CrossCheckResult result;
  detail::WaypointProblem problem = detail::prepare_problem(input, options);
  std::vector<Point> w = problem.reference;
  auto start = std::chrono::steady_clock::now();
  detail::solve_with_ceres(problem, w, input.blocking_discs, input.clearance_margin_m, options);
  result.ceres_time_s = seconds_since(start);
  result.ceres_objective = detail::base_objective(problem, w);
  result.ceres_waypoints = w;

  Ipopt::SmartPtr<WaypointNlp> nlp = new WaypointNlp(problem, w);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("warm_start_init_point", "yes");
  app->Options()->SetNumericValue("mu_init", 1e-4);
  app->Options()->SetNumericValue("tol", 1e-10);
  app->Options()->SetNumericValue("acceptable_tol", 1e-8);
  app->Options()->SetIntegerValue("max_iter", 3000);
  start = std::chrono::steady_clock::now();
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  result.ipopt_time_s = seconds_since(start);
  result.ipopt_converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.ipopt_status = result.ipopt_converged ? (status == Ipopt::Solve_Succeeded ? "solved" : "acceptable")
                                               : "failed (" + std::to_string(static_cast<int>(status)) + ")";
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    result.ipopt_iterations = stats->IterationCount();
  result.ipopt_waypoints = nlp->waypoints();
  result.ipopt_objective = detail::base_objective(problem, result.ipopt_waypoints);
  for (std::size_t i = 0; i < w.size(); ++i)
    result.max_waypoint_difference_m = std::max(result.max_waypoint_difference_m, geometry::distance(w[i], result.ipopt_waypoints[i]));
  const detail::Violations v = detail::measure_violations(problem, result.ipopt_waypoints, input.blocking_discs, input.clearance_margin_m);
  result.ipopt_max_constraint_violation_m = std::max(v.clearance_m, v.curvature_m);
  return result;
}

}  // namespace rescueplan::smoothing
