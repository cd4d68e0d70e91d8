// pipeline::solve end to end on a small fixture: every stage reports, in data-flow order; the registry
// knows every method by name; the status follows the validator; gap rows share one formula.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "formulation/load_instance.h"
#include "pipeline/gap.h"
#include "pipeline/methods.h"
#include "pipeline/solve.h"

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

}  // namespace
}  // namespace rescueplan::pipeline
