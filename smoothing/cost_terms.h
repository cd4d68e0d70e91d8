#pragma once
// Internal: the smoother's cost terms as Ceres autodiff functors (each waypoint is a parameter block of two
// doubles, x and y, in metres). Included by the smoothing sources and tests only; the public headers
// (smoother.h, ipopt_cross_check.h, speed_profile.h) do not see Ceres.
//
// Constraint-type terms compute g(x), satisfied when g <= 0, in metres. Created with `hinge` they give the
// penalty residual sqrt(w) * max(g, 0) for Ceres; without it the raw g for the Ipopt constraint rows, so both
// solvers share one formula.

#include <cmath>

#include <ceres/ceres.h>

#include "geometry/point.h"

namespace rescueplan::smoothing::terms {

// A constant of the functors' scalar type: T(v) for double and for Ceres' Jet; for a Jet of Jets (exact
// second derivatives, for Ipopt's Hessian) the constant at every level, as Jet's constructor is explicit.
template <typename T>
struct Constant {
  static T of(double v) { return T(v); }
};
template <typename S, int N>
struct Constant<ceres::Jet<S, N>> {
  static ceres::Jet<S, N> of(double v) { return ceres::Jet<S, N>(Constant<S>::of(v)); }
};
template <typename T>
T constant(double v) {
  return Constant<T>::of(v);
}

// The largest turning angle at which tan(theta / 2) is used as is; beyond it a linear extension (same value
// and slope) keeps a doubled-back vertex (theta = pi, tan = infinity) finite and differentiable.
inline constexpr double kTurnCap = 0.9 * M_PI;

// tan(theta / 2) of the turn at b (from a through b to c), theta = atan2(|u x v|, u . v): atan2 keeps the
// derivatives finite at straight and reversed turns, where acos and sqrt break.
template <typename T>
T half_turn_tangent(const T* a, const T* b, const T* c) {
  const T ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::tan;
  const T cross = ux * vy - uy * vx, dot = ux * vx + uy * vy;
  if (cross == constant<T>(0.0) && dot == constant<T>(0.0)) return constant<T>(0.0);  // a repeated point does not turn (atan2(0, 0))
  const T theta = atan2(abs(cross), dot);
  if (theta < constant<T>(kTurnCap)) return tan(theta / constant<T>(2.0));
  const double c2 = std::cos(kTurnCap / 2.0);
  return constant<T>(std::tan(kTurnCap / 2.0)) + (theta - constant<T>(kTurnCap)) * constant<T>(0.5 / (c2 * c2));
}

// |b - a| with a tiny floor inside the root so that coincident points keep finite derivatives.
template <typename T>
T segment_length(const T* a, const T* b) {
  using std::sqrt;
  const T dx = b[0] - a[0], dy = b[1] - a[1];
  return sqrt(dx * dx + dy * dy + constant<T>(1e-18));
}

template <typename T>
T hinge(T g, double sqrt_weight, bool use_hinge) {
  if (!use_hinge) return g;
  return g > constant<T>(0.0) ? constant<T>(sqrt_weight) * g : constant<T>(0.0);
}

// Smoothness: r = sqrt(w) * (a - 2 b + c), the second difference at b.
struct SecondDifference {
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    for (int k = 0; k < 2; ++k) r[k] = constant<T>(sqrt_weight_) * (a[k] - constant<T>(2.0) * b[k] + c[k]);
    return true;
  }
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<SecondDifference, 2, 2, 2, 2>(new SecondDifference(std::sqrt(weight)));
  }
  explicit SecondDifference(double sqrt_weight) : sqrt_weight_(sqrt_weight) {}
  const double sqrt_weight_;
};

// Length: r = sqrt(w) * (b - a), so the cost is w/2 * |b - a|^2 (Apollo's FEM smoother's length term).
struct SegmentVector {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    for (int k = 0; k < 2; ++k) r[k] = constant<T>(sqrt_weight_) * (b[k] - a[k]);
    return true;
  }
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<SegmentVector, 2, 2, 2>(new SegmentVector(std::sqrt(weight)));
  }
  explicit SegmentVector(double sqrt_weight) : sqrt_weight_(sqrt_weight) {}
  const double sqrt_weight_;
};

