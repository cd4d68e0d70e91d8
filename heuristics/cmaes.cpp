#include "heuristics/cmaes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

namespace rescueplan::heuristics {

std::string CmaesOptions::invalid_reason() const {
  if (lambda < 0) return fmt::format("lambda must be >= 0 (0: default), got {}", lambda);
  if (lambda == 1) return "lambda must be >= 2";
  if (mu < 0) return fmt::format("mu must be >= 0 (0: lambda / 2), got {}", mu);
  if (lambda > 0 && mu > lambda) return fmt::format("mu ({}) must not exceed lambda ({})", mu, lambda);
  if (max_evaluations < 0) return "max_evaluations must be >= 0 (0: default)";
  if (std::isnan(target_fitness)) return "target_fitness must not be NaN";
  if (!(tolfun >= 0.0)) return "tolfun must be >= 0";
  if (!(tolx >= 0.0)) return "tolx must be >= 0";
  if (!(max_condition > 1.0)) return "max_condition must be > 1";
  return "";
}

const char* to_string(CmaesStop stop) {
  switch (stop) {
    case CmaesStop::none: return "none";
    case CmaesStop::target_fitness: return "target_fitness";
    case CmaesStop::max_evaluations: return "max_evaluations";
    case CmaesStop::tolfun: return "tolfun";
    case CmaesStop::tolx: return "tolx";
    case CmaesStop::condition: return "condition";
    case CmaesStop::no_effect_axis: return "no_effect_axis";
    case CmaesStop::no_effect_coord: return "no_effect_coord";
  }
  return "none";
}

CmaEs::CmaEs(const Eigen::VectorXd& x0, double sigma0, const CmaesOptions& options, Rng& rng)
    : options_(options), rng_(rng.next()) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("CMA-ES: " + why);
  if (x0.size() == 0) throw std::invalid_argument("CMA-ES: empty initial point");
  if (!(sigma0 > 0.0) || !std::isfinite(sigma0)) throw std::invalid_argument("CMA-ES: sigma0 must be > 0");
  if (!x0.allFinite()) throw std::invalid_argument("CMA-ES: initial point not finite");

  n_ = static_cast<int>(x0.size());
  const double n = n_;
  lambda_ = options.lambda > 0 ? options.lambda : 4 + static_cast<int>(std::floor(3.0 * std::log(n)));
  mu_ = options.mu > 0 ? options.mu : lambda_ / 2;
  if (mu_ > lambda_) throw std::invalid_argument("CMA-ES: mu exceeds lambda");

  // Log weights w_i = ln(mu + 1/2) - ln(i), normalised to sum 1.
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log(mu_ + 0.5) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mueff_ = 1.0 / weights_.squaredNorm();

  cc_ = (4.0 + mueff_ / n) / (n + 4.0 + 2.0 * mueff_ / n);
  cs_ = (mueff_ + 2.0) / (n + mueff_ + 5.0);
  c1_ = 2.0 / ((n + 1.3) * (n + 1.3) + mueff_);
  cmu_ = std::min(1.0 - c1_, 2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((n + 2.0) * (n + 2.0) + mueff_));
  damps_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (n + 1.0)) - 1.0) + cs_;
  chin_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
  max_evaluations_ = options.max_evaluations > 0
                         ? options.max_evaluations
                         : static_cast<std::int64_t>(1000.0 * (n + 5.0) * (n + 5.0) / std::sqrt(lambda_));

  mean_ = x0;
  sigma_ = sigma0;
  C_ = Eigen::MatrixXd::Identity(n_, n_);
  B_ = Eigen::MatrixXd::Identity(n_, n_);
  D_ = Eigen::VectorXd::Ones(n_);
  inv_sqrt_C_ = Eigen::MatrixXd::Identity(n_, n_);
  pc_ = Eigen::VectorXd::Zero(n_);
  ps_ = Eigen::VectorXd::Zero(n_);
  best_x_ = x0;
}

const std::vector<Eigen::VectorXd>& CmaEs::ask() {
  if (stopped()) throw std::logic_error(fmt::format("CMA-ES: ask() after stop ({})", to_string(stop_)));
  if (pending_) return candidates_;
  candidates_.assign(lambda_, Eigen::VectorXd(n_));
  Eigen::VectorXd z(n_);
  for (auto& x : candidates_) {
    for (int i = 0; i < n_; ++i) z[i] = rng_.normal();
    x = mean_ + sigma_ * (B_ * D_.cwiseProduct(z));  // x ~ m + sigma N(0, C)
  }
  pending_ = true;
  return candidates_;
}

