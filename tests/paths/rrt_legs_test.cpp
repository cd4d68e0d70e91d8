// Informed-RRT* legs: exact validity of every returned polyline, exact ends, length against the exact
// geodesic, air/ground obstacle sets, reproducibility with an iteration budget. No timed assertions: every
// test that plans uses an iteration budget.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "formulation/load_instance.h"
#include "geometry/obstacle_field.h"
#include "paths/rrt_legs.h"

namespace rescueplan::paths {
namespace {

using geometry::Point;

// A 2 km x 2 km square, base at `base`, one task per point, one UAV and one UGV, no safety distance.
Instance scene(std::vector<Obstacle> obstacles, std::vector<Point> tasks, Point base = {-500.0, 0.0}) {
  Instance::Data d;
  d.name = "rrt-test";
  d.bounds = {{-1000.0, -1000.0}, {1000.0, 1000.0}};
  d.base = base;
  d.obstacles = std::move(obstacles);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    Task task;
    task.id = fmt::format("T{}", k + 1);  // fmt: GCC 12 warns (-Wrestrict) on "T" + std::to_string here
    task.position = tasks[k];
    task.demand_kg = 1.0;
    d.tasks.push_back(std::move(task));
  }
  d.vehicle_types.push_back({"uav", VehicleKind::air, 1, 10.0, 1e6, 10.0, 1.0, 0.0});
  d.vehicle_types.push_back({"ugv", VehicleKind::ground, 1, 5.0, 1e6, 100.0, 1.0, 0.0});
  return Instance(std::move(d));
}

RrtOptions iterations(std::uint64_t n, std::uint64_t seed = 1) {
  RrtOptions options;
  options.iterations = n;
  options.seed = seed;
  return options;
}

// The contract of every returned leg: exact ends, every segment clear by the exact test, no shorter than
// the geodesic.
void expect_valid_leg(const Instance& instance, const geometry::Polyline& path, const LegReport& report) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), instance.location(report.from));
  EXPECT_EQ(path.back(), instance.location(report.to));
  const geometry::ObstacleField field(instance.blocking_discs(report.kind));
  for (std::size_t i = 1; i < path.size(); ++i)
    EXPECT_TRUE(field.is_clear(path[i - 1], path[i])) << brief_report(report) << ", segment " << i;
  EXPECT_GE(geometry::length(path), report.geodesic_length_m - 1e-9) << brief_report(report);
  EXPECT_DOUBLE_EQ(report.length_m, geometry::length(path));
  EXPECT_EQ(report.waypoints, path.size());
}

TEST(RrtOptions, SayWhatIsWrong) {
  EXPECT_EQ(RrtOptions{}.invalid_reason(), "");
  RrtOptions o;
  o.time_budget_s = 0.0;
  EXPECT_NE(o.invalid_reason().find("rrt.time_budget_s"), std::string::npos);
  o.iterations = 100;  // the time budget is then unused
  EXPECT_EQ(o.invalid_reason(), "");
  o.goal_bias = 1.5;
  EXPECT_NE(o.invalid_reason().find("rrt.goal_bias"), std::string::npos);
  o.goal_bias = 0.05;
  o.range_factor = -1.0;
  EXPECT_NE(o.invalid_reason().find("rrt.range_factor"), std::string::npos);
  const Instance instance = scene({}, {{500.0, 0.0}});
  EXPECT_THROW(RrtLegs(instance, o), std::invalid_argument);
}

TEST(RrtLegs, ClearStraightLegReturnsAtOnceWithoutPlanning) {
  const Instance instance = scene({{{0.0, 600.0}, 200.0, Blocks::all}}, {{500.0, 0.0}});
  const RrtLegs legs(instance, iterations(1000));
  const geometry::Polyline path = legs.leg(VehicleKind::ground, 0, 1);
  EXPECT_EQ(path, (geometry::Polyline{{-500.0, 0.0}, {500.0, 0.0}}));
  const auto reports = legs.reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].status, LegStatus::straight);
  EXPECT_EQ(reports[0].leg_seed, 0u);  // not planned
  EXPECT_EQ(reports[0].iterations, 0u);
  EXPECT_NEAR(reports[0].geodesic_length_m, 1000.0, 1e-9);
  EXPECT_NEAR(reports[0].gap_percent, 0.0, 1e-9);
}

