#pragma once
// How `solve` shares one time limit among its stages. The limit is one deadline: the command's start plus the
// limit. Once the geometry is built, each stage that runs after the allocation is given a reserve, a fixed
// share of the time then left (stage_reserve_share); a stage must end by the deadline less the reserves of
// the stages after it, so that the time one stage leaves unused goes to the next, and the allocation gets
// the rest. The last reserve ("finish") is for validation, writing the plan and the summary.
//
//   StageBudget budget(options, started);  // started: when the command began
//   budget.share_out();                    // after the geometry
//   const double seconds = budget.seconds_for(Stage::allocation);
//   const auto cut = budget.end_of(Stage::smoothing);  // std::nullopt without a limit

#include <array>
#include <optional>

#include "pipeline/methods.h"
#include "pipeline/solve_options.h"

namespace rescueplan::pipeline {

enum class Stage { allocation, sequencing, certificate, paths, smoothing, finish };

// The share of the time left after the geometry kept for `stage` in a run with `options` (0 for a stage
// that does not run); the allocation's is what the others leave.
double stage_reserve_share(Stage stage, const SolveOptions& options);
// The least reserve of `stage`, as a multiple of the geometry's time (0: none).
double stage_reserve_floor(Stage stage, const SolveOptions& options);

class StageBudget {
 public:
  StageBudget(const SolveOptions& options, Clock::time_point started);

  bool limited() const { return deadline_.has_value(); }
  // Sets the reserves from the time left now. `geometry_s`, the time the geometry took, sets floors for the
  // stages no clock cuts (geodesic paths, validation and writing), whose cost grows with the map and the
  // plan and not with the limit: with a share alone, a 3 s limit at 1,000 tasks ended at 3.47 s.
  void share_out(Clock::time_point now = Clock::now(), double geometry_s = 0.0);
  // When `stage` must end (std::nullopt without a limit).
  std::optional<Clock::time_point> end_of(Stage stage) const;
  // What is left for `stage` from now, at least 1 ms so that a method with nothing left stops at its first
  // check instead of running without a limit; 0 without a limit.
  double seconds_for(Stage stage, Clock::time_point now = Clock::now()) const;

 private:
  const SolveOptions& options_;
  std::optional<Clock::time_point> deadline_;
  std::array<Clock::duration, 6> reserve_{};  // per Stage
};

}  // namespace rescueplan::pipeline
