#pragma once
// CMA-ES (Hansen's (mu/mu_w, lambda)-CMA-ES with cumulative step-size adaptation, rank-one and rank-mu
// covariance updates) behind an ask/tell interface, libcmaes style:
//
//   CmaEs es(x0, sigma0, options, rng);
//   while (!es.stopped()) {
//     const auto& xs = es.ask();
//     std::vector<double> f(xs.size());
//     for (std::size_t k = 0; k < xs.size(); ++k) f[k] = objective(xs[k]);
//     es.tell(f);
//   }
//
// The optimiser minimises; it knows nothing of what the vectors mean (decoding lives with the caller).
// Formulas and default constants follow Hansen, "The CMA Evolution Strategy: A Tutorial" (2016), Table 1.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/random.h"

namespace rescueplan::heuristics {

struct CmaesOptions {
  int lambda = 0;                   // population size; 0: 4 + floor(3 ln n)
  int mu = 0;                       // parents; 0: lambda / 2
  std::int64_t max_evaluations = 0;  // 0: 1000 (n + 5)^2 / sqrt(lambda), as in pycma
  double target_fitness = -std::numeric_limits<double>::infinity();  // stop once the best f <= this
  double tolfun = 1e-11;    // stop when the best values of recent generations and the current ones span < tolfun
  double tolx = 1e-11;      // stop when sigma * max(|p_c|, sqrt(diag C)) < tolx in every coordinate
  double max_condition = 1e14;  // stop when cond(C) exceeds this
  bool flat_fitness_escape = true;  // when a quarter of a generation ties with the best, enlarge sigma

  // Empty when valid, else what is wrong.
  std::string invalid_reason() const;
};

enum class CmaesStop {
  none,
  target_fitness,
  max_evaluations,
  tolfun,
  tolx,
  condition,        // cond(C) > max_condition
  no_effect_axis,   // adding 0.1 sigma along a principal axis leaves the mean unchanged
  no_effect_coord,  // adding 0.2 sigma sqrt(C_ii) to a coordinate leaves the mean unchanged
};

const char* to_string(CmaesStop stop);

class CmaEs {
 public:
  // x0: initial mean, sigma0 > 0: initial step size. Draws one number from `rng` to seed its own generator,
  // so a run depends only on the caller's generator state, never on the clock. Throws std::invalid_argument
  // for invalid options, an empty x0 or sigma0 <= 0.
  CmaEs(const Eigen::VectorXd& x0, double sigma0, const CmaesOptions& options, Rng& rng);

  // lambda candidates of the current generation. Calling ask() twice without tell() returns the same ones.
  // Throws std::logic_error once stopped().
  const std::vector<Eigen::VectorXd>& ask();
  // One fitness per candidate of the last ask(), in the same order (lower is better). Throws
  // std::logic_error without a pending ask(), std::invalid_argument for a wrong count or a NaN.
  void tell(const std::vector<double>& fitness);

  bool stopped() const { return stop_ != CmaesStop::none; }
  CmaesStop stop_reason() const { return stop_; }

  int dimension() const { return n_; }
  int lambda() const { return lambda_; }
  int mu() const { return mu_; }
  std::int64_t evaluations() const { return evaluations_; }
  int generation() const { return generation_; }
  double sigma() const { return sigma_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& covariance() const { return C_; }
  // Best candidate told so far and its fitness (+infinity before the first tell()).
  const Eigen::VectorXd& best_x() const { return best_x_; }
  double best_fitness() const { return best_f_; }
  const Eigen::VectorXd& weights() const { return weights_; }

 private:
  void update_eigensystem();
  void check_stop(const std::vector<double>& sorted_fitness);

  CmaesOptions options_;
  Rng rng_;
  int n_ = 0;
  int lambda_ = 0;
  int mu_ = 0;
  Eigen::VectorXd weights_;
  double mueff_ = 0.0, cc_ = 0.0, cs_ = 0.0, c1_ = 0.0, cmu_ = 0.0, damps_ = 0.0, chin_ = 0.0;
  std::int64_t max_evaluations_ = 0;

  Eigen::VectorXd mean_;
  double sigma_ = 0.0;
  Eigen::MatrixXd C_, B_;
  Eigen::VectorXd D_;  // square roots of the eigenvalues of C
  Eigen::MatrixXd inv_sqrt_C_;
  Eigen::VectorXd pc_, ps_;
  std::int64_t eigen_evaluation_ = 0;

  std::vector<Eigen::VectorXd> candidates_;
  bool pending_ = false;
  std::vector<double> best_history_;  // best fitness of each generation
  std::int64_t evaluations_ = 0;
  int generation_ = 0;
  Eigen::VectorXd best_x_;
  double best_f_ = std::numeric_limits<double>::infinity();
  CmaesStop stop_ = CmaesStop::none;
};

}  // namespace rescueplan::heuristics
