// The fast paths of mission route scoring give what the plain ones give, bit for bit: MissionRouteScorer
// (labels extended from routes with the same first tasks) against score_mission_route, the score cache's
// hits against fresh scores, and a trial undone (SearchSolution::undo_trial) against the routes before it.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "heuristics/memetic/mission_route.h"
#include "heuristics/memetic/mission_score_cache.h"
#include "heuristics/memetic/relocate.h"
#include "heuristics/memetic/search_data.h"
#include "heuristics/memetic/search_solution.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

bool same(const MissionRouteScore& a, const MissionRouteScore& b) {
  return a.feasible == b.feasible && a.duration_s == b.duration_s && a.distance_m == b.distance_m &&
         a.weighted_latency_s == b.weighted_latency_s && a.load_excess_kg == b.load_excess_kg &&
         a.time_excess_m == b.time_excess_m;
}

// Routes drawn one after another, each keeping a random prefix of the one before (as a move and split do)
// and ending in unused task nodes in random order.
std::vector<std::size_t> next_route(const std::vector<std::size_t>& last, std::size_t tasks, Rng& rng) {
  std::vector<std::size_t> route(last.begin(), last.begin() + static_cast<std::ptrdiff_t>(rng.below(last.size() + 1)));
  std::vector<std::size_t> rest;
  for (std::size_t node = 1; node <= tasks; ++node)
    if (std::find(route.begin(), route.end(), node) == route.end()) rest.push_back(node);
  rng.shuffle(rest);
  rest.resize(rng.below(rest.size() + 1));
  route.insert(route.end(), rest.begin(), rest.end());
  return route;
}

TEST(MissionScoring, ScorerEqualsTheRouteScoreBitForBit) {
  int feasible = 0, infeasible = 0, scenarios = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const std::optional<Instance> inst = testing::small_mission(seed, 9);
    if (!inst) continue;
    ++scenarios;
    const TravelMatrices tm = testing::euclidean(*inst);
    std::vector<const DistanceMatrix*> matrices;
    for (const VehicleType& t : inst->vehicle_types()) matrices.push_back(&tm.of(t.kind));
    Rng rng(seed);
    for (Objective objective : {Objective::latency, Objective::makespan, Objective::distance}) {
      MissionRouteScorer scorer(*inst, matrices, objective, 5000.0);
      std::vector<std::vector<std::size_t>> last(matrices.size());
      for (int step = 0; step < 400; ++step) {
        const std::size_t k = rng.below(std::uint64_t{matrices.size()});
        last[k] = next_route(last[k], inst->num_tasks(), rng);
        const VehicleType& type = inst->vehicle_types()[k];
        const MissionRouteScore got = scorer.score(k, last[k]);
        const MissionRouteScore expected = score_mission_route(*inst, type, *matrices[k], last[k], objective, 5000.0);
        ASSERT_TRUE(same(got, expected)) << "seed " << seed << " step " << step << " " << to_string(objective);
        if (last[k].empty()) continue;
        (got.feasible ? feasible : infeasible) += 1;
      }
    }
  }
  ASSERT_GT(scenarios, 3);
  EXPECT_GT(feasible, 300);
  EXPECT_GT(infeasible, 300);
}

