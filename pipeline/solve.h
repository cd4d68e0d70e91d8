#pragma once
// One planning run, stage by stage: geometry (each vehicle kind's graph and matrix, built once, and the
// distance matrices the allocation sees), allocation, sequencing, certificate, paths, smoothing,
// validation. Returns the plan and what each stage did.
//
//   pipeline::SolveOptions options;                 // the `rescueplan solve` defaults
//   options.allocation = pipeline::Allocation::exact;
//   const pipeline::Solved run = pipeline::solve(instance, options);
//   for (const pipeline::StageReport& s : run.stages) std::cout << s.name << " " << s.wall_s << "\n";

#include <functional>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "paths/rrt_legs.h"
#include "pipeline/methods.h"
#include "pipeline/solve_options.h"

namespace rescueplan {
class GeometryProfiles;
}

namespace rescueplan::pipeline {

struct StageReport {
  std::string name;  // "geometry", "allocation", "sequencing", "certificate", "paths", "smoothing", "validation"
  double wall_s = 0.0;
  std::string text;  // one line for a person
};

struct Solved {
  Plan plan;  // status set by the validator's verdict (plan_status.h)
  std::vector<StageReport> stages;
  std::vector<paths::LegReport> rrt_legs;  // every RRT* leg asked for (paths rrt only)
  std::vector<std::string> smoothing_report;  // one line per route (smoothing ceres only)
  std::vector<std::string> warnings;  // what a time limit cut short (smoothing left out on some routes)
};

// Called after each stage, so that a long run can show where it is.
using StageObserver = std::function<void(const StageReport&)>;

// A time limit counts from `started` (the caller may have spent some of it reading the scenario) and bounds
// every stage (pipeline/stage_budget.h): the allocation gets a share of what is left after the geometry,
// CMA-ES and the certificate's bounds stop at theirs keeping what they found (a bound not finished is left
// out), and routes not smoothed by the smoothing's end keep their unsmoothed paths, named in `warnings`;
// validation always runs. What remains after solve() returns is for the caller to write the plan. Throws
// std::invalid_argument on invalid options or an instance a method refuses. `same_map`, when given, holds
// the profiles of an instance with the same obstacles and safety distance (a replan's map): its visibility
// graphs are reused and only the matrices over this instance's tasks are computed.
Solved solve(const Instance& instance, const SolveOptions& options, const StageObserver& observer = {},
             Clock::time_point started = Clock::now(), const GeometryProfiles* same_map = nullptr);

}  // namespace rescueplan::pipeline
