#pragma once
// Every choice of a planning run, as plain values: which method at each stage and every option of each
// method, with the defaults of the `rescueplan` command. app/ maps command-line options onto these.

#include <cstdint>
#include <optional>

#include "formulation/travel_matrices.h"
#include "heuristics/genetic_options.h"
#include "heuristics/kmeans_allocation.h"
#include "heuristics/memetic/memetic_options.h"
#include "heuristics/sequencing.h"
#include "paths/rrt_legs.h"
#include "formulation/objective.h"
#include "smoothing/plan_smoothing.h"

namespace rescueplan::pipeline {

enum class Allocation { constructive, exact, milp, bnp, random, kmeans, ga, ega, memetic };
enum class Sequencing { none, cmaes };
enum class LegKind { geodesic, rrt };
enum class Smoothing { none, ceres };

struct SolveOptions {
  Allocation allocation = Allocation::ega;
  std::optional<Sequencing> sequencing;  // empty: the allocation's default (methods.h, default_sequencing)
  LegKind paths = LegKind::geodesic;
  Smoothing smoothing = Smoothing::ceres;
  Objective objective = Objective::makespan;
  DistanceModel distances = DistanceModel::geodesic;  // what the allocation sees
  std::uint64_t seed = 1;
  // The whole run's budget, counted from the clock solve() is given; 0: each method's own stopping rule
  // only. The allocation gets what is left of it; the later stages have budgets of their own.
  double time_limit_s = 0.0;
  // false: no certificate stage, for a caller that discards the plan's certificate (replanning: a bound on
  // the remaining problem proves nothing about the replanned mission); its share of a time limit then goes
  // to the allocation.
  bool certificate = true;

  heuristics::GaOptions ga;    // the standard GA (mutation rate 0.2)
  heuristics::EgaOptions ega;  // the paper's EGA (mu0 0.5)
  heuristics::KMeansOptions kmeans;
  heuristics::SequencingOptions cmaes;
  paths::RrtOptions rrt = [] {
    // An iteration budget by default: a time budget makes paths depend on the machine.
    paths::RrtOptions r;
    r.iterations = 2000;
    return r;
  }();
  heuristics::memetic::MemeticOptions memetic = [] {
    // Stopped by a count, not the clock, so that the same seed gives the same plan on any machine.
    heuristics::memetic::MemeticOptions m;
    m.time_limit_s = 0.0;
    m.max_iterations = 20000;
    m.max_iterations_no_improvement = 4000;
    return m;
  }();
  smoothing::PlanSmoothingOptions smoothing_options;
};

}  // namespace rescueplan::pipeline
