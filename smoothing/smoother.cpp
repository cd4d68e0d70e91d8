#include "smoothing/smoother.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "geometry/obstacle_field.h"
#include "geometry/turning_radius.h"
#include "smoothing/waypoint_problem.h"

namespace rescueplan::smoothing {
namespace {

using geometry::Point;
using geometry::Polyline;


bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

Polyline slice(std::span<const Point> path, std::size_t from, std::size_t to) {
  return Polyline(path.begin() + static_cast<std::ptrdiff_t>(from), path.begin() + static_cast<std::ptrdiff_t>(to) + 1);
}

// Joins legs that share their end points; records where each leg starts.
Polyline assemble(const std::vector<Polyline>& legs, std::vector<std::size_t>& starts) {
  Polyline path;
  starts.clear();
  for (const Polyline& leg : legs) {
    starts.push_back(path.empty() ? 0 : path.size() - 1);
    path.insert(path.end(), leg.begin() + (path.empty() ? 0 : 1), leg.end());
  }
  starts.push_back(path.size() - 1);
  return path;
}

// Per leg, the smallest admissible radius over its segments in the context of the whole path.
std::vector<double> leg_radii(const Polyline& path, const std::vector<std::size_t>& starts) {
  const std::vector<double> radii = geometry::admissible_radii(path);
  std::vector<double> out(starts.size() - 1);
  for (std::size_t k = 0; k + 1 < starts.size(); ++k)
    out[k] = *std::min_element(radii.begin() + static_cast<std::ptrdiff_t>(starts[k]),
                               radii.begin() + static_cast<std::ptrdiff_t>(starts[k + 1]));
  return out;
}

}  // namespace

std::string SmoothingOptions::invalid_reason() const {
  if (!finite_positive(spacing_m)) return "spacing_m must be positive and finite";
  if (!(smoothness_weight >= 0.0) || !(length_weight >= 0.0) || !(reference_weight >= 0.0))
    return "cost weights must be non-negative";
  if (!(obstacle_search_m >= 0.0)) return "obstacle_search_m must be non-negative";
  if (!finite_positive(initial_penalty_weight)) return "initial_penalty_weight must be positive";
  if (!(penalty_growth > 1.0)) return "penalty_growth must exceed 1";
  if (max_continuation_rounds < 1) return "max_continuation_rounds must be at least 1";
  if (!finite_positive(violation_tolerance_m)) return "violation_tolerance_m must be positive";
  if (!(curvature_slack >= 0.0)) return "curvature_slack must be non-negative";
  if (max_iterations_per_round < 1) return "max_iterations_per_round must be at least 1";
  if (!(loop_turn_threshold_deg > 0.0 && loop_turn_threshold_deg <= 180.0)) return "loop_turn_threshold_deg must be in (0, 180]";
  return {};
}

std::string SmoothingInput::invalid_reason() const {
  if (path.size() < 2) return "path needs at least two points";
  for (const Point& p : path)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "path has a non-finite point";
  if (fixed_indices.size() < 2 || fixed_indices.front() != 0 || fixed_indices.back() != path.size() - 1)
    return "fixed_indices must start at 0 and end at the last point";
  for (std::size_t k = 1; k < fixed_indices.size(); ++k)
    if (fixed_indices[k] <= fixed_indices[k - 1]) return "fixed_indices must be strictly increasing";
  if (!(min_turn_radius_m >= 0.0) || !std::isfinite(min_turn_radius_m)) return "min_turn_radius_m must be finite and >= 0";
  if (!(clearance_margin_m >= 0.0)) return "clearance_margin_m must be >= 0";
  for (const geometry::Disc& d : blocking_discs)
    if (!(d.radius >= 0.0) || !std::isfinite(d.center.x) || !std::isfinite(d.center.y)) return "a blocking disc is invalid";
  if (!(max_length_m > 0.0)) return "max_length_m must be positive";
  if (speed) {
    if (const std::string reason = speed->invalid_reason(); !reason.empty()) return reason;
  }
  if (!service_times_s.empty() && service_times_s.size() != fixed_indices.size())
    return "service_times_s must be empty or one per fixed point";
  if (!earliest_arrivals_s.empty() && earliest_arrivals_s.size() != fixed_indices.size())
    return "earliest_arrivals_s must be empty or one per fixed point";
  for (double t : earliest_arrivals_s)
    if (!std::isfinite(t)) return "earliest_arrivals_s must be finite";
  return {};
}

const char* to_string(LegStatus status) {
  switch (status) {
    case LegStatus::kSmoothed: return "smoothed";
    case LegStatus::kCurvatureNotMet: return "curvature_not_met";
    case LegStatus::kKeptUnsafe: return "kept_unsafe";
    case LegStatus::kKeptLength: return "kept_length";
    case LegStatus::kKeptCurvature: return "kept_curvature";
  }
  return "unknown";
}

std::string SmoothingResult::BriefReport() const {
  std::size_t smoothed = 0;
  for (const LegReport& leg : legs) smoothed += leg.status == LegStatus::kSmoothed || leg.status == LegStatus::kCurvatureNotMet;
  std::ostringstream out;
  out << "Smoothing: " << smoothed << "/" << legs.size() << " legs smoothed, " << path.size() << " points, length "
      << length_before_m << " -> " << length_after_m << " m, min radius " << min_radius_before_m << " -> "
      << min_radius_after_m << " m, min clearance " << min_clearance_before_m << " -> " << min_clearance_after_m
      << " m, objective " << objective_initial << " -> " << objective_final << ", " << iterations << " iterations in "
      << continuation_rounds << " rounds" << (curvature_met ? "" : ", curvature limit not met")
      << (length_within_limit ? "" : ", length limit exceeded");
  return out.str();
}

SmoothingResult smooth_path(const SmoothingInput& input, const SmoothingOptions& options) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  if (const std::string reason = input.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);

