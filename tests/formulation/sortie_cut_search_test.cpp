// SortieCutSearch (formulation/sortie_cut_search.h) against the sortie-by-sortie search that best_sortie_cut
// ran before it, kept here as the reference: the same cut and the same numbers, bit for bit, whether a
// route is searched afresh or extended from the labels of another route with the same first tasks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/random.h"
#include "formulation/sortie_cut_search.h"
#include "formulation/travel_matrices.h"
#include "formulation/tolerance.h"

namespace rescueplan {
namespace {

// best_sortie_cut as it was before SortieCutSearch (labels built sortie count by sortie count, one store,
// fresh vectors per call).
std::optional<SortieSchedule> reference_best_cut(const Instance& instance, const VehicleType& type,
                                                 const DistanceMatrix& m, const std::vector<std::size_t>& tasks,
                                                 Objective objective) {
  struct Label {
    double finish_s = 0.0, secondary = 0.0, distance_m = 0.0;
    std::size_t served = 0, parent = 0;
  };
  const auto dominates = [](const Label& a, const Label& b) { return a.finish_s <= b.finish_s && a.secondary <= b.secondary; };
  const std::size_t n = tasks.size();
  if (type.sorties == 1 || n == 0) {
    SortieSchedule s = schedule_sorties(instance, type, m, tasks);
    if (schedule_violation(instance, type, s)) return std::nullopt;
    return s;
  }
  const std::size_t max_sorties = std::min<std::size_t>(static_cast<std::size_t>(type.sorties), n);
  const bool latency = objective == Objective::latency;
  std::vector<std::vector<std::vector<std::size_t>>> fronts(max_sorties + 1, std::vector<std::vector<std::size_t>>(n + 1));
  std::vector<Label> store{Label{}};
  fronts[0][0] = {0};
  for (std::size_t k = 0; k < max_sorties; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      if (fronts[k][i].empty()) continue;
      double open_length = 0.0, travel_s = 0.0, load = 0.0, weight = 0.0, relative_latency = 0.0;
      double latest_start = std::numeric_limits<double>::infinity();
      std::size_t at = 0;
      for (std::size_t j = i; j < n; ++j) {
        const Task& task = instance.tasks()[tasks[j]];
        const double leg = m(at, tasks[j] + 1);
        open_length += leg;
        travel_s += leg / type.speed_mps;
        load += task.demand_kg;
        if (!within_limit(load, type.payload_kg) || !within_limit(open_length, type.range_m)) break;
        const double offset = travel_s;
        weight += task.priority;
        relative_latency += task.priority * offset;
        if (task.has_deadline()) latest_start = std::min(latest_start, task.deadline_s - offset);
        travel_s += task.service_time_s;
        at = tasks[j] + 1;
        const double back = m(at, 0);
        const double length = open_length + back;
        if (!within_limit(length, type.range_m)) continue;
        const double duration = travel_s + back / type.speed_mps;
        for (std::size_t li : fronts[k][i]) {
          const Label parent = store[li];
          const double start = k == 0 ? type.ready_s : parent.finish_s + type.turnaround_s;
          if (start > latest_start + 1e-9 * std::max(1.0, std::abs(latest_start))) continue;
          Label next;
          next.finish_s = start + duration;
          next.distance_m = parent.distance_m + length;
          next.secondary = latency ? parent.secondary + weight * start + relative_latency : next.distance_m;
          next.served = j + 1;
          next.parent = li;
          auto& front = fronts[k + 1][j + 1];
          bool dominated = false;
          for (std::size_t x : front) dominated = dominated || dominates(store[x], next);
          if (dominated) continue;
          std::erase_if(front, [&](std::size_t x) { return dominates(next, store[x]); });
          store.push_back(next);
          front.push_back(store.size() - 1);
        }
      }
    }
  std::optional<SortieSchedule> best;
  for (std::size_t k = 1; k <= max_sorties; ++k)
    for (std::size_t li : fronts[k][n]) {
      std::vector<std::size_t> sizes;
      for (std::size_t at = li; at != 0; at = store[at].parent)
        sizes.push_back(store[at].served - store[store[at].parent].served);
      std::reverse(sizes.begin(), sizes.end());
      SortieSchedule s = schedule_sorties(instance, type, m, tasks, sizes);
      if (schedule_violation(instance, type, s)) continue;
      if (!best || route_rank(s, objective) < route_rank(*best, objective)) best = std::move(s);
    }
  return best;
}

// A random instance of 2-9 tasks, some with deadlines and high priority, a UAV with 1-4 sorties.
Instance random_instance(Rng& rng) {
  Instance::Data d;
  d.name = "random";
  d.bounds = {{-1000, -1000}, {1000, 1000}};
  d.base = {0, 0};
  VehicleType uav;
  uav.name = "uav";
  uav.count = 1;
  uav.speed_mps = 10.0;
  uav.payload_kg = 10.0;
  uav.sorties = 1 + static_cast<int>(rng.below(4));
  uav.range_m = rng.uniform(700, 2000);
  uav.turnaround_s = rng.uniform(0, 60);
  uav.ready_s = rng.bernoulli(0.3) ? rng.uniform(0, 50) : 0.0;
  d.vehicle_types = {uav};
  const std::size_t n = 2 + rng.below(8);
  for (std::size_t k = 0; k < n; ++k) {
    std::string id = "T";  // GCC 12 warns (-Werror=restrict) on "T" + std::to_string(k)
    id += std::to_string(k);
    Task t{id, {rng.uniform(-300, 300), rng.uniform(-300, 300)}, rng.uniform(0, 6),
           rng.uniform(0, 20)};
    t.priority = rng.bernoulli(0.3) ? 9.0 : 1.0;
    if (rng.bernoulli(0.4)) t.deadline_s = rng.uniform(40, 400);
    d.tasks.push_back(t);
  }
  return Instance(d);
}

bool same(const SortieSchedule& a, const SortieSchedule& b) {
  return a.sortie_sizes == b.sortie_sizes && a.arrivals_s == b.arrivals_s && a.distance_m == b.distance_m &&
         a.duration_s == b.duration_s && a.weighted_latency_s == b.weighted_latency_s && a.late_tasks == b.late_tasks &&
         a.max_sortie_distance_m == b.max_sortie_distance_m && a.max_sortie_load_kg == b.max_sortie_load_kg;
}

TEST(SortieCutSearch, ExtendedPrefixesGiveTheReferenceCutBitForBit) {
  Rng rng(11);
  int feasible = 0, infeasible = 0, reused = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Instance instance = random_instance(rng);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
    const VehicleType& type = instance.vehicle_types()[0];
    const std::size_t n = instance.num_tasks();
    for (Objective objective : {Objective::makespan, Objective::distance, Objective::latency}) {
      SortieCutSearch search;  // one per objective, fed one route after another
      search.reset(instance, type, travel.air, objective);
      std::vector<std::size_t> route;
      for (int step = 0; step < 12; ++step) {
        // Keep a random prefix of the last route, then add unused tasks in random order.
        route.resize(rng.below(route.size() + 1));
        std::vector<std::size_t> rest;
        for (std::size_t t = 0; t < n; ++t)
          if (std::find(route.begin(), route.end(), t) == route.end()) rest.push_back(t);
        rng.shuffle(rest);
        rest.resize(rng.below(rest.size() + 1));
        route.insert(route.end(), rest.begin(), rest.end());
        reused += !route.empty() && !search.tasks().empty() && search.tasks().front() == route.front();
        search.assign(route);
        ASSERT_TRUE(std::equal(route.begin(), route.end(), search.tasks().begin(), search.tasks().end()));
        SortieSchedule got;
        const bool found = search.best(got);
        const auto expected = reference_best_cut(instance, type, travel.air, route, objective);
        ASSERT_EQ(found, expected.has_value()) << "trial " << trial << " step " << step;
        const auto through = best_sortie_cut(instance, type, travel.air, route, objective);
        ASSERT_EQ(through.has_value(), expected.has_value());
        if (!found) {
          ++infeasible;
          continue;
        }
        ++feasible;
        EXPECT_TRUE(same(got, *expected)) << "trial " << trial << " step " << step << " " << to_string(objective);
        EXPECT_TRUE(same(*through, *expected)) << "trial " << trial << " step " << step;
      }
    }
  }
  // Both outcomes and real reuse of labels, or the comparison proves little.
  EXPECT_GT(feasible, 1000);
  EXPECT_GT(infeasible, 300);
  EXPECT_GT(reused, 1000);
}

TEST(SortieCutSearch, KeepsLimitsAgreesWithScheduleViolation) {
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Instance instance = random_instance(rng);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
    const VehicleType& type = instance.vehicle_types()[0];
    std::vector<std::size_t> tasks(instance.num_tasks());
    for (std::size_t k = 0; k < tasks.size(); ++k) tasks[k] = k;
    rng.shuffle(tasks);
    std::vector<std::size_t> sizes{1};
    for (std::size_t k = 1; k < tasks.size(); ++k) {
      if (rng.bernoulli(0.4)) sizes.push_back(0);
      ++sizes.back();
    }
    const SortieSchedule s = schedule_sorties(instance, type, travel.air, tasks, sizes);
    SortieSchedule into;
    into.arrivals_s = {1.0, 2.0};  // left over from another route: must not show
    schedule_sorties(instance, type, travel.air, tasks, sizes, into);
    EXPECT_TRUE(same(s, into));
    EXPECT_EQ(keeps_limits(type, s), !schedule_violation(instance, type, s).has_value()) << "trial " << trial;
  }
}

}  // namespace
}  // namespace rescueplan
