#include "pipeline/stage_budget.h"

#include <algorithm>

namespace rescueplan::pipeline {

// Chosen from the stage times at 1,000 tasks (docs/BENCHMARKS.md, "Scale"; docs/time-limits.md): without a
// limit CMA-ES takes about a third of the EGA's time, the bounds' shortest-path closure 2-3 s, geodesic
// paths about 1 s, validation and writing under a second without smoothing, and Ceres twice the EGA. The
// allocation, which decides the plan's quality, keeps about half of the time; smoothing, which only refines
// paths a valid plan already has, is cut before it.
double stage_reserve_share(Stage stage, const SolveOptions& options) {
  const bool smoothing = options.smoothing == Smoothing::ceres;
  switch (stage) {
    case Stage::allocation: return 0.0;
    case Stage::sequencing: return sequencing_of(options) == Sequencing::cmaes ? 0.12 : 0.0;
    case Stage::certificate: return options.certificate ? 0.08 : 0.0;
    case Stage::paths: return options.paths == LegKind::rrt ? 0.15 : 0.04;
    case Stage::smoothing: return smoothing ? 0.22 : 0.0;
    case Stage::finish: return smoothing ? 0.05 : 0.04;
  }
  return 0.0;
}

StageBudget::StageBudget(const SolveOptions& options, Clock::time_point started) : options_(options) {
  if (options.time_limit_s > 0)
    deadline_ = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit_s));
}

// The floors, as multiples of the geometry's time: the geodesic legs are searched on the graphs the geometry
// built its matrices from, and took 0.26-0.56 of its time at 1,000 tasks (docs/BENCHMARKS.md, "Scale");
// validation and writing without smoothing about a fifth (a smoothed plan has more waypoints).
double stage_reserve_floor(Stage stage, const SolveOptions& options) {
  const bool smoothing = options.smoothing == Smoothing::ceres;
  switch (stage) {
    case Stage::paths: return options.paths == LegKind::rrt ? 0.0 : 0.6;  // RRT* keeps to an iteration budget
    case Stage::finish: return smoothing ? 0.5 : 0.25;
    default: return 0.0;
  }
}

void StageBudget::share_out(Clock::time_point now, double geometry_s) {
  if (!deadline_) return;
  const auto left = std::max(*deadline_ - now, Clock::duration::zero());
  for (std::size_t s = 0; s < reserve_.size(); ++s) {
    const auto stage = static_cast<Stage>(s);
    const auto share = std::chrono::duration_cast<Clock::duration>(left * stage_reserve_share(stage, options_));
    const auto floor = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(std::max(geometry_s, 0.0) * stage_reserve_floor(stage, options_)));
    reserve_[s] = std::min(std::max(share, floor), left);
  }
}

std::optional<Clock::time_point> StageBudget::end_of(Stage stage) const {
  if (!deadline_) return std::nullopt;
  Clock::time_point end = *deadline_;
  for (std::size_t s = static_cast<std::size_t>(stage) + 1; s < reserve_.size(); ++s) end -= reserve_[s];
  return end;
}

double StageBudget::seconds_for(Stage stage, Clock::time_point now) const {
  const auto end = end_of(stage);
  if (!end) return 0.0;
  return std::max(std::chrono::duration<double>(*end - now).count(), 1e-3);
}

}  // namespace rescueplan::pipeline
