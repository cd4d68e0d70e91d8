// CMA-ES alone, on the classic test functions, before it touches routes. Reference evaluation counts
// (Hansen's purecma/pycma, 10-D, default lambda = 10, to f <= 1e-10): sphere ~1,800, ellipsoid (condition
// 1e6) ~6,300, Rosenbrock ~6,500. Seeds are fixed, so these tests cannot flake.
#include "heuristics/cmaes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include <gtest/gtest.h>

namespace rescueplan::heuristics {
namespace {

using Function = std::function<double(const Eigen::VectorXd&)>;

double sphere(const Eigen::VectorXd& x) { return x.squaredNorm(); }

double ellipsoid(const Eigen::VectorXd& x) {
  const double n = static_cast<double>(x.size());
  double f = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) f += std::pow(1e6, static_cast<double>(i) / (n - 1.0)) * x[i] * x[i];
  return f;
}

double rosenbrock(const Eigen::VectorXd& x) {
  double f = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    f += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
  return f;
}

struct CmaesRun {
  double best = 0.0;
  std::int64_t evaluations = 0;
  CmaesStop stop = CmaesStop::none;
};

CmaesRun minimise(const Function& f, const Eigen::VectorXd& x0, double sigma0, std::uint64_t seed) {
  Rng rng(seed);
  CmaesOptions options;
  options.target_fitness = 1e-10;
  CmaEs es(x0, sigma0, options, rng);
  while (!es.stopped()) {
    const auto& xs = es.ask();
    std::vector<double> values;
    for (const auto& x : xs) values.push_back(f(x));
    es.tell(values);
  }
  return {es.best_fitness(), es.evaluations(), es.stop_reason()};
}

// Over five fixed seeds: every run reaches 1e-10 and the median count is within a factor 1.5 of the reference.
void expect_converges(const Function& f, const Eigen::VectorXd& x0, double sigma0, double reference) {
  std::vector<std::int64_t> counts;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CmaesRun run = minimise(f, x0, sigma0, seed);
    EXPECT_LE(run.best, 1e-10) << "seed " << seed << " stopped by " << to_string(run.stop);
    EXPECT_EQ(run.stop, CmaesStop::target_fitness) << "seed " << seed;
    counts.push_back(run.evaluations);
  }
  std::sort(counts.begin(), counts.end());
  const double median = static_cast<double>(counts[2]);
  ::testing::Test::RecordProperty("median_evaluations", std::to_string(counts[2]));
  EXPECT_LE(median, 1.5 * reference) << "median evaluations " << median;
  std::printf("median evaluations %g (reference %g)\n", median, reference);
  EXPECT_GE(median, reference / 1.5) << "median evaluations " << median;
}

TEST(Cmaes, SphereTenDimensions) { expect_converges(sphere, Eigen::VectorXd::Constant(10, 1.0), 0.5, 1800); }

TEST(Cmaes, EllipsoidConditionMillion) { expect_converges(ellipsoid, Eigen::VectorXd::Constant(10, 1.0), 0.5, 6300); }

TEST(Cmaes, RosenbrockTenDimensions) { expect_converges(rosenbrock, Eigen::VectorXd::Zero(10), 0.5, 6500); }

TEST(Cmaes, DefaultPopulationFollowsTheFormula) {
  Rng rng(1);
  CmaEs es(Eigen::VectorXd::Zero(10), 1.0, {}, rng);
  EXPECT_EQ(es.lambda(), 4 + static_cast<int>(std::floor(3.0 * std::log(10.0))));  // 10
  EXPECT_EQ(es.mu(), 5);
  EXPECT_NEAR(es.weights().sum(), 1.0, 1e-12);
  for (int i = 1; i < es.mu(); ++i) EXPECT_LT(es.weights()[i], es.weights()[i - 1]);
}

TEST(Cmaes, AskTellContract) {
  Rng rng(3);
  CmaEs es(Eigen::VectorXd::Zero(4), 1.0, {}, rng);
  EXPECT_THROW(es.tell({}), std::logic_error);  // nothing asked yet
  const auto first = es.ask();
  ASSERT_EQ(static_cast<int>(first.size()), es.lambda());
  EXPECT_EQ(es.ask(), first);  // asking again without telling gives the same candidates
  EXPECT_THROW(es.tell(std::vector<double>(first.size() - 1, 0.0)), std::invalid_argument);
  std::vector<double> with_nan(first.size(), 1.0);
  with_nan[0] = std::nan("");
  EXPECT_THROW(es.tell(with_nan), std::invalid_argument);
  std::vector<double> values;
  for (const auto& x : first) values.push_back(sphere(x));
  es.tell(values);
  EXPECT_EQ(es.evaluations(), es.lambda());
  EXPECT_EQ(es.generation(), 1);
  EXPECT_THROW(es.tell(values), std::logic_error);  // told twice
  EXPECT_NE(es.ask(), first);                       // a new generation
}

TEST(Cmaes, StopsOnMaxEvaluationsAndRefusesToAsk) {
  Rng rng(4);
  CmaesOptions options;
  options.max_evaluations = 50;
  CmaEs es(Eigen::VectorXd::Constant(3, 5.0), 1.0, options, rng);
  while (!es.stopped()) {
    std::vector<double> values;
    for (const auto& x : es.ask()) values.push_back(sphere(x));
    es.tell(values);
  }
  EXPECT_EQ(es.stop_reason(), CmaesStop::max_evaluations);
  EXPECT_GE(es.evaluations(), 50);
  EXPECT_THROW(es.ask(), std::logic_error);
}

TEST(Cmaes, StopsByTolFunOnAConstantFunction) {
  Rng rng(5);
  CmaesOptions options;
  options.flat_fitness_escape = false;
  CmaEs es(Eigen::VectorXd::Zero(3), 1.0, options, rng);
  while (!es.stopped()) es.tell(std::vector<double>(es.ask().size(), 7.0));
  EXPECT_EQ(es.stop_reason(), CmaesStop::tolfun);
}

TEST(Cmaes, SameSeedSameRunBitForBit) {
  const CmaesRun a = minimise(rosenbrock, Eigen::VectorXd::Zero(10), 0.5, 42);
  const CmaesRun b = minimise(rosenbrock, Eigen::VectorXd::Zero(10), 0.5, 42);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.best, b.best);  // exact equality on purpose
}

TEST(Cmaes, InvalidOptionsAreNamed) {
  CmaesOptions options;
  EXPECT_EQ(options.invalid_reason(), "");
  options.lambda = 1;
  EXPECT_NE(options.invalid_reason(), "");
  Rng rng(1);
  EXPECT_THROW(CmaEs(Eigen::VectorXd::Zero(2), 1.0, options, rng), std::invalid_argument);
  EXPECT_THROW(CmaEs(Eigen::VectorXd::Zero(2), 0.0, {}, rng), std::invalid_argument);
  EXPECT_THROW(CmaEs(Eigen::VectorXd(), 1.0, {}, rng), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::heuristics