// Pull towards the reference: r = sqrt(w) * (p - p_ref).
struct ReferencePull {
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = constant<T>(sqrt_weight_) * (p[0] - constant<T>(reference_.x));
    r[1] = constant<T>(sqrt_weight_) * (p[1] - constant<T>(reference_.y));
    return true;
  }
  static ceres::CostFunction* Create(geometry::Point reference, double weight) {
    return new ceres::AutoDiffCostFunction<ReferencePull, 2, 2>(new ReferencePull(reference, std::sqrt(weight)));
  }
  ReferencePull(geometry::Point reference, double sqrt_weight) : reference_(reference), sqrt_weight_(sqrt_weight) {}
  const geometry::Point reference_;
  const double sqrt_weight_;
};

// Clearance of a waypoint: g = (R + margin) - |p - c|, with `target` = R + margin.
struct PointClearance {
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T centre[2] = {constant<T>(center_.x), constant<T>(center_.y)};
    r[0] = hinge(constant<T>(target_) - segment_length(centre, p), sqrt_weight_, use_hinge_);
    return true;
  }
  static ceres::CostFunction* Create(geometry::Point center, double target, double weight, bool use_hinge) {
    return new ceres::AutoDiffCostFunction<PointClearance, 1, 2>(
        new PointClearance(center, target, std::sqrt(weight), use_hinge));
  }
  PointClearance(geometry::Point center, double target, double sqrt_weight, bool use_hinge)
      : center_(center), target_(target), sqrt_weight_(sqrt_weight), use_hinge_(use_hinge) {}
  const geometry::Point center_;
  const double target_;
  const double sqrt_weight_;
  const bool use_hinge_;
};

// Clearance of a segment's midpoint m = (a + b) / 2: g = (R + margin) - |m - c|.
struct MidpointClearance {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T centre[2] = {constant<T>(center_.x), constant<T>(center_.y)};
    const T mid[2] = {constant<T>(0.5) * (a[0] + b[0]), constant<T>(0.5) * (a[1] + b[1])};
    r[0] = hinge(constant<T>(target_) - segment_length(centre, mid), sqrt_weight_, use_hinge_);
    return true;
  }
  static ceres::CostFunction* Create(geometry::Point center, double target, double weight, bool use_hinge) {
    return new ceres::AutoDiffCostFunction<MidpointClearance, 1, 2, 2>(
        new MidpointClearance(center, target, std::sqrt(weight), use_hinge));
  }
  MidpointClearance(geometry::Point center, double target, double sqrt_weight, bool use_hinge)
      : center_(center), target_(target), sqrt_weight_(sqrt_weight), use_hinge_(use_hinge) {}
  const geometry::Point center_;
  const double target_;
  const double sqrt_weight_;
  const bool use_hinge_;
};

// Curvature of segment b-c whose both ends turn (a before, d after), the validator's fillet measure with
// kappa_max = 1 / R: g = R * (tan(theta_b / 2) + tan(theta_c / 2)) - |c - b|. g <= 0 iff the segment
// admits radius R.
struct SegmentCurvature {
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, const T* d, T* r) const {
    const T need = half_turn_tangent(a, b, c) + half_turn_tangent(b, c, d);
    r[0] = hinge(constant<T>(radius_) * need - segment_length(b, c), sqrt_weight_, use_hinge_);
    return true;
  }
  static ceres::CostFunction* Create(double radius, double weight, bool use_hinge) {
    return new ceres::AutoDiffCostFunction<SegmentCurvature, 1, 2, 2, 2, 2>(
        new SegmentCurvature(radius, std::sqrt(weight), use_hinge));
  }
  SegmentCurvature(double radius, double sqrt_weight, bool use_hinge)
      : radius_(radius), sqrt_weight_(sqrt_weight), use_hinge_(use_hinge) {}
  const double radius_;
  const double sqrt_weight_;
  const bool use_hinge_;
};

// Curvature of segment b-c where only b turns (c is an end of the path; pass the path reversed for the
// first segment): g = R * tan(theta_b / 2) - |c - b|.
struct EndSegmentCurvature {
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    r[0] = hinge(constant<T>(radius_) * half_turn_tangent(a, b, c) - segment_length(b, c), sqrt_weight_, use_hinge_);
    return true;
  }
  static ceres::CostFunction* Create(double radius, double weight, bool use_hinge) {
    return new ceres::AutoDiffCostFunction<EndSegmentCurvature, 1, 2, 2, 2>(
        new EndSegmentCurvature(radius, std::sqrt(weight), use_hinge));
  }
  EndSegmentCurvature(double radius, double sqrt_weight, bool use_hinge)
      : radius_(radius), sqrt_weight_(sqrt_weight), use_hinge_(use_hinge) {}
  const double radius_;
  const double sqrt_weight_;
  const bool use_hinge_;
};

}  // namespace rescueplan::smoothing::terms
