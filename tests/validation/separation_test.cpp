#include <gtest/gtest.h>

#include <algorithm>

#include "core/random.h"

#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "validation/separation.h"
#include "validation/validate.h"

namespace rescueplan::validation {
namespace {

TimedPath line(geometry::Point a, geometry::Point b, double t0, double t1) { return {{a, b}, {t0, t1}}; }

TEST(Separation, CrossingPathsAtTheSameMomentAreFoundAtTheirClosestApproach) {
  // A goes east along y = 0, B north along x = 1000; both reach (1000, 0) at t = 100.
  const TimedPath a = line({0, 0}, {2000, 0}, 0, 200);
  const TimedPath b = line({1000, -1000}, {1000, 1000}, 0, 200);
  const auto found = close_approaches(a, b, {-5000, -5000}, 10, 50);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].time_s, 100.0, 1e-9);
  EXPECT_NEAR(found[0].distance_m, 0.0, 1e-9);
}

TEST(Separation, SamePlaceAtDifferentTimesIsNoConflict) {
  const TimedPath a = line({0, 0}, {2000, 0}, 0, 200);
  const TimedPath b = line({1000, -1000}, {1000, 1000}, 150, 350);  // at (1000, 0) at t = 250, A long gone
  EXPECT_TRUE(close_approaches(a, b, {-5000, -5000}, 10, 50).empty());
}

TEST(Separation, NearTheBaseIsSkipped) {
  const TimedPath a = line({0, 0}, {0, 100}, 0, 10);
  const TimedPath b = line({0, 0}, {10, 100}, 0, 10);
  EXPECT_TRUE(close_approaches(a, b, {0, 0}, 500, 50).empty());
}

TEST(Separation, TwoAircraftOnOneRouteAreWarnedNotViolated) {
  const Instance instance = read_scenario("tests/data/validation/Scenario.json");
  Plan plan = read_plan("tests/data/validation/Valid.json");
  Route copy = plan.routes[0];
  ASSERT_EQ(copy.vehicle, "uav-1");
  copy.vehicle = "uav-2";
  copy.tasks.clear();  // it flies along without serving: the tasks stay served once
  plan.routes.push_back(copy);
  plan.summary.total_distance_m += copy.distance_m;
  plan.summary.energy_j += copy.distance_m;
  plan.routes.back().duration_s = copy.distance_m / 16.6667;
  const ValidationReport r = validate_plan(instance, plan);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_TRUE(has_code(r.warnings[0], ViolationCode::separation));
  for (const Violation& v : r.violations) EXPECT_FALSE(has_code(v, ViolationCode::separation));
}

// A random flight: legs of random length (some kilometres long, as unsmoothed geodesic paths have, some a
// few metres, as smoothed ones), a wait at some points, starting near `centre` at a random time.
TimedPath random_flight(Rng& rng, geometry::Point centre) {
  TimedPath p;
  geometry::Point at{centre.x + rng.uniform(-300, 300), centre.y + rng.uniform(-300, 300)};
  double t = rng.uniform(0, 100);
  p.points.push_back(at);
  p.times.push_back(t);
  const int legs = 1 + static_cast<int>(rng.uniform(0, 30));
  for (int k = 0; k < legs; ++k) {
    const double len = rng.bernoulli(0.3) ? rng.uniform(500, 3000) : rng.uniform(1, 40);
    const double heading = rng.uniform(0, 6.283185307179586);
    at = {at.x + len * std::cos(heading), at.y + len * std::sin(heading)};
    t += len / rng.uniform(5, 20);
    p.points.push_back(at);
    p.times.push_back(t);
    if (rng.bernoulli(0.2)) {
      t += rng.uniform(1, 60);
      p.points.push_back(at);
      p.times.push_back(t);
    }
  }
  return p;
}

TEST(Separation, CandidatePairsHoldEveryPairWithACloseApproach) {
  Rng rng(17);
  int close_pairs = 0;
  std::size_t candidates = 0, all_pairs = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<TimedPath> flights;
    const int n = 2 + static_cast<int>(rng.uniform(0, 12));
    for (int k = 0; k < n; ++k) flights.push_back(random_flight(rng, {rng.uniform(-2000, 2000), 0.0}));
    std::vector<const TimedPath*> paths;
    for (const TimedPath& f : flights) paths.push_back(&f);
    const geometry::Point base{0, 0};
    const auto pairs = candidate_pairs(paths, base, 100, 50);
    for (std::size_t i = 0; i < flights.size(); ++i)
      for (std::size_t j = i + 1; j < flights.size(); ++j) {
        ++all_pairs;
        if (close_approaches(flights[i], flights[j], base, 100, 50).empty()) continue;
        ++close_pairs;
        EXPECT_TRUE(std::binary_search(pairs.begin(), pairs.end(), std::pair{i, j})) << "trial " << trial << " pair " << i << "," << j;
      }
    candidates += pairs.size();
  }
  EXPECT_GT(close_pairs, 20);         // the property is exercised
  EXPECT_LT(candidates, all_pairs);   // and the grid prunes
}

TEST(Separation, VehiclesFarApartOrApartInTimeAreNoCandidates) {
  const TimedPath a = line({1000, 0}, {3000, 0}, 0, 200);
  const TimedPath b = line({1000, 5000}, {3000, 5000}, 0, 200);      // 5 km north, same time
  const TimedPath c = line({1000, 0}, {3000, 0}, 500, 700);          // a's path, long after a
  const TimedPath d = line({0, 0}, {0, 90}, 0, 10);                  // inside the base zone throughout
  const TimedPath e = line({0, 10}, {0, 80}, 0, 10);
  const std::vector<const TimedPath*> paths{&a, &b, &c, &d, &e};
  EXPECT_TRUE(candidate_pairs(paths, {0, 0}, 100, 50).empty());
  const TimedPath f = line({2000, -1000}, {2000, 1000}, 0, 200);     // crosses a at t = 100
  const std::vector<const TimedPath*> crossing{&a, &f};
  EXPECT_EQ(candidate_pairs(crossing, {0, 0}, 100, 50), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1}}));
}

// A few short paths: every pair (cheaper than the grid); many long ones: the grid's candidates.
TEST(Separation, PairsToCompareAreEveryPairOfAFewPathsAndTheGridsOfMany) {
  Rng rng(23);
  std::vector<TimedPath> few;
  for (int k = 0; k < 4; ++k) few.push_back(random_flight(rng, {rng.uniform(-2000, 2000), 0.0}));
  std::vector<const TimedPath*> paths;
  for (const TimedPath& f : few) paths.push_back(&f);
  const std::vector<std::pair<std::size_t, std::size_t>> all{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(pairs_to_compare(paths, {0, 0}, 100, 50), all);

  std::vector<TimedPath> many;
  while (many.size() < 300) many.push_back(random_flight(rng, {rng.uniform(-2000, 2000), 0.0}));
  paths.clear();
  for (const TimedPath& f : many) paths.push_back(&f);
  EXPECT_EQ(pairs_to_compare(paths, {0, 0}, 100, 50), candidate_pairs(paths, {0, 0}, 100, 50));
}

}  // namespace
}  // namespace rescueplan::validation
