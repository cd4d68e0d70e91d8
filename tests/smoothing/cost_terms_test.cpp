// Derivative checks of the internal cost terms: autodiff against numeric differentiation (GradientChecker).
#include "smoothing/cost_terms.h"
#include "smoothing/second_derivatives.h"

#include <memory>
#include <vector>

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

namespace rescueplan::smoothing::terms {
namespace {

void expect_gradients_match(const ceres::CostFunction* function, std::vector<std::vector<double>> blocks) {
  ceres::NumericDiffOptions numeric;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(function, no_manifolds, numeric);
  std::vector<double*> parameters;
  for (auto& b : blocks) parameters.push_back(b.data());
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(parameters.data(), 1e-6, &results)) << results.error_log;
}

// Central differences, step h, against the autodiff Jacobian (one residual). Used for the curvature terms,
// where GradientChecker's Ridders steps (starting at 1e-2 relative) disagree at the 1e-4 level while a
// plain central difference agrees with autodiff to 1e-8.
void expect_matches_central_differences(const ceres::CostFunction* function, std::vector<std::vector<double>> blocks) {
  const std::size_t count = blocks.size();
  std::vector<const double*> params;
  for (auto& b : blocks) params.push_back(b.data());
  std::vector<std::vector<double>> jac(count, std::vector<double>(2));
  std::vector<double*> jacobians;
  for (auto& j : jac) jacobians.push_back(j.data());
  double r = 0.0;
  ASSERT_TRUE(function->Evaluate(params.data(), &r, jacobians.data()));
  const double h = 1e-6;
  for (std::size_t k = 0; k < count; ++k)
    for (int c = 0; c < 2; ++c) {
      const double keep = blocks[k][static_cast<std::size_t>(c)];
      double plus = 0.0, minus = 0.0;
      blocks[k][static_cast<std::size_t>(c)] = keep + h;
      function->Evaluate(params.data(), &plus, nullptr);
      blocks[k][static_cast<std::size_t>(c)] = keep - h;
      function->Evaluate(params.data(), &minus, nullptr);
      blocks[k][static_cast<std::size_t>(c)] = keep;
      EXPECT_NEAR(jac[k][static_cast<std::size_t>(c)], (plus - minus) / (2.0 * h), 1e-6) << "block " << k << " coordinate " << c;
    }
}

TEST(CostTerms, SmoothnessAndLengthAndReference) {
  std::unique_ptr<ceres::CostFunction> a(SecondDifference::Create(2.0));
  expect_gradients_match(a.get(), {{0, 0}, {1, 0.3}, {2, -0.1}});
  std::unique_ptr<ceres::CostFunction> b(SegmentVector::Create(0.5));
  expect_gradients_match(b.get(), {{0, 0}, {1, 2}});
  std::unique_ptr<ceres::CostFunction> c(ReferencePull::Create({1, 1}, 0.1));
  expect_gradients_match(c.get(), {{0.5, 2}});
}

TEST(CostTerms, ClearanceInsideMargin) {
  std::unique_ptr<ceres::CostFunction> p(PointClearance::Create({0, 0}, 5.0, 10.0, true));
  expect_gradients_match(p.get(), {{2.0, 1.5}});
  std::unique_ptr<ceres::CostFunction> m(MidpointClearance::Create({0, 0}, 5.0, 10.0, true));
  expect_gradients_match(m.get(), {{1.0, 2.0}, {3.0, -1.0}});
}

TEST(CostTerms, CurvatureAtModerateAndNearReversedTurns) {
  std::unique_ptr<ceres::CostFunction> f(SegmentCurvature::Create(20.0, 1.0, false));
  expect_matches_central_differences(f.get(), {{0, 0}, {5, 0}, {9, 3}, {11, 8}});
  expect_matches_central_differences(f.get(), {{0, 0}, {5, 0}, {9, -3}, {11, 8}});  // an S-bend
  std::unique_ptr<ceres::CostFunction> e(EndSegmentCurvature::Create(20.0, 1.0, false));
  expect_matches_central_differences(e.get(), {{0, 0}, {5, 0}, {9, 3}});
  // Beyond the cap (turn of about 170 degrees): the linear extension keeps derivatives finite and right.
  expect_matches_central_differences(e.get(), {{0, 0}, {5, 0}, {0.1, 0.8}});
  // The penalty form inside its active region matches too.
  std::unique_ptr<ceres::CostFunction> p(SegmentCurvature::Create(20.0, 4.0, true));
  expect_matches_central_differences(p.get(), {{0, 0}, {5, 0}, {9, 3}, {11, 8}});
}

TEST(CostTerms, HingeIsZeroWhenSatisfied) {
  std::unique_ptr<ceres::CostFunction> p(PointClearance::Create({0, 0}, 5.0, 10.0, true));
  const double x[2] = {6.0, 0.0};
  const double* params[1] = {x};
  double r = -1.0;
  ASSERT_TRUE(p->Evaluate(params, &r, nullptr));
  EXPECT_EQ(r, 0.0);
}

// The nested-Jet Hessian (the Ipopt cross-check's exact Hessian) against central differences of the
// nested-Jet gradient, and its gradient against the plain autodiff one.
template <class Functor, int Blocks>
void expect_hessian_matches_differences(const Functor& f, std::vector<double> x) {
  constexpr int n = 2 * Blocks;
  const detail::FunctorDerivatives<Functor, Blocks, 1> d(f);
  double value = 0.0, gradient[n], hessian[n * n], first_value = 0.0, first_gradient[n];
  d.second(x.data(), &value, gradient, hessian);
  d.first(x.data(), &first_value, first_gradient);
  EXPECT_EQ(value, first_value);
  const double h = 1e-6;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(gradient[i], first_gradient[i], 1e-12);
    const double keep = x[static_cast<std::size_t>(i)];
    double plus[n], minus[n], ignored = 0.0;
    x[static_cast<std::size_t>(i)] = keep + h;
    d.first(x.data(), &ignored, plus);
    x[static_cast<std::size_t>(i)] = keep - h;
    d.first(x.data(), &ignored, minus);
    x[static_cast<std::size_t>(i)] = keep;
    for (int j = 0; j < n; ++j) {
      EXPECT_NEAR(hessian[i * n + j], (plus[j] - minus[j]) / (2.0 * h), 1e-5) << i << ", " << j;
      EXPECT_NEAR(hessian[i * n + j], hessian[j * n + i], 1e-12) << i << ", " << j;
    }
  }
}

TEST(CostTerms, NestedJetHessiansMatchDifferencesOfTheGradient) {
  expect_hessian_matches_differences<SegmentCurvature, 4>(SegmentCurvature(20.0, 1.0, false), {0, 0, 5, 0, 9, 3, 11, 8});
  expect_hessian_matches_differences<SegmentCurvature, 4>(SegmentCurvature(20.0, 1.0, false), {0, 0, 5, 0, 9, -3, 11, 8});
  expect_hessian_matches_differences<EndSegmentCurvature, 3>(EndSegmentCurvature(20.0, 1.0, false), {0, 0, 5, 0, 0.1, 0.8});
  expect_hessian_matches_differences<PointClearance, 1>(PointClearance({0, 0}, 5.0, 1.0, false), {2.0, 1.5});
  expect_hessian_matches_differences<MidpointClearance, 2>(MidpointClearance({0, 0}, 5.0, 1.0, false), {1, 2, 3, -1});
}

}  // namespace
}  // namespace rescueplan::smoothing::terms
