// The search decides "within the payload" as the evaluator and the validator do (formulation/tolerance.h):
// six demands that sum to 50.00000000000001 kg, left to right, fit a 50 kg vehicle for all of them. Strict
// comparisons in the search once penalised and split such a route, which the validator accepts.

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/route_cost.h"
#include "formulation/scenario_io.h"
#include "formulation/tolerance.h"
#include "heuristics/fitness.h"
#include "heuristics/memetic/cost_evaluator.h"
#include "heuristics/repair.h"
#include "heuristics/routes.h"
#include "paper_instances.h"

namespace rescueplan::heuristics {
namespace {

Instance one_vehicle_on_a_line(const std::vector<double>& demands) {
  std::string tasks;
  for (std::size_t k = 0; k < demands.size(); ++k) {
    char demand[32];
    std::snprintf(demand, sizeof demand, "%.17g", demands[k]);
    if (k) tasks += ",";
    tasks += "{\"id\": \"T" + std::to_string(k + 1) + "\", \"position\": [";
    tasks += std::to_string(100 * (k + 1));
    tasks += ", 0], \"demand\": ";
    tasks += demand;
    tasks += "}";
  }
  std::string json = R"({"name": "load-round-off", "bounds": [[-1000, -1000], [1000, 1000]], "base": [0, 0],
    "safety_distance": 0, "obstacles": [], "tasks": [)";
  json += tasks;
  json += R"(], "vehicle_types": [{"name": "ugv", "kind": "ground", "count": 2, "speed": 5, "range": 100000, "payload": 50}]})";
  return parse_scenario(json, "load-round-off");
}

TEST(SearchLimitTolerance, ARouteOverThePayloadByRoundOffFitsAndIsNotPenalised) {
  const Instance instance = one_vehicle_on_a_line({0.4, 15.1, 5.1, 2.3, 12.5, 14.6});
  const TravelMatrices travel = testing::euclidean(instance);
  const std::vector<std::size_t> all{0, 1, 2, 3, 4, 5};
  ASSERT_EQ(route_load(instance, all), 50.00000000000001);
  ASSERT_TRUE(within_limit(route_load(instance, all), 50.0));
  EXPECT_TRUE(route_fits(instance, travel, 0, all));
  const Routes routes{all, {}};
  const Penalties penalties{};
  EXPECT_EQ(penalised_fitness(instance, travel, routes, Objective::makespan, penalties),
            objective_value(instance, travel, routes, Objective::makespan));
  Routes repaired = routes;
  EXPECT_TRUE(repair_routes(instance, travel, repaired));
  EXPECT_EQ(repaired, routes);  // nothing moved to the second vehicle
}

TEST(SearchLimitTolerance, AnOverloadOfATenMillionthStillDoesNotFit) {
  const Instance instance = one_vehicle_on_a_line({0.4, 15.1, 5.1, 2.3, 12.5, 14.600005});
  const TravelMatrices travel = testing::euclidean(instance);
  const std::vector<std::size_t> all{0, 1, 2, 3, 4, 5};
  EXPECT_FALSE(route_fits(instance, travel, 0, all));
  Routes repaired{all, {}};
  EXPECT_TRUE(repair_routes(instance, travel, repaired));
  EXPECT_FALSE(repaired[1].empty());
}

TEST(SearchLimitTolerance, TheMemeticCostSeesNoExcessInRoundOff) {
  memetic::VehicleProfile vehicle;
  vehicle.payload_kg = 50.0;
  vehicle.range_m = 1000.0;
  const memetic::RouteStats round_off{1000.0 * (1.0 + 1e-12), 50.00000000000001, 0.0};
  EXPECT_EQ(memetic::CostEvaluator::load_excess(round_off, vehicle), 0.0);
  EXPECT_EQ(memetic::CostEvaluator::range_excess(round_off, vehicle), 0.0);
  const memetic::RouteStats over{1000.001, 50.000005, 0.0};
  EXPECT_NEAR(memetic::CostEvaluator::load_excess(over, vehicle), 5e-6, 1e-12);
  EXPECT_NEAR(memetic::CostEvaluator::range_excess(over, vehicle), 1e-3, 1e-9);
}

}  // namespace
}  // namespace rescueplan::heuristics
