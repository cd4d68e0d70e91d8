#include "formulation/exact/exact_dp.h"

#include <gtest/gtest.h>

#include "brute_force.h"
#include "formulation/benchmark_io.h"

namespace rescueplan::exact {
namespace {

using testing::brute_force;
using testing::random_case;

void expect_matches_brute_force(const testing::Case& c, Objective objective, const std::string& label) {
  const auto brute = brute_force(c.instance, c.travel, objective);
  const SolveResult dp = solve_exact_dp(c.instance, c.travel, {objective});
  if (!brute) {
    EXPECT_EQ(dp.status, PlanStatus::infeasible) << label;
    EXPECT_FALSE(dp.reason.empty()) << label;
    return;
  }
  ASSERT_EQ(dp.status, PlanStatus::optimal) << label << ": " << dp.reason;
  ASSERT_TRUE(dp.cost.feasible) << label << ": " << dp.cost.reason;
  EXPECT_NEAR(dp.cost.makespan_s, brute->makespan_s, 1e-9 * brute->makespan_s) << label;
  EXPECT_NEAR(dp.cost.total_distance_m, brute->distance_m, 1e-9 * brute->distance_m) << label;
}

TEST(ExactDp, MatchesBruteForceOnRandomEuclideanScenarios) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto c = random_case(seed, 4 + seed % 4, false);
    for (Objective o : {Objective::makespan, Objective::distance})
      expect_matches_brute_force(c, o, c.instance.name() + " " + to_string(o));
  }
}

TEST(ExactDp, MatchesBruteForceWhenAirAndGroundMatricesDiffer) {
  for (std::uint64_t seed = 100; seed < 130; ++seed) {
    const auto c = random_case(seed, 4 + seed % 5, true);
    for (Objective o : {Objective::makespan, Objective::distance})
      expect_matches_brute_force(c, o, c.instance.name() + " perturbed " + to_string(o));
  }
}

TEST(ExactDp, NamesTheTaskNoVehicleCanServe) {
  auto c = random_case(3, 5, false);
  Instance::Data d = c.instance.data();
  for (Task& t : d.tasks) t.position = 0.3 * t.position;  // within 430 m of the base ...
  d.tasks[2].position = {990.0, 990.0};                  // ... but T3, 2.8 km there and back
  for (VehicleType& t : d.vehicle_types) t.range_m = 2000.0;
  const Instance instance(std::move(d));
  const SolveResult r = solve_exact_dp(instance, travel_matrices(instance, DistanceModel::euclidean), {});
  EXPECT_EQ(r.status, PlanStatus::infeasible);
  EXPECT_NE(r.reason.find("no vehicle can serve T3"), std::string::npos) << r.reason;
}

TEST(ExactDp, RefusesInstancesBeyondItsLimitNamingTheOption) {
  const auto c = random_case(5, 8, false);
  ExactDpOptions options;
  options.max_tasks = 7;
  try {
    solve_exact_dp(c.instance, c.travel, options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_tasks"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("limit of 7"), std::string::npos) << e.what();
  }
  options.max_tasks = 99;
  EXPECT_FALSE(options.invalid_reason().empty());
}

// CVRPLIB: a fixed fleet, unlimited range, the file's capacity; the DP must reach the published optimum.
void expect_cvrplib_optimum(const char* file, double optimum) {
  const Instance instance = read_benchmark(std::string(RESCUEPLAN_TEST_DATA_DIR) + "/benchmarks/cvrp/" + file, {});
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  const SolveResult r = solve_exact_dp(instance, travel, {Objective::distance});
  ASSERT_EQ(r.status, PlanStatus::optimal) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost.total_distance_m, optimum);
}

TEST(ExactDp, ReachesTheOptimumOfP_n16_k8) { expect_cvrplib_optimum("P-n16-k8.vrp", 450.0); }
TEST(ExactDp, ReachesTheOptimumOfE_n13_k4) { expect_cvrplib_optimum("E-n13-k4.vrp", 247.0); }

}  // namespace
}  // namespace rescueplan::exact
