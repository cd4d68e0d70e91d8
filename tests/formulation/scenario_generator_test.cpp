// The scenario generator: deterministic from its options, and every scenario it returns is one the paper's
// setup allows and the fleet can serve (by geodesic distances when there are obstacles).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "formulation/constructive_check.h"
#include "formulation/scenario_generator.h"
#include "formulation/scenario_io.h"
#include "tests/formulation/test_data.h"

namespace rescueplan {
namespace {

GeneratorOptions options(int tasks, int uavs, int ugvs, int obstacles, std::uint64_t seed) {
  GeneratorOptions o;
  o.tasks = tasks;
  o.uavs = uavs;
  o.ugvs = ugvs;
  o.obstacles = obstacles;
  o.seed = seed;
  return o;
}


struct Case {
  const char* name;
  GeneratorOptions options;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class GeneratedScenario : public ::testing::TestWithParam<Case> {};

TEST_P(GeneratedScenario, SameOptionsGiveByteIdenticalJson) {
  const GeneratorOptions& o = GetParam().options;
  EXPECT_EQ(scenario_to_json(generate_scenario(o)), scenario_to_json(generate_scenario(o)));
}

TEST_P(GeneratedScenario, DifferentSeedsGiveDifferentScenarios) {
  GeneratorOptions o = GetParam().options;
  o.name = "fixed";  // the default name contains the seed; compare the content
  const std::string first = scenario_to_json(generate_scenario(o));
  o.seed += 1;
  EXPECT_NE(scenario_to_json(generate_scenario(o)), first);
}

TEST_P(GeneratedScenario, LoadsBackToTheSameJson) {
  const GeneratorOptions& o = GetParam().options;
  const std::string json = scenario_to_json(generate_scenario(o));
  EXPECT_EQ(scenario_to_json(parse_scenario(json, "generated.json")), json);
}

TEST_P(GeneratedScenario, HasTheRequestedCounts) {
  const GeneratorOptions& o = GetParam().options;
  const Instance s = generate_scenario(o);
  EXPECT_EQ(s.num_tasks(), static_cast<std::size_t>(o.tasks));
  EXPECT_EQ(s.obstacles().size(), static_cast<std::size_t>(o.obstacles));
  ASSERT_EQ(s.vehicle_types().size(), 2u);
  EXPECT_EQ(s.vehicle_types()[0].name, "uav");
  EXPECT_EQ(s.vehicle_types()[0].count, o.uavs);
  EXPECT_EQ(s.vehicle_types()[1].name, "ugv");
  EXPECT_EQ(s.vehicle_types()[1].count, o.ugvs);
  EXPECT_EQ(s.vehicles().size(), static_cast<std::size_t>(o.uavs + o.ugvs));
  EXPECT_EQ(s.name(), "generated-" + std::to_string(o.tasks) + "-s" + std::to_string(o.seed));
  EXPECT_DOUBLE_EQ(s.safety_distance_m(), o.safety_distance_m);
}

TEST_P(GeneratedScenario, TasksLieWithinSevenKilometresOfTheBase) {
  const GeneratorOptions& o = GetParam().options;
  const Instance s = generate_scenario(o);
  for (const Task& t : s.tasks()) {
    const double r = geometry::distance(t.position, s.base());
    EXPECT_LE(r, 7000.0) << t.id;
    EXPECT_GE(r, o.task_min_radius_m) << t.id;
  }
}

TEST_P(GeneratedScenario, AtLeastOneTaskIsTooHeavyForAUav) {
  const GeneratorOptions& o = GetParam().options;
  ASSERT_GE(o.tasks, 3) << "the generator promises a heavy task only from 3 tasks on";
  const Instance s = generate_scenario(o);
  EXPECT_TRUE(std::any_of(s.tasks().begin(), s.tasks().end(), [](const Task& t) { return t.demand_kg > 5.0; }));
}

TEST_P(GeneratedScenario, EveryTaskIsServableAloneBySomeType) {
  const GeneratorOptions& o = GetParam().options;
  const Instance s = generate_scenario(o);
  const auto servable = servable_types(s, travel_matrices(s, DistanceModel::geodesic));
  for (std::size_t t = 0; t < s.num_tasks(); ++t) EXPECT_FALSE(servable[t].empty()) << s.tasks()[t].id;
}

TEST_P(GeneratedScenario, ConstructiveAssignmentSucceeds) {
  const GeneratorOptions& o = GetParam().options;
  const Instance s = generate_scenario(o);
  const ConstructiveResult c = constructive_assignment(s);
  EXPECT_TRUE(c.feasible) << c.reason;
  std::size_t served = 0;
  for (const auto& route : c.routes) served += route.size();
  EXPECT_EQ(served, s.num_tasks());
}

INSTANTIATE_TEST_SUITE_P(
    Setups, GeneratedScenario,
    ::testing::Values(Case{"Paper15NoObstaclesSeed1", options(15, 10, 5, 0, 1)},
                      Case{"Paper15NoObstaclesSeed2", options(15, 10, 5, 0, 2)},
                      Case{"Small3NoObstacles", options(3, 1, 1, 0, 11)},
                      Case{"Large40NoObstacles", options(40, 10, 5, 0, 5)},
                      Case{"Paper15FiveObstaclesSeed1", options(15, 10, 5, 5, 1)},
                      Case{"Paper15FiveObstaclesSeed3", options(15, 10, 5, 5, 3)},
                      Case{"TwoObstacles", options(8, 3, 2, 2, 4)},
                      Case{"ManyObstacles", options(30, 10, 5, 20, 6)}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// A fleet that cannot serve the tasks is refused after a number of draws that shrinks with the size, so that
// a hopeless large request ends instead of building hundreds of large geodesic matrices.
TEST(ScenarioGenerator, HopelessRequestsAreRefusedAfterFewerDrawsWhenLarge) {
  GeneratorOptions small = options(30, 1, 1, 0, 1);
  small.mission = true;
  small.uav_sorties = small.ugv_sorties = 1;
  try {
    generate_scenario(small);
    FAIL() << "one UAV and one UGV with one sortie each served 30 tasks";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("in 200 draws"), std::string::npos) << e.what();
  }
  GeneratorOptions large = small;
  large.tasks = 1000;
  try {
    generate_scenario(large);
    FAIL() << "one UAV and one UGV with one sortie each served 1,000 tasks";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("in 20 draws"), std::string::npos) << e.what();
  }
}

TEST(ScenarioGenerator, ObstaclesOfBothKindsWhenThereAreTwoOrMore) {
  for (int obstacles : {2, 3, 5, 20})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Instance s = generate_scenario(options(15, 10, 5, obstacles, seed));
      const auto all = std::count_if(s.obstacles().begin(), s.obstacles().end(),
                                     [](const Obstacle& ob) { return ob.blocks == Blocks::all; });
      EXPECT_GE(all, 1) << obstacles << " obstacles, seed " << seed;
      EXPECT_LE(all, obstacles - 1) << obstacles << " obstacles, seed " << seed;
    }
}

// Many seeds, obstacle-free: the radius and heavy-task promises hold for every one of them.
TEST(ScenarioGenerator, PromisesHoldOverManySeedsWithoutObstacles) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Instance s = generate_scenario(options(15, 10, 5, 0, seed));
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (const Task& t : s.tasks()) {
      EXPECT_LE(geometry::norm(t.position), 7000.0) << t.id;
      EXPECT_GE(geometry::norm(t.position), 1000.0) << t.id;
    }
    EXPECT_TRUE(std::any_of(s.tasks().begin(), s.tasks().end(), [](const Task& t) { return t.demand_kg > 5.0; }));
  }
}

