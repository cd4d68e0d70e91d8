// The whole-command time limit: how it is shared among the stages, and what each stage the deadline stops
// leaves behind (a valid certificate, valid paths with a warning).

#include <algorithm>
#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "formulation/exact/exact_dp.h"
#include "formulation/exact/lower_bounds.h"
#include "formulation/load_instance.h"
#include "formulation/plan_io.h"
#include "pipeline/certificate.h"
#include "pipeline/smooth_safely.h"
#include "pipeline/solve.h"
#include "pipeline/stage_budget.h"
#include "validation/validate.h"

namespace rescueplan::pipeline {
namespace {

using std::chrono::duration;

Instance fixture() { return load_instance("tests/data/validation/Scenario.json"); }

double seconds_between(Clock::time_point a, Clock::time_point b) { return duration<double>(b - a).count(); }

TEST(StageBudget, WithoutALimitNoStageHasAnEnd) {
  const SolveOptions options;
  StageBudget budget(options, Clock::now());
  budget.share_out();
  EXPECT_FALSE(budget.limited());
  EXPECT_FALSE(budget.end_of(Stage::smoothing));
  EXPECT_EQ(budget.seconds_for(Stage::allocation), 0.0);
}

// Stages end in data-flow order, the last at the deadline less the finish reserve; the allocation keeps
// about half of what is left in the default run.
TEST(StageBudget, StagesEndInOrderBeforeTheDeadline) {
  SolveOptions options;
  options.time_limit_s = 30.0;
  const Clock::time_point started = Clock::now();
  StageBudget budget(options, started);
  budget.share_out(started);
  Clock::time_point previous = started;
  for (Stage s : {Stage::allocation, Stage::sequencing, Stage::certificate, Stage::paths, Stage::smoothing}) {
    ASSERT_TRUE(budget.end_of(s));
    EXPECT_GE(*budget.end_of(s), previous);
    previous = *budget.end_of(s);
  }
  EXPECT_NEAR(seconds_between(started, *budget.end_of(Stage::finish)), 30.0, 1e-6);
  EXPECT_LT(seconds_between(started, *budget.end_of(Stage::smoothing)), 30.0);
  EXPECT_GE(seconds_between(started, *budget.end_of(Stage::allocation)), 0.45 * 30.0);
  EXPECT_NEAR(budget.seconds_for(Stage::allocation, started), seconds_between(started, *budget.end_of(Stage::allocation)), 1e-6);
}

// A stage that does not run keeps nothing back: without CMA-ES and smoothing the allocation gets more.
TEST(StageBudget, StagesThatDoNotRunReserveNothing) {
  SolveOptions full, lean;
  full.time_limit_s = lean.time_limit_s = 30.0;
  lean.allocation = Allocation::memetic;
  lean.smoothing = Smoothing::none;
  EXPECT_EQ(stage_reserve_share(Stage::sequencing, lean), 0.0);
  EXPECT_EQ(stage_reserve_share(Stage::smoothing, lean), 0.0);
  const Clock::time_point started = Clock::now();
  StageBudget a(full, started), b(lean, started);
  a.share_out(started);
  b.share_out(started);
  EXPECT_GT(b.seconds_for(Stage::allocation, started), a.seconds_for(Stage::allocation, started));
  EXPECT_EQ(*b.end_of(Stage::sequencing), *b.end_of(Stage::allocation));
}

// The stages no clock cuts keep at least their floor, a multiple of the geometry's time, whatever the
// limit's share would give them; the allocation gives up the difference.
TEST(StageBudget, PathsAndFinishKeepAFloorFromTheGeometrysTime) {
  SolveOptions options;
  options.time_limit_s = 10.0;
  options.allocation = Allocation::memetic;
  options.smoothing = Smoothing::none;
  const Clock::time_point started = Clock::now();
  StageBudget shares(options, started), floors(options, started);
  shares.share_out(started);
  floors.share_out(started, 2.0);
  const auto reserve = [](const StageBudget& b, Stage before, Stage stage) {
    return seconds_between(*b.end_of(before), *b.end_of(stage));
  };
  EXPECT_NEAR(reserve(shares, Stage::certificate, Stage::paths), 0.04 * 10.0, 1e-6);
  EXPECT_NEAR(reserve(floors, Stage::certificate, Stage::paths), 0.6 * 2.0, 1e-6);
  EXPECT_NEAR(reserve(shares, Stage::smoothing, Stage::finish), 0.04 * 10.0, 1e-6);
  EXPECT_NEAR(reserve(floors, Stage::smoothing, Stage::finish), 0.25 * 2.0, 1e-6);
  EXPECT_NEAR(shares.seconds_for(Stage::allocation, started) - floors.seconds_for(Stage::allocation, started),
              (1.2 - 0.4) + (0.5 - 0.4), 1e-6);
  // RRT* paths keep to their iteration budget, so only their share.
  options.paths = LegKind::rrt;
  StageBudget rrt(options, started);
  rrt.share_out(started, 2.0);
  EXPECT_NEAR(reserve(rrt, Stage::certificate, Stage::paths), 0.15 * 10.0, 1e-6);
}

// Nothing left: still a positive budget, so that no method reads 0 as "no limit".
TEST(StageBudget, APassedDeadlineStillGivesAPositiveBudget) {
  SolveOptions options;
  options.time_limit_s = 1.0;
  const Clock::time_point started = Clock::now() - std::chrono::seconds(5);
  StageBudget budget(options, started);
  budget.share_out();
  EXPECT_GT(budget.seconds_for(Stage::allocation), 0.0);
}

// The deadline passed before the bounds' shortest-path closure: the makespan keeps the bounds the base's
// shortest distances give (the same values as with the closure), the rest is left out.
TEST(StageBudgetCertificate, BoundsStoppedByTheDeadlineKeepOnlyWhatIsProven) {
  const Instance instance = fixture();
  const TravelMatrices geodesic = travel_matrices(instance, DistanceModel::geodesic);
  for (Objective objective : {Objective::makespan, Objective::distance}) {
    exact::LowerBoundOptions options;
    options.objective = objective;
    const exact::LowerBoundReport full = exact::lower_bounds(instance, geodesic, options);
    options.deadline = Clock::now();
    const exact::LowerBoundReport cut = exact::lower_bounds(instance, geodesic, options);
    EXPECT_TRUE(cut.stopped_by_deadline);
    ASSERT_FALSE(cut.bounds.empty()) << to_string(objective);
    EXPECT_LT(cut.bounds.size(), full.bounds.size());
    for (const exact::LowerBound& b : cut.bounds) {
      const auto same = std::find_if(full.bounds.begin(), full.bounds.end(),
                                     [&](const exact::LowerBound& f) { return f.name == b.name; });
      ASSERT_NE(same, full.bounds.end()) << b.name;
      EXPECT_NEAR(b.value, same->value, 1e-9 * std::max(1.0, same->value)) << b.name;
    }
    EXPECT_LE(cut.best.value, full.best.value * (1.0 + 1e-9));
  }
}

// Latency has no bound without the closure: the certificate then has none rather than a wrong one, and a
// bound the method proved itself is still carried.
TEST(StageBudgetCertificate, ACertificateWithNoBoundFinishedSaysSo) {
  const Instance instance = fixture();
  const TravelMatrices geodesic = travel_matrices(instance, DistanceModel::geodesic);
  const SolveResult optimum = exact::solve_exact_dp(instance, geodesic, {Objective::latency});
  ASSERT_EQ(optimum.status, PlanStatus::optimal) << optimum.reason;
  CertificateInput input;
  input.objective = Objective::latency;
  input.allocation = &optimum;
  input.final = &optimum;
  input.deadline = Clock::now();
  const Certificate none = certify(instance, geodesic, input);
  EXPECT_TRUE(std::isnan(none.lower_bound));
  EXPECT_TRUE(std::isnan(none.gap_pct));
  EXPECT_EQ(none.lower_bound_name, "none: stopped by the time limit");
  input.extra_bound = 0.5 * none.objective_value;
  input.extra_bound_name = "the method's bound";
  const Certificate carried = certify(instance, geodesic, input);
  EXPECT_EQ(carried.lower_bound, 0.5 * none.objective_value);
  EXPECT_EQ(carried.lower_bound_name, "the method's bound");
  input.deadline.reset();
  input.extra_bound.reset();
  const Certificate full = certify(instance, geodesic, input);
  EXPECT_LE(full.lower_bound, full.objective_value);
  EXPECT_NE(full.lower_bound_name, "none: stopped by the time limit");
}

// Smoothing the deadline stops: the plan keeps its unsmoothed paths, the validator accepts it, and a warning
// says how many routes were left.
TEST(StageBudgetSmoothing, ASmoothingStoppedByTheDeadlineKeepsValidPathsWithAWarning) {
  const Instance instance = fixture();
  SolveOptions options;
  options.allocation = Allocation::exact;
  options.smoothing = Smoothing::none;
  const Plan unsmoothed = solve(instance, options).plan;
  ASSERT_TRUE(validation::validate_plan(instance, unsmoothed).valid());
  smoothing::PlanSmoothingOptions late;
  late.smoothing.deadline = Clock::now();
  const SmoothingStep step = smooth_safely(instance, unsmoothed, late);
  ASSERT_EQ(step.warnings.size(), 1u);
  EXPECT_NE(step.warnings[0].find("stopped by the time limit"), std::string::npos) << step.warnings[0];
  const validation::ValidationReport verdict = validation::validate_plan(instance, step.plan);
  EXPECT_TRUE(verdict.valid()) << verdict.violations.size() << " violation(s)";
  ASSERT_EQ(step.plan.routes.size(), unsmoothed.routes.size());
  for (std::size_t k = 0; k < step.plan.routes.size(); ++k) EXPECT_EQ(step.plan.routes[k].path, unsmoothed.routes[k].path);
}

// Through solve(): a run whose limit has long passed when it starts still writes a validated plan, with the
// smoothing warning among its warnings.
TEST(StageBudgetSmoothing, ASolveStartedPastItsLimitStillValidates) {
  SolveOptions options;
  options.allocation = Allocation::exact;
  options.time_limit_s = 0.01;
  const Solved run = solve(fixture(), options, {}, Clock::now() - std::chrono::seconds(1));
  EXPECT_TRUE(run.plan.status == PlanStatus::optimal || run.plan.status == PlanStatus::feasible) << run.plan.reason;
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("unsmoothed"), std::string::npos) << run.warnings[0];
  EXPECT_EQ(run.stages.back().name, "validation");
  EXPECT_EQ(run.stages.back().text, "valid");
}

}  // namespace
}  // namespace rescueplan::pipeline
