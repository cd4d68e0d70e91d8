#pragma once
// Path smoothing for one vehicle: resample the route into waypoints, optimise the free ones with
// Ceres (smoothness, length, pull to the reference, clearance and curvature penalties under continuation),
// then check the result exactly and keep the unsmoothed path on any leg that could not be smoothed safely.
// See docs/smoothing.md.

#include <chrono>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "geometry/point.h"
#include "geometry/polyline.h"
#include "smoothing/speed_profile.h"

namespace rescueplan::smoothing {

struct SmoothingOptions {
  double spacing_m = 5.0;             // longest waypoint spacing after resampling
  double smoothness_weight = 1.0;     // squared second differences
  double length_weight = 0.1;         // squared segment vectors
  double reference_weight = 0.01;     // squared distance to the resampled input
  double obstacle_search_m = 10.0;    // discs further than target + this from a waypoint get no term
  double initial_penalty_weight = 10.0;
  double penalty_growth = 10.0;       // factor per continuation round on the violated kind
  int max_continuation_rounds = 8;
  double violation_tolerance_m = 1e-3;
  double curvature_slack = 0.02;      // optimise for radius R * (1 + slack)
  int max_iterations_per_round = 200;
  bool seed_turn_loops = true;        // a teardrop loop where a ground route doubles back at a task
  double loop_turn_threshold_deg = 150.0;
  // When given, Ceres stops at this point in time (Solver::Options::max_solver_time_in_seconds) and no
  // further round starts; the result then says stopped_by_deadline and its waypoints are not converged, so
  // a caller keeps the unsmoothed path. Not set, the result does not depend on the clock.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;

  // Empty, or why the options are unusable (Ceres' Solver::Options::IsValid style).
  std::string invalid_reason() const;
};

struct SmoothingInput {
  geometry::Polyline path;                   // base, ..., tasks, ..., base
  std::vector<std::size_t> fixed_indices;    // strictly increasing, first 0 and last path.size() - 1
  double min_turn_radius_m = 0.0;            // ground radius, or the configured air limit; 0 = no limit
  double clearance_margin_m = 0.5;           // optimised clearance beyond the inflated radius
  std::vector<geometry::Disc> blocking_discs;  // already inflated by the safety distance
  double max_length_m = std::numeric_limits<double>::infinity();
  std::optional<SpeedLimits> speed;          // when given, the result carries times
  std::vector<double> service_times_s;       // empty or one per fixed point, spent there before leaving
  // Empty or one per fixed point: not reached before this time (a task's release, from the start at 0).
  std::vector<double> earliest_arrivals_s;

  std::string invalid_reason() const;
};

enum class LegStatus {
  kSmoothed,            // smoothed, clear, and within the curvature limit (if any)
  kCurvatureNotMet,     // smoothed and clear, but some segment admits less than min_turn_radius
  kKeptUnsafe,          // smoothing made it less clear: the input leg is kept
  kKeptLength,          // kept the input leg so that the path stays within max_length_m
  kKeptCurvature,       // smoothing made its curvature worse: the input leg is kept
};
const char* to_string(LegStatus status);

struct LegReport {
  LegStatus status = LegStatus::kSmoothed;
  bool loop_seeded = false;      // began with a turning loop at its end task
  double min_clearance_before_m = 0.0, min_clearance_after_m = 0.0;
  double min_radius_before_m = 0.0, min_radius_after_m = 0.0;
};

struct SmoothingResult {
  geometry::Polyline path;
  std::vector<std::size_t> fixed_indices;  // where the input's fixed points are in `path`
  std::vector<double> times_s;             // per point when input.speed was given, else empty
  double duration_s = 0.0;
  std::vector<LegReport> legs;             // one per pair of consecutive fixed points
  double objective_initial = 0.0;          // smoothness + length + reference at the resampled input
  double objective_final = 0.0;            // the same at the optimised waypoints (before any leg is kept)
  double min_radius_before_m = 0.0, min_radius_after_m = 0.0;        // the validator's measure
  double min_clearance_before_m = 0.0, min_clearance_after_m = 0.0;  // exact, segment to disc
  double length_before_m = 0.0, length_after_m = 0.0;
  bool length_within_limit = true;
  bool curvature_met = true;
  int iterations = 0;            // Ceres iterations over every round
  int continuation_rounds = 0;
  double penalty_weight_final = 0.0;
  bool stopped_by_deadline = false;  // options.deadline came before the last round ended

  std::string BriefReport() const;
};

// Throws std::invalid_argument on invalid options or input.
SmoothingResult smooth_path(const SmoothingInput& input, const SmoothingOptions& options);

}  // namespace rescueplan::smoothing