TEST(RrtLegs, DiscBetweenThePointsForcesADetourCloseToTheGeodesic) {
  const Instance instance = scene({{{0.0, 0.0}, 200.0, Blocks::all}}, {{500.0, 0.0}});
  const RrtLegs legs(instance, iterations(10000));
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground}) {
    const RrtLeg leg = legs.plan(kind, 0, 1);
    ASSERT_EQ(leg.report.status, LegStatus::solved) << brief_report(leg.report);
    expect_valid_leg(instance, leg.path, leg.report);
    EXPECT_GE(leg.path.size(), 3u);  // not the straight line
    EXPECT_GT(leg.report.length_m, 1000.0);
    EXPECT_LT(leg.report.gap_percent, 10.0) << brief_report(leg.report);
    EXPECT_LE(leg.report.length_m, leg.report.rrt_length_m + 1e-9);  // post-processing never lengthens
    EXPECT_LE(leg.report.waypoints, leg.report.rrt_waypoints);
  }
}

TEST(RrtLegs, AirIgnoresGroundObstacles) {
  const Instance instance = scene({{{0.0, 0.0}, 200.0, Blocks::ground}}, {{500.0, 0.0}});
  const RrtLegs legs(instance, iterations(5000));
  const geometry::Polyline air = legs.leg(VehicleKind::air, 0, 1);
  EXPECT_EQ(air.size(), 2u);
  const geometry::Polyline ground = legs.leg(VehicleKind::ground, 0, 1);
  EXPECT_GE(ground.size(), 3u);
  const auto reports = legs.reports();
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[0].kind, VehicleKind::air);
  EXPECT_EQ(reports[0].status, LegStatus::straight);
  EXPECT_EQ(reports[1].status, LegStatus::solved);
  expect_valid_leg(instance, ground, reports[1]);
}

TEST(RrtLegs, NoSolutionWithinBudgetIsReportedAndThrown) {
  // One iteration adds at most one vertex: a blocked straight line needs at least two segments.
  const Instance instance = scene({{{0.0, 0.0}, 200.0, Blocks::all}}, {{500.0, 0.0}});
  const RrtLegs legs(instance, iterations(1));
  try {
    (void)legs.leg(VehicleKind::ground, 0, 1);
    FAIL() << "expected UnsolvedLeg";
  } catch (const UnsolvedLeg& e) {
    EXPECT_EQ(e.report().status, LegStatus::timeout);
    EXPECT_NE(std::string(e.what()).find("no solution within 1 iterations"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)legs.leg(VehicleKind::ground, 0, 1), UnsolvedLeg);  // cached, still unsolved
  const auto reports = legs.reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_FALSE(reports[0].solved());
  EXPECT_TRUE(std::isinf(reports[0].length_m));
}

TEST(RrtLegs, EnclosedTaskIsInfeasibleWithoutPlanning) {
  // A ring of overlapping discs around the task: reachable by air only.
  std::vector<Obstacle> ring;
  for (int k = 0; k < 12; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 12.0;
    ring.push_back({{500.0 + 200.0 * std::cos(t), 200.0 * std::sin(t)}, 100.0, Blocks::ground});
  }
  const Instance instance = scene(ring, {{500.0, 0.0}});
  const RrtLegs legs(instance, iterations(1000));
  const RrtLeg ground = legs.plan(VehicleKind::ground, 0, 1);
  EXPECT_EQ(ground.report.status, LegStatus::infeasible);
  EXPECT_TRUE(ground.path.empty());
  EXPECT_EQ(ground.report.leg_seed, 0u);
  EXPECT_THROW((void)legs.leg(VehicleKind::ground, 1, 0), UnsolvedLeg);
  EXPECT_EQ(legs.leg(VehicleKind::air, 0, 1).size(), 2u);
}

// Three discs and four tasks: several legs need a detour.
Instance cluttered() {
  return scene({{{0.0, 0.0}, 200.0, Blocks::all},
                {{300.0, 450.0}, 150.0, Blocks::all},
                {{-250.0, -450.0}, 180.0, Blocks::ground}},
               {{500.0, 0.0}, {0.0, 700.0}, {0.0, -800.0}, {600.0, 600.0}});
}

TEST(RrtLegs, ReproducibleWithAnIterationBudgetAndIndependentOfOrder) {
  const Instance instance = cluttered();
  const RrtOptions options = iterations(1500, 42);
  const RrtLegs first(instance, options), second(instance, options);
  std::vector<std::tuple<VehicleKind, std::size_t, std::size_t>> asked;
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground})
    for (std::size_t i = 0; i <= instance.num_tasks(); ++i)
      for (std::size_t j = 0; j <= instance.num_tasks(); ++j)
        if (i != j) asked.emplace_back(kind, i, j);
  std::size_t planned = 0;
  for (const auto& [kind, i, j] : asked) (void)first.leg(kind, i, j);
  for (auto it = asked.rbegin(); it != asked.rend(); ++it) (void)second.leg(std::get<0>(*it), std::get<1>(*it), std::get<2>(*it));
  for (const auto& [kind, i, j] : asked) {
    EXPECT_EQ(first.leg(kind, i, j), second.leg(kind, i, j)) << rescueplan::to_string(kind) << " " << i << "->" << j;
    const RrtLeg again = first.plan(kind, i, j);  // afresh, after many other legs
    EXPECT_EQ(again.path, first.leg(kind, i, j));
    if (again.report.status == LegStatus::solved) ++planned;
  }
  EXPECT_GE(planned, 4u);  // the scene really exercises the planner
}