TEST(ScenarioGenerator, InvalidOptionsSayWhatIsWrong) {
  EXPECT_EQ(options(15, 10, 5, 5, 1).invalid_reason(), "");
  EXPECT_EQ(options(-1, 10, 5, 5, 1).invalid_reason(), "--tasks must be >= 0");
  EXPECT_EQ(options(15, -1, 5, 5, 1).invalid_reason(), "--uavs and --ugvs must be >= 0");
  EXPECT_EQ(options(15, 0, 0, 5, 1).invalid_reason(), "the fleet is empty: give --uavs or --ugvs");
  EXPECT_EQ(options(15, 10, 5, -1, 1).invalid_reason(), "--obstacles must be >= 0");
  EXPECT_EQ(options(15, 10, 5, 201, 1).invalid_reason(), "--obstacles must be at most 200");
  EXPECT_EQ(options(5001, 10, 5, 0, 1).invalid_reason(), "--tasks must be at most 5000");
}

TEST(ScenarioGenerator, InvalidOptionsThrowInvalidArgument) {
  EXPECT_THROW(generate_scenario(options(-1, 10, 5, 0, 1)), std::invalid_argument);
  EXPECT_THROW(generate_scenario(options(15, 0, 0, 0, 1)), std::invalid_argument);
}

TEST(ScenarioGenerator, FleetTooSmallForTheTasksThrowsInvalidArgument) {
  // One UGV (50 kg, 25 km) cannot serve 40 tasks in one trip.
  try {
    generate_scenario(options(40, 0, 1, 0, 1));
    FAIL() << "one UGV served 40 tasks";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no feasible scenario"), std::string::npos) << e.what();
  }
}

// From three tasks on, every scenario has a task heavier than a UAV's 5 kg: without UGVs no draw can be
// served, which the options say at once rather than through a refused draw.
TEST(ScenarioGenerator, UavOnlyFleetForThreeOrMoreTasksIsInvalid) {
  EXPECT_NE(options(5, 3, 0, 0, 1).invalid_reason().find("--ugvs"), std::string::npos);
  try {
    generate_scenario(options(5, 3, 0, 0, 1));
    FAIL() << "a fleet without UGVs served a heavy task";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--ugvs"), std::string::npos) << e.what();
  }
}

TEST(ScenarioGenerator, NameOptionReplacesTheDefault) {
  GeneratorOptions o = options(4, 2, 1, 0, 3);
  o.name = "drill";
  EXPECT_EQ(generate_scenario(o).name(), "drill");
}

}  // namespace
}  // namespace rescueplan
