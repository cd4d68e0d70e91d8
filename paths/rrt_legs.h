#pragma once
// Leg paths by OMPL's Informed-RRT* (the paper's Section 3.2, `--paths rrt`): one planning query per leg in a
// 2-D state space bounded by the scenario bounds, validity asked of geometry's ObstacleField (exact point and
// exact whole-segment tests), then the paper's post-processing (redundant waypoints removed by greedy
// shortcutting with the exact segment test). Every returned polyline starts and ends exactly at the leg's
// locations and every segment passes ObstacleField::is_clear(a, b). A leg RRT* cannot solve within its budget
// is reported as unsolved and leg() throws UnsolvedLeg: there is no fallback and never a colliding segment.
//
//   RrtOptions options;  options.iterations = 5000;  options.seed = 7;        // reproducible
//   RrtLegs legs(instance, profiles, options);                                // or (instance, options)
//   geometry::Polyline p = legs.leg(VehicleKind::ground, 0, 3);               // throws UnsolvedLeg
//   for (const LegReport& r : legs.reports()) ...                            // gap to the exact geodesic
//
// OMPL stays inside rrt_legs.cpp. Method, determinism caveats: docs/heuristics.md, "Informed-RRT* legs".

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"
#include "formulation/leg_paths.h"
#include "geometry/obstacle_field.h"
#include "geometry/polyline.h"

namespace rescueplan::paths {

struct RrtOptions {
  // Per-leg stop condition: exactly one budget applies. iterations > 0: stop after that many planner
  // iterations (reproducible for a given seed); iterations == 0: stop after time_budget_s of wall time
  // (NOT reproducible: how far the tree grows depends on the machine's speed and load).
  double time_budget_s = 0.2;
  std::uint64_t iterations = 0;
  // Seeds every leg's query: leg seed = mix(seed, kind, from, to), so a leg does not depend on the order
  // in which legs are asked for.
  std::uint64_t seed = 1;
  // RRT*'s maximum extension per step, as a fraction of the scenario bounds' diagonal (OMPL's own default
  // is 0.2 of the space's maximum extent, which is the same thing here).
  double range_factor = 0.2;
  // Probability of sampling the goal instead of a random state (OMPL's default 0.05).
  double goal_bias = 0.05;

  // Empty when valid; otherwise one line naming the field.
  std::string invalid_reason() const;
};

enum class LegStatus {
  straight,    // the straight segment is clear: returned without planning (it is then also the geodesic)
  solved,      // RRT* found an exact solution within budget; post-processed
  timeout,     // no solution within budget (the leg may well be reachable)
  infeasible,  // an end is inside an obstacle or the exact geodesic search proves the pair unreachable
};
const char* to_string(LegStatus status);

struct LegReport {
  std::size_t from = 0;  // location indices: 0 the base, 1..n tasks
  std::size_t to = 0;
  VehicleKind kind = VehicleKind::air;
  LegStatus status = LegStatus::timeout;
  double length_m = 0.0;           // returned polyline (after post-processing); +infinity when unsolved
  double rrt_length_m = 0.0;       // RRT*'s own path before removing redundant waypoints
  double geodesic_length_m = 0.0;  // exact (geometry::ShortestPaths); +infinity when unreachable
  double gap_percent = 0.0;        // 100 (length - geodesic) / geodesic; 0 for a zero-length leg
  std::size_t waypoints = 0;       // points of the returned polyline, both ends included
  std::size_t rrt_waypoints = 0;   // points of RRT*'s own path, before removing redundant waypoints
  std::uint64_t iterations = 0;    // RRT* iterations run (0 when not planned)
  std::uint32_t leg_seed = 0;      // OMPL seed used for this leg (0 when not planned)
  double planning_time_s = 0.0;    // wall time of the whole leg (planning + post-processing)
  std::string reason;              // why not solved; empty when solved or straight

  bool solved() const { return status == LegStatus::straight || status == LegStatus::solved; }
};

// One line: "ground 0->3 solved: 4123.5 m, geodesic 4101.2 m (+0.54 %), 5 waypoints, 5000 iterations, ...".
std::string brief_report(const LegReport& report);

// Thrown by RrtLegs::leg() for an unsolved leg; what() is brief_report(report()).
class UnsolvedLeg : public std::runtime_error {
 public:
  explicit UnsolvedLeg(LegReport report);
  const LegReport& report() const { return report_; }

 private:
  LegReport report_;
};

struct RrtLeg {
  geometry::Polyline path;  // empty when !report.solved()
  LegReport report;
};

class RrtLegs final : public LegPaths {
 public:
  // Throws std::invalid_argument(options.invalid_reason()). Keeps references to `instance` and `profiles`
  // (validity and the exact geodesic of each leg are asked of the kind's profile).
  RrtLegs(const Instance& instance, const GeometryProfiles& profiles, RrtOptions options);
  // The same with profiles of its own (built here).
  RrtLegs(const Instance& instance, RrtOptions options);
  ~RrtLegs() override;
  RrtLegs(const RrtLegs&) = delete;
  RrtLegs& operator=(const RrtLegs&) = delete;

  // The leg's polyline; planned once per (kind, from, to) and cached (thread-safe). Throws UnsolvedLeg.
  // Instances with fixed distances (benchmark files, no obstacles) get the straight line, as geodesic_legs.
  geometry::Polyline leg(VehicleKind kind, std::size_t from, std::size_t to) const override;

  // Plans the leg afresh (no cache, nothing recorded); never throws for an unsolved leg.
  RrtLeg plan(VehicleKind kind, std::size_t from, std::size_t to) const;

  // The reports of every leg asked for through leg(), solved or not, ordered by (kind, from, to).
  std::vector<LegReport> reports() const;

  const RrtOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::unique_ptr<LegPaths> rrt_legs(const Instance& instance, const RrtOptions& options);

// The paper's post-processing: from each kept waypoint jump to the farthest later waypoint that the exact
// segment test can reach directly. Keeps the first and last point; a polyline whose segments are clear
// stays clear, and gets no longer (triangle inequality). Deterministic.
geometry::Polyline remove_redundant_waypoints(const geometry::Polyline& path, const geometry::ObstacleField& field);

}  // namespace rescueplan::paths