void CmaEs::tell(const std::vector<double>& fitness) {
  if (!pending_) throw std::logic_error("CMA-ES: tell() without a pending ask()");
  if (fitness.size() != candidates_.size())
    throw std::invalid_argument(fmt::format("CMA-ES: {} fitness values for {} candidates", fitness.size(), candidates_.size()));
  for (double f : fitness)
    if (std::isnan(f)) throw std::invalid_argument("CMA-ES: NaN fitness");
  pending_ = false;
  evaluations_ += lambda_;
  ++generation_;

  // Rank the candidates; a stable sort keeps ties in sampling order, so runs are reproducible.
  std::vector<int> order(lambda_);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return fitness[a] < fitness[b]; });
  std::vector<double> sorted(lambda_);
  for (int k = 0; k < lambda_; ++k) sorted[k] = fitness[order[k]];
  if (sorted[0] < best_f_) {
    best_f_ = sorted[0];
    best_x_ = candidates_[order[0]];
  }
  best_history_.push_back(sorted[0]);

  const double n = n_;
  const Eigen::VectorXd old_mean = mean_;
  // m <- sum_i w_i x_{i:lambda}
  mean_.setZero();
  for (int i = 0; i < mu_; ++i) mean_ += weights_[i] * candidates_[order[i]];
  const Eigen::VectorXd step = (mean_ - old_mean) / sigma_;

  // Cumulation: p_s <- (1 - c_s) p_s + sqrt(c_s (2 - c_s) mu_eff) C^{-1/2} (m - m_old) / sigma
  ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * mueff_) * (inv_sqrt_C_ * step);
  const double ps_norm = ps_.norm();
  const double hsig_denominator = std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * generation_));
  const bool hsig = ps_norm / hsig_denominator / chin_ < 1.4 + 2.0 / (n + 1.0);
  // p_c <- (1 - c_c) p_c + h_sig sqrt(c_c (2 - c_c) mu_eff) (m - m_old) / sigma
  pc_ = (1.0 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2.0 - cc_) * mueff_) : 0.0) * step;

  // C <- (1 - c1 - cmu) C + c1 (p_c p_c^T + (1 - h_sig) c_c (2 - c_c) C) + cmu sum_i w_i y_i y_i^T
  Eigen::MatrixXd y(n_, mu_);
  for (int i = 0; i < mu_; ++i) y.col(i) = (candidates_[order[i]] - old_mean) / sigma_;
  const double delta_hsig = hsig ? 0.0 : cc_ * (2.0 - cc_);
  C_ = (1.0 - c1_ - cmu_) * C_ + c1_ * (pc_ * pc_.transpose() + delta_hsig * C_) +
       cmu_ * y * weights_.asDiagonal() * y.transpose();

  // Step size by cumulative step-size adaptation: sigma <- sigma exp((c_s / d_s) (|p_s| / E|N(0,I)| - 1))
  sigma_ *= std::exp(std::min(1.0, (cs_ / damps_) * (ps_norm / chin_ - 1.0)));

  // Flat fitness: a quarter of the generation ties with the best, so the step carries no information.
  const int flat_index = static_cast<int>(std::ceil(0.1 + lambda_ / 4.0));
  if (options_.flat_fitness_escape && flat_index < lambda_ && sorted[0] == sorted[flat_index])
    sigma_ *= std::exp(0.2 + cs_ / damps_);

  // Eigendecomposition, lazily: O(n^3) only every 1 / ((c1 + cmu) n 10) generations.
  if (static_cast<double>(evaluations_ - eigen_evaluation_) > lambda_ / (c1_ + cmu_) / n / 10.0)
    update_eigensystem();

  check_stop(sorted);
}

void CmaEs::update_eigensystem() {
  eigen_evaluation_ = evaluations_;
  C_ = (C_ + C_.transpose()).eval() * 0.5;  // enforce symmetry against round-off
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(C_);
  if (solver.info() != Eigen::Success) {
    stop_ = CmaesStop::condition;
    return;
  }
  B_ = solver.eigenvectors();
  const Eigen::VectorXd eigenvalues = solver.eigenvalues().cwiseMax(0.0);
  D_ = eigenvalues.cwiseSqrt();
  const double min_d = D_.minCoeff();
  if (!(min_d > 0.0)) {
    stop_ = CmaesStop::condition;
    return;
  }
  inv_sqrt_C_ = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
}

void CmaEs::check_stop(const std::vector<double>& sorted) {
  if (stopped()) return;
  const double n = n_;
  if (best_f_ <= options_.target_fitness) {
    stop_ = CmaesStop::target_fitness;
    return;
  }
  if (evaluations_ >= max_evaluations_) {
    stop_ = CmaesStop::max_evaluations;
    return;
  }
  // TolFun: the best values of the last 10 + ceil(30 n / lambda) generations and all current values.
  const std::size_t history = 10 + static_cast<std::size_t>(std::ceil(30.0 * n / lambda_));
  if (best_history_.size() >= history) {
    const auto first = best_history_.end() - static_cast<std::ptrdiff_t>(history);
    const auto [lo, hi] = std::minmax_element(first, best_history_.end());
    const double range = std::max(*hi, sorted.back()) - std::min(*lo, sorted.front());
    if (range < options_.tolfun) {
      stop_ = CmaesStop::tolfun;
      return;
    }
  }
  // TolX: every coordinate's standard deviation and evolution path below tolx.
  bool small = true;
  for (int i = 0; i < n_ && small; ++i)
    small = sigma_ * std::max(std::abs(pc_[i]), std::sqrt(C_(i, i))) < options_.tolx;
  if (small) {
    stop_ = CmaesStop::tolx;
    return;
  }
  const double max_d = D_.maxCoeff(), min_d = D_.minCoeff();
  if ((max_d / min_d) * (max_d / min_d) > options_.max_condition) {
    stop_ = CmaesStop::condition;
    return;
  }
  // NoEffectAxis: one principal axis per generation, cyclically.
  const int axis = generation_ % n_;
  if (mean_ == mean_ + 0.1 * sigma_ * D_[axis] * B_.col(axis)) {
    stop_ = CmaesStop::no_effect_axis;
    return;
  }
  // NoEffectCoord
  for (int i = 0; i < n_; ++i)
    if (mean_[i] == mean_[i] + 0.2 * sigma_ * std::sqrt(C_(i, i))) {
      stop_ = CmaesStop::no_effect_coord;
      return;
    }
}

}  // namespace rescueplan::heuristics