TEST(RrtLegs, DifferentSeedsGiveDifferentTrees) {
  const Instance instance = cluttered();
  const RrtLeg a = RrtLegs(instance, iterations(500, 1)).plan(VehicleKind::ground, 0, 1);
  const RrtLeg b = RrtLegs(instance, iterations(500, 2)).plan(VehicleKind::ground, 0, 1);
  ASSERT_TRUE(a.report.solved() && b.report.solved());
  EXPECT_NE(a.report.leg_seed, b.report.leg_seed);
  EXPECT_NE(a.report.rrt_length_m, b.report.rrt_length_m);
}

TEST(RrtLegs, EveryLegOfThePaperScenarioIsValid) {
  const Instance instance = load_instance("data/scenarios/paper-15.json");
  const RrtLegs legs(instance, iterations(800, 7));
  std::size_t solved = 0;
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground})
    for (std::size_t i = 0; i <= instance.num_tasks(); ++i)
      for (std::size_t j = 0; j <= instance.num_tasks(); ++j) {
        if (i == j) continue;
        const geometry::Polyline path = legs.leg(kind, i, j);  // throws if unsolved: fails the test
        (void)path;
      }
  for (const LegReport& r : legs.reports()) {
    expect_valid_leg(instance, legs.leg(r.kind, r.from, r.to), r);
    if (r.status == LegStatus::solved) ++solved;
  }
  EXPECT_GT(solved, 0u);
}

TEST(RemoveRedundantWaypoints, KeepsOnlyTheCornersTheObstaclesNeed) {
  const geometry::ObstacleField empty;
  const geometry::Polyline zigzag{{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}};
  EXPECT_EQ(remove_redundant_waypoints(zigzag, empty), (geometry::Polyline{{0, 0}, {4, 0}}));

  const geometry::ObstacleField disc({{{2.0, 0.0}, 0.5}});
  const geometry::Polyline around{{0, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 0}};
  const geometry::Polyline kept = remove_redundant_waypoints(around, disc);
  EXPECT_EQ(kept.front(), around.front());
  EXPECT_EQ(kept.back(), around.back());
  EXPECT_LT(kept.size(), around.size());
  EXPECT_GE(kept.size(), 3u);
  EXPECT_TRUE(disc.is_clear(std::span<const Point>(kept)));
  EXPECT_LE(geometry::length(kept), geometry::length(around));
  EXPECT_EQ(remove_redundant_waypoints({{0, 0}, {1, 0}}, disc).size(), 2u);
}

}  // namespace
}  // namespace rescueplan::paths
