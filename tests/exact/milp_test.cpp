#include "formulation/exact/milp.h"

#include <gtest/gtest.h>

#include "brute_force.h"
#include "formulation/exact/exact_dp.h"

namespace rescueplan::exact {
namespace {

// Two independent exact methods on the same instance: the DP and the CBC MILP agree with the brute force.
void expect_agreement(const testing::Case& c, Objective objective, const std::string& label) {
  const auto brute = testing::brute_force(c.instance, c.travel, objective);
  const SolveResult dp = solve_exact_dp(c.instance, c.travel, {objective});
  MilpOptions options;
  options.objective = objective;
  const MilpResult milp = solve_milp(c.instance, c.travel, options);
  if (!brute) {
    EXPECT_EQ(dp.status, PlanStatus::infeasible) << label;
    EXPECT_EQ(milp.solve.status, PlanStatus::infeasible) << label << ": " << milp.solve.reason;
    return;
  }
  ASSERT_EQ(milp.solve.status, PlanStatus::optimal) << label << ": " << milp.solve.reason;
  ASSERT_TRUE(milp.solve.cost.feasible) << label << ": " << milp.solve.cost.reason;
  const double tol = 1e-6;
  if (objective == Objective::makespan) {
    EXPECT_NEAR(milp.solve.cost.makespan_s, brute->makespan_s, tol * brute->makespan_s) << label;
    EXPECT_NEAR(dp.cost.makespan_s, milp.solve.cost.makespan_s, tol * brute->makespan_s) << label;
  } else {
    EXPECT_NEAR(milp.solve.cost.total_distance_m, brute->distance_m, tol * brute->distance_m) << label;
    EXPECT_NEAR(dp.cost.total_distance_m, milp.solve.cost.total_distance_m, tol * brute->distance_m) << label;
  }
  // The tie-break: the second objective is the best among solutions optimal for the first (to 1e-7).
  EXPECT_NEAR(milp.solve.cost.makespan_s, brute->makespan_s, 1e-5 * brute->makespan_s) << label;
  EXPECT_NEAR(milp.solve.cost.total_distance_m, brute->distance_m, 1e-5 * brute->distance_m) << label;
  EXPECT_LE(milp.best_bound, (objective == Objective::makespan ? brute->makespan_s : brute->distance_m) * (1 + 1e-9))
      << label;
}

TEST(Milp, AgreesWithDpAndBruteForceOnRandomScenarios) {
  for (std::uint64_t seed = 200; seed < 216; ++seed) {
    const auto c = testing::random_case(seed, 4 + seed % 4, seed % 2 == 1);
    for (Objective o : {Objective::makespan, Objective::distance})
      expect_agreement(c, o, c.instance.name() + (seed % 2 ? " perturbed " : " ") + to_string(o));
  }
}

TEST(Milp, RejectsInvalidOptions) {
  MilpOptions options;
  options.time_limit_s = -1.0;
  EXPECT_FALSE(options.invalid_reason().empty());
  options.time_limit_s = 0.0;  // none: the node budget stops it
  EXPECT_TRUE(options.invalid_reason().empty());
  options.max_nodes = -1;
  EXPECT_FALSE(options.invalid_reason().empty());
  const auto c = testing::random_case(1, 3, false);
  EXPECT_THROW(solve_milp(c.instance, c.travel, options), std::invalid_argument);
}

// The compact MILP models one route per vehicle, no deadlines, makespan and distance: for anything else it
// refuses, naming what it does not model, instead of proving "optimal" a plan of another problem.
TEST(Milp, RefusesWhatItDoesNotModelNamingIt) {
  const auto paper = testing::random_case(11, 4, false);
  EXPECT_TRUE(milp_unsupported(paper.instance, Objective::makespan).empty());
  const auto expect_refusal = [](const testing::Case& c, Objective o, const std::string& named) {
    MilpOptions options;
    options.objective = o;
    try {
      solve_milp(c.instance, c.travel, options);
      ADD_FAILURE() << "expected std::invalid_argument naming " << named;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
  };
  expect_refusal(paper, Objective::latency, "latency objective");
  Instance::Data d = paper.instance.data();
  d.vehicle_types[1].sorties = 2;
  const testing::Case sorties{Instance(d), paper.travel};
  expect_refusal(sorties, Objective::distance, "several sorties per vehicle (ugv may fly 2)");
  d.vehicle_types[1].sorties = 1;
  d.tasks[2].deadline_s = 1e4;
  const testing::Case deadline{Instance(d), paper.travel};
  expect_refusal(deadline, Objective::makespan, "deadlines (T3 has one)");
  // Vehicles ready at different times and tasks released later: modelled (the routes timed from the ready
  // times, with waits), for both objectives; a common ready time without releases only shifts every finish.
  d.tasks[2].deadline_s = no_deadline;
  d.vehicle_types[0].ready_s = 100.0;
  const testing::Case staggered{Instance(d), paper.travel};
  EXPECT_TRUE(milp_unsupported(staggered.instance, Objective::makespan).empty());
  EXPECT_TRUE(milp_unsupported(staggered.instance, Objective::distance).empty());
  d.tasks[1].release_s = 300.0;
  EXPECT_TRUE(milp_unsupported(Instance(d), Objective::makespan).empty());
  EXPECT_TRUE(milp_unsupported(Instance(d), Objective::distance).empty());
}

// Stopped by the node budget, not the clock: two runs give the same incumbent, bound and routes, and the
// budget is recorded. (It used to stop at a hidden 60 s of wall clock, so runs differed.)
TEST(Milp, ANodeBudgetStopsItReproducibly) {
  const auto c = testing::random_case(7, 10, false);
  MilpOptions options;
  options.max_nodes = 3;
  options.tie_break = false;
  const MilpResult a = solve_milp(c.instance, c.travel, options);
  const MilpResult b = solve_milp(c.instance, c.travel, options);
  EXPECT_EQ(a.solve.assignment.routes, b.solve.assignment.routes);
  EXPECT_EQ(a.incumbent, b.incumbent);
  EXPECT_EQ(a.best_bound, b.best_bound);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_LE(a.nodes, 3 + 1);
  const MethodValue* nodes = find_method(a.solve.method, "milp.max_nodes");
  ASSERT_NE(nodes, nullptr);
  EXPECT_EQ(std::get<std::int64_t>(*nodes), 3);
  EXPECT_EQ(find_method(a.solve.method, "time_limit_s"), nullptr);
}

}  // namespace
}  // namespace rescueplan::exact
