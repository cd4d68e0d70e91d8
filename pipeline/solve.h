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
};

// Called after each stage, so that a long run can show where it is.
using StageObserver = std::function<void(const StageReport&)>;

// A time limit counts from `started` (the caller may have spent some of it reading the scenario). Throws
// std::invalid_argument on invalid options or an instance a method refuses.
Solved solve(const Instance& instance, const SolveOptions& options, const StageObserver& observer = {},
             Clock::time_point started = Clock::now());

}  // namespace rescueplan::pipeline