  detail::WaypointProblem problem = detail::prepare_problem(input, options);
  std::vector<Point> w = problem.reference;
  SmoothingResult result;
  result.objective_initial = detail::base_objective(problem, w);
  const detail::CeresRun run = detail::solve_with_ceres(problem, w, input.blocking_discs, input.clearance_margin_m, options);
  result.objective_final = detail::base_objective(problem, w);
  result.iterations = run.iterations;
  result.continuation_rounds = run.rounds;
  result.penalty_weight_final = std::max(run.clearance_weight, run.curvature_weight);
  result.stopped_by_deadline = run.stopped_by_deadline;

  const std::size_t leg_count = input.fixed_indices.size() - 1;
  std::vector<Polyline> original(leg_count), smoothed(leg_count), chosen(leg_count);
  for (std::size_t k = 0; k < leg_count; ++k) {
    original[k] = slice(input.path, input.fixed_indices[k], input.fixed_indices[k + 1]);
    smoothed[k] = slice(w, problem.fixed_positions[k], problem.fixed_positions[k + 1]);
  }
  std::vector<std::size_t> original_starts;
  const Polyline original_path = assemble(original, original_starts);
  const std::vector<double> radius_before = leg_radii(original_path, original_starts);

  const geometry::ObstacleField field(input.blocking_discs);
  result.legs.resize(leg_count);
  for (std::size_t k = 0; k < leg_count; ++k) {
    LegReport& leg = result.legs[k];
    leg.loop_seeded = problem.loop_seeded[k] != 0;
    leg.min_clearance_before_m = field.clearance(original[k]);
    leg.min_radius_before_m = radius_before[k];
    // Never less safe than the input: clear, or at least as clear as the input leg was.
    const bool safe = field.is_clear(smoothed[k]) || field.clearance(smoothed[k]) >= leg.min_clearance_before_m;
    leg.status = safe ? LegStatus::kSmoothed : LegStatus::kKeptUnsafe;
    chosen[k] = safe ? smoothed[k] : original[k];
  }

  std::vector<std::size_t> starts;
  Polyline path = assemble(chosen, starts);
  const double limit = input.min_turn_radius_m;
  if (limit > 0.0) {
    const std::vector<double> radius_after = leg_radii(path, starts);
    bool changed = false;
    for (std::size_t k = 0; k < leg_count; ++k) {
      if (result.legs[k].status != LegStatus::kSmoothed || radius_after[k] >= limit * (1.0 - 1e-9)) continue;
      if (radius_after[k] < radius_before[k]) {
        result.legs[k].status = LegStatus::kKeptCurvature;
        chosen[k] = original[k];
        changed = true;
      } else {
        result.legs[k].status = LegStatus::kCurvatureNotMet;
      }
    }
    if (changed) path = assemble(chosen, starts);
  }

  // Length: give back the legs that grew most until the path fits (or nothing that grew is left).
  if (geometry::length(path) > input.max_length_m) {
    std::vector<std::size_t> order(leg_count);
    std::iota(order.begin(), order.end(), 0);
    auto growth = [&](std::size_t k) { return geometry::length(chosen[k]) - geometry::length(original[k]); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return growth(a) > growth(b); });
    for (std::size_t k : order) {
      if (geometry::length(path) <= input.max_length_m || growth(k) <= 0.0) break;
      chosen[k] = original[k];
      result.legs[k].status = LegStatus::kKeptLength;
      path = assemble(chosen, starts);
    }
  }

  const std::vector<double> radius_final = leg_radii(path, starts);
  for (std::size_t k = 0; k < leg_count; ++k) {
    result.legs[k].min_radius_after_m = radius_final[k];
    result.legs[k].min_clearance_after_m = field.clearance(chosen[k]);
  }
  result.path = std::move(path);
  result.fixed_indices = starts;
  result.min_radius_before_m = geometry::min_admissible_radius(input.path);
  result.min_radius_after_m = geometry::min_admissible_radius(result.path);
  result.min_clearance_before_m = field.clearance(input.path);
  result.min_clearance_after_m = field.clearance(result.path);
  result.length_before_m = geometry::length(input.path);
  result.length_after_m = geometry::length(result.path);
  result.length_within_limit = result.length_after_m <= input.max_length_m;
  result.curvature_met = limit <= 0.0 || result.min_radius_after_m >= limit * (1.0 - 1e-9);

  if (input.speed) {
    std::vector<double> service(result.path.size(), 0.0);
    if (!input.service_times_s.empty())
      for (std::size_t k = 0; k < result.fixed_indices.size(); ++k) service[result.fixed_indices[k]] = input.service_times_s[k];
    std::vector<double> earliest;
    if (!input.earliest_arrivals_s.empty()) {
      earliest.assign(result.path.size(), 0.0);
      for (std::size_t k = 0; k < result.fixed_indices.size(); ++k) earliest[result.fixed_indices[k]] = input.earliest_arrivals_s[k];
    }
    const SpeedProfile profile = compute_speed_profile(result.path, *input.speed, service, earliest);
    result.times_s = profile.times_s;
    result.duration_s = profile.duration_s;
  }
  return result;
}

}  // namespace rescueplan::smoothing
