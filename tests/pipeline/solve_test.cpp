// pipeline::solve end to end on a small fixture: every stage reports, in data-flow order; the registry
// knows every method by name; the status follows the validator; gap rows share one formula.

#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "formulation/exact/exact_dp.h"
#include "formulation/load_instance.h"
#include "pipeline/certificate.h"
#include "pipeline/gap.h"
#include "pipeline/methods.h"
#include "pipeline/solve.h"
#include "pipeline/stage_budget.h"
#include "formulation/geometry_profiles.h"

namespace rescueplan::pipeline {
namespace {

Instance fixture() { return load_instance("tests/data/validation/Scenario.json"); }

TEST(PipelineSolve, ReportsEveryStageInDataFlowOrder) {
  SolveOptions options;
  options.allocation = Allocation::exact;
  std::vector<std::string> seen;
  const Solved run = solve(fixture(), options, [&](const StageReport& s) { seen.push_back(s.name); });
  const std::vector<std::string> expected{"geometry", "allocation", "sequencing", "certificate", "paths", "smoothing", "validation"};
  ASSERT_EQ(seen, expected);
  ASSERT_EQ(run.stages.size(), expected.size());
  for (const StageReport& s : run.stages) EXPECT_GE(s.wall_s, 0.0) << s.name;
  EXPECT_EQ(run.plan.status, PlanStatus::optimal);
  ASSERT_TRUE(run.plan.certificate);
  EXPECT_EQ(run.plan.certificate->gap_pct, 0.0);
}

// A caller that discards the certificate (replanning) asks for none: the stage reports it and the plan
// carries none, its routes unchanged. Given the profiles of the same map, solve reuses its graphs and the
// plan is the same.
TEST(PipelineSolve, WithoutACertificateAndWithTheMapsGraphsThePlanIsTheSame) {
  SolveOptions options;
  options.allocation = Allocation::constructive;
  options.smoothing = Smoothing::none;
  const Instance instance = fixture();
  const Solved full = solve(instance, options);
  options.certificate = false;
  Instance::Data map_data = instance.data();
  map_data.tasks.clear();
  const GeometryProfiles map(Instance(std::move(map_data)));
  const Solved lean = solve(instance, options, {}, Clock::now(), &map);
  EXPECT_FALSE(lean.plan.certificate);
  const auto stage = std::find_if(lean.stages.begin(), lean.stages.end(), [](const StageReport& s) { return s.name == "certificate"; });
  ASSERT_NE(stage, lean.stages.end());
  EXPECT_EQ(stage->text, "none: not asked for");
  ASSERT_EQ(lean.plan.routes.size(), full.plan.routes.size());
  for (std::size_t r = 0; r < full.plan.routes.size(); ++r) {
    EXPECT_EQ(lean.plan.routes[r].tasks, full.plan.routes[r].tasks);
    EXPECT_EQ(lean.plan.routes[r].path, full.plan.routes[r].path);
  }
  EXPECT_EQ(lean.plan.summary.makespan_s, full.plan.summary.makespan_s);
  EXPECT_EQ(stage_reserve_share(Stage::certificate, options), 0.0) << "its share of a limit goes to the allocation";
}

// --allocation bnp: the plan is the proven optimum of total distance, certified as such, and the validator
// accepts it; for the makespan it refuses, naming why.
TEST(PipelineSolve, BranchAndPriceProvesTheDistanceOptimum) {
  SolveOptions options;
  options.objective = Objective::distance;
  options.allocation = Allocation::exact;
  const Solved dp = solve(fixture(), options);
  options.allocation = Allocation::bnp;
  const Solved bnp = solve(fixture(), options);
  EXPECT_EQ(bnp.plan.status, PlanStatus::optimal);
  ASSERT_TRUE(bnp.plan.certificate && dp.plan.certificate);
  EXPECT_EQ(bnp.plan.certificate->lower_bound_name, "optimum (branch-and-price)");
  EXPECT_NEAR(bnp.plan.certificate->objective_value, dp.plan.certificate->objective_value,
              1e-6 * dp.plan.certificate->objective_value);
  options.objective = Objective::makespan;
  EXPECT_THROW(solve(fixture(), options), std::invalid_argument);
}

TEST(PipelineMethods, EveryNameMapsBackToItsMethod) {
  for (const std::string& name : allocation_names()) {
    const auto a = allocation_from_name(name);
    ASSERT_TRUE(a) << name;
    EXPECT_EQ(name_of(*a), name);
  }
  EXPECT_FALSE(allocation_from_name("magic"));
  EXPECT_EQ(default_sequencing(Allocation::ega), Sequencing::cmaes);
  EXPECT_EQ(default_sequencing(Allocation::exact), Sequencing::none);
  EXPECT_EQ(default_sequencing(Allocation::memetic), Sequencing::none);
}

TEST(PipelineGap, HeuristicRowsUseTheReportsFormula) {
  GapSettings settings;
  settings.methods = {"exact", "kmeans"};
  const exact::GapReport report = gap(fixture(), settings);
  ASSERT_EQ(report.rows.size(), 2u);
  for (const exact::GapRow& row : report.rows)
    EXPECT_DOUBLE_EQ(row.gap_pct, exact::gap_percent(row.makespan_s, report.reference)) << row.method;
  EXPECT_TRUE(any_solved(report));
}

// The fixture with triage priorities 9 / 3 / 1, so that the weighted latency differs from any other measure.
Instance prioritised() {
  Instance::Data d = fixture().data();
  for (std::size_t t = 0; t < d.tasks.size(); ++t) d.tasks[t].priority = std::array{9.0, 3.0, 1.0}[t % 3];
  return Instance(std::move(d));
}

// Objective latency: the optimum, the gaps and the bounds are weighted latencies (they were distances), and
// the MILP, which does not model latency, is skipped with the reason.
TEST(PipelineGap, LatencyIsMeasuredAsWeightedLatency) {
  GapSettings settings;
  settings.methods = {"exact", "milp"};
  settings.heuristics.objective = Objective::latency;
  const exact::GapReport report = gap(prioritised(), settings);
  ASSERT_EQ(report.rows.size(), 2u);
  ASSERT_TRUE(report.optimum.has_value());
  EXPECT_EQ(*report.optimum, report.rows[0].weighted_latency_s);
  EXPECT_NE(report.rows[0].weighted_latency_s, report.rows[0].total_distance_m);
  EXPECT_EQ(report.rows[0].gap_pct, 0.0);
  EXPECT_NE(report.rows[1].reason.find("latency"), std::string::npos) << report.rows[1].reason;
  std::vector<std::string> names;
  for (const exact::LowerBound& b : report.bounds) {
    names.push_back(b.name);
    EXPECT_LE(b.value, *report.optimum) << b.name;
  }
  EXPECT_NE(std::find(names.begin(), names.end(), "earliest arrival"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "positional assignment (Hungarian, dual)"), names.end());
}

TEST(PipelineCertificate, LatencyCertifiesTheWeightedLatency) {
  const Instance instance = prioritised();
  const TravelMatrices geodesic = travel_matrices(instance, DistanceModel::geodesic);
  const SolveResult optimum = exact::solve_exact_dp(instance, geodesic, {Objective::latency});
  ASSERT_EQ(optimum.status, PlanStatus::optimal) << optimum.reason;
  CertificateInput input;
  input.objective = Objective::latency;
  input.allocation = &optimum;
  input.final = &optimum;
  const Certificate bound = certify(instance, geodesic, input);
  EXPECT_EQ(bound.objective_value, optimum.cost.weighted_latency_s);
  EXPECT_LE(bound.lower_bound, bound.objective_value);
  EXPECT_GE(bound.gap_pct, 0.0);
  input.proven_optimal_here = true;
  const Certificate proven = certify(instance, geodesic, input);
  EXPECT_EQ(proven.lower_bound, optimum.cost.weighted_latency_s);
  EXPECT_EQ(proven.gap_pct, 0.0);
}

}  // namespace
}  // namespace rescueplan::pipeline
