#pragma once
// Internal: exact first and second derivatives of a cost functor (cost_terms.h) over its waypoints, by
// forward-mode automatic differentiation with Ceres' Jet nested in a Jet. The Ipopt cross-check uses them
// for its objective gradient, constraint Jacobian and exact Lagrangian Hessian, so Ipopt sees exactly the
// formulas Ceres optimises.

#include <cstddef>
#include <utility>

#include <ceres/jet.h>

namespace rescueplan::smoothing::detail {

// A functor reading `Blocks` waypoints (two doubles each) and writing `Residuals` residuals.
template <class Functor, int Blocks, int Residuals>
class FunctorDerivatives {
 public:
  static constexpr int kVariables = 2 * Blocks;

  explicit FunctorDerivatives(Functor functor) : functor_(std::move(functor)) {}

  // x: the waypoints' coordinates, x0 y0 x1 y1 ...; values: one per residual.
  void values(const double* x, double* values) const { run<double>(x, values); }

  // jacobian[r * kVariables + i] = d residual_r / d x_i.
  void first(const double* x, double* values, double* jacobian) const {
    using J = ceres::Jet<double, kVariables>;
    J p[kVariables], r[Residuals];
    for (int i = 0; i < kVariables; ++i) p[i] = J(x[i], i);
    call(p, r);
    for (int k = 0; k < Residuals; ++k) {
      values[k] = r[k].a;
      for (int i = 0; i < kVariables; ++i) jacobian[k * kVariables + i] = r[k].v[i];
    }
  }

  // Also hessian[(r * kVariables + i) * kVariables + j] = d^2 residual_r / d x_i d x_j.
  void second(const double* x, double* values, double* jacobian, double* hessian) const {
    using J1 = ceres::Jet<double, kVariables>;
    using J2 = ceres::Jet<J1, kVariables>;
    J2 p[kVariables], r[Residuals];
    for (int i = 0; i < kVariables; ++i) p[i] = J2(J1(x[i], i), i);
    call(p, r);
    for (int k = 0; k < Residuals; ++k) {
      values[k] = r[k].a.a;
      for (int i = 0; i < kVariables; ++i) {
        jacobian[k * kVariables + i] = r[k].a.v[i];
        for (int j = 0; j < kVariables; ++j) hessian[(k * kVariables + i) * kVariables + j] = r[k].v[i].v[j];
      }
    }
  }

 private:
  template <typename T>
  void run(const double* x, double* out) const {
    T p[kVariables], r[Residuals];
    for (int i = 0; i < kVariables; ++i) p[i] = T(x[i]);
    call(p, r);
    for (int k = 0; k < Residuals; ++k) out[k] = r[k];
  }
  template <typename T>
  void call(const T* p, T* r) const {
    [&]<std::size_t... B>(std::index_sequence<B...>) { functor_((p + 2 * B)..., r); }(std::make_index_sequence<Blocks>{});
  }

  Functor functor_;
};

}  // namespace rescueplan::smoothing::detail