TEST(MissionScoring, CacheAnswersOnlyWhatItWasGiven) {
  EXPECT_FALSE(MissionScoreCache::keeps(std::vector<std::size_t>{}));
  EXPECT_FALSE(MissionScoreCache::keeps(std::vector<std::size_t>(MissionScoreCache::max_nodes + 1, 1)));
  EXPECT_FALSE(MissionScoreCache::keeps(std::vector<std::size_t>{3, 70000}));
  EXPECT_TRUE(MissionScoreCache::keeps(std::vector<std::size_t>(MissionScoreCache::max_nodes, 65535)));

  MissionScoreCache cache(2);  // four buckets of two: collisions all the time
  std::map<std::pair<std::size_t, std::vector<std::size_t>>, MissionRouteScore> given;
  Rng rng(3);
  int hits = 0, misses = 0;
  std::vector<std::size_t> route;
  for (int step = 0; step < 5000; ++step) {
    const std::size_t type = rng.below(2);
    route = next_route(route, 6, rng);
    if (route.empty()) continue;
    const std::uint64_t hash = MissionScoreCache::hash(type, route);
    cache.prefetch(hash);
    if (const MissionRouteScore* kept = cache.find(type, route, hash)) {
      ++hits;
      const auto it = given.find({type, route});
      ASSERT_NE(it, given.end()) << "an answer for a route never given";
      ASSERT_TRUE(same(*kept, it->second));
      continue;
    }
    ++misses;
    MissionRouteScore score;
    score.duration_s = static_cast<double>(step);
    score.feasible = rng.bernoulli(0.5);
    if (!given.contains({type, route})) given[{type, route}] = score;
    score = given[{type, route}];  // a score is a function of its route: insert the one given first
    cache.insert(type, route, hash, score);
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(misses, 500);
}

TEST(MissionScoring, SearchDataHitsEqualMisses) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::optional<Instance> inst = testing::small_mission(seed, 8);
    if (!inst) continue;
    const TravelMatrices tm = testing::euclidean(*inst);
    const SearchData data(*inst, tm, 5, Objective::latency);
    Rng rng(seed);
    for (int k = 0; k < 30; ++k)
      for (const auto& route : testing::random_routes(data, rng))
        for (std::size_t type = 0; type < data.num_types(); ++type) {
          const MissionRouteScore expected =
              score_mission_route(*inst, inst->vehicle_types()[type], *data.type_profile(type).matrix, route,
                                  Objective::latency, 2.0 * data.max_distance());
          const MissionRouteScore first = data.mission_score(type, route);   // a miss, or a hit of an earlier draw
          const MissionRouteScore second = data.mission_score(type, route);  // a hit
          ASSERT_TRUE(same(first, expected));
          ASSERT_TRUE(same(second, expected));
        }
  }
}

// Every cache of a route, and where its tasks sit.
void expect_same_routes(const SearchSolution& a, const SearchSolution& b) {
  for (std::size_t r = 0; r < a.num_routes(); ++r) {
    const SearchRoute &x = a.route(r), &y = b.route(r);
    ASSERT_EQ(x.nodes, y.nodes);
    ASSERT_EQ(x.fwd, y.fwd);
    ASSERT_EQ(x.bwd, y.bwd);
    ASSERT_EQ(x.load, y.load);
    ASSERT_EQ(x.service, y.service);
    ASSERT_TRUE(same(x.mission, y.mission));
  }
  for (std::size_t node = 1; node <= a.data().num_tasks(); ++node) {
    ASSERT_EQ(a.route_of(node), b.route_of(node));
    ASSERT_EQ(a.position_of(node), b.position_of(node));
  }
}

TEST(MissionScoring, UndoneTrialPutsTheRoutesBack) {
  int undone = 0, kept = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::optional<Instance> inst = testing::small_mission(seed, 9);
    if (!inst) continue;
    const TravelMatrices tm = testing::euclidean(*inst);
    const SearchData data(*inst, tm, 5, Objective::latency);
    const CostEvaluator ce = testing::evaluator(Objective::latency);
    Rng rng(seed);
    const Relocate relocate;
    for (int trial = 0; trial < 200; ++trial) {
      SearchSolution s(data, testing::random_routes(data, rng));
      const auto [ru, i] = testing::random_task(s, rng);
      const auto [rv, j] = testing::random_task(s, rng);
      if (ru == rv && (j == i || j + 1 == i)) continue;
      const SearchSolution before = s;
      s.begin_trial(ru, rv);
      relocate.apply(s, ru, i, rv, j);
      if (rng.bernoulli(0.5)) {
        s.undo_trial();
        expect_same_routes(s, before);
        EXPECT_NEAR(s.cost(ce), before.cost(ce), 1e-9 * std::max(1.0, std::abs(before.cost(ce))));
        ++undone;
      } else {
        SearchSolution applied = before;
        relocate.apply(applied, ru, i, rv, j);
        s.end_trial();
        expect_same_routes(s, applied);
        ++kept;
      }
      // A second trial on the same routes, undone, ends where the first left them: nothing of the storage
      // kept for the first leaks into it.
      const SearchSolution after_first = s;
      const auto [rx, x] = testing::random_task(s, rng);
      s.begin_trial(rx, ru);
      std::vector<std::size_t> reversed = s.tasks_of(rx);
      std::reverse(reversed.begin(), reversed.end());
      s.set_route(rx, reversed);
      s.set_route(rx, s.tasks_of(ru));  // a second set_route of one route in a trial, and a view of another
      s.undo_trial();
      expect_same_routes(s, after_first);
      (void)x;
    }
  }
  EXPECT_GT(undone, 100);
  EXPECT_GT(kept, 100);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
