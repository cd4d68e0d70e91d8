#include "heuristics/memetic/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include <gtest/gtest.h>

#include "heuristics/memetic/memetic.h"
#include "heuristics/memetic/search_data.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

// The tasks of `inst` moved onto the points given, in that order.
Instance with_positions(const Instance& inst, const std::vector<geometry::Point>& points) {
  Instance::Data d = inst.data();
  d.tasks.resize(points.size(), d.tasks.front());
  for (std::size_t k = 0; k < points.size(); ++k) {
    d.tasks[k].id = std::to_string(k);
    d.tasks[k].position = points[k];
  }
  d.bounds = {{-1.0, -1.0}, {100.0, 100.0}};
  d.base = {-0.5, -0.5};
  return Instance(std::move(d));
}

// A Hilbert curve steps from each cell to a neighbouring one: on an 8 x 8 grid of tasks, listed in a scrambled
// order, consecutive tasks of the order are one step apart, and every task comes once.
TEST(SpatialOrder, OnAGridEachTaskIsOneStepFromTheNext) {
  std::vector<geometry::Point> points;
  for (int k = 0; k < 64; ++k) {
    const int cell = (k * 37) % 64;  // 37 is prime to 64: a permutation
    points.push_back({10.0 * (cell % 8), 10.0 * (cell / 8)});
  }
  const Instance inst = with_positions(testing::small_instance(1, 5, 2, 1), points);
  const std::vector<std::size_t> order = hilbert_order(inst);
  ASSERT_EQ(order.size(), 64u);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) EXPECT_EQ(sorted[k], k);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const geometry::Point a = points[order[k - 1]], b = points[order[k]];
    EXPECT_DOUBLE_EQ(std::abs(a.x - b.x) + std::abs(a.y - b.y), 10.0) << "step " << k;
  }
}

// On random tasks the order's consecutive tasks are far closer than in the order generated.
TEST(SpatialOrder, ConsecutiveTasksAreClose) {
  const Instance inst = testing::small_instance(3, 400, 128, 64);
  const std::vector<std::size_t> order = hilbert_order(inst);
  auto walk = [&](const std::vector<std::size_t>& o) {
    double sum = 0.0;
    for (std::size_t k = 1; k < o.size(); ++k) sum += geometry::distance(inst.location(o[k - 1] + 1), inst.location(o[k] + 1));
    return sum;
  };
  std::vector<std::size_t> given(inst.num_tasks());
  std::iota(given.begin(), given.end(), std::size_t{0});
  EXPECT_LT(walk(order), walk(given) / 5.0);
  EXPECT_EQ(hilbert_order(inst), order);
}

TEST(SpatialOrder, ReorderedCopyListsTasksAndDistancesInThatOrder) {
  const Instance inst = testing::small_instance(4, 30, 10, 5);
  const TravelMatrices tm = travel_matrices(inst, DistanceModel::geodesic);
  std::vector<std::size_t> order(inst.num_tasks());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::reverse(order.begin(), order.end());
  std::rotate(order.begin(), order.begin() + 7, order.end());
  const Reordered copy = reorder_tasks(inst, tm, order);
  ASSERT_EQ(copy.instance.num_tasks(), inst.num_tasks());
  auto node = [&](std::size_t k) { return k == 0 ? 0 : order[k - 1] + 1; };
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(copy.instance.tasks()[k].id, inst.tasks()[order[k]].id);
  ASSERT_EQ(copy.original_node.size(), order.size() + 1);
  for (std::size_t i = 0; i <= order.size(); ++i) EXPECT_EQ(copy.original_node[i], node(i));
  for (std::size_t i = 0; i <= order.size(); ++i)
    for (std::size_t j = 0; j <= order.size(); ++j) {
      EXPECT_EQ(copy.travel.air(i, j), tm.air(node(i), node(j)));
      EXPECT_EQ(copy.travel.ground(i, j), tm.ground(node(i), node(j)));
    }
  EXPECT_EQ(copy.instance.vehicles().size(), inst.vehicles().size());
}

// On a grid most neighbours are tied; given the instance's own numbering as the ranks of ties, the
// renumbered copy's neighbour lists are the instance's, renumbered. By the copy's own indices they are not.
TEST(SpatialOrder, TiesAmongNeighboursAreTakenAsTheInstanceNumbersThem) {
  std::vector<geometry::Point> points;
  for (int k = 0; k < 64; ++k) {
    const int cell = (k * 37) % 64;
    points.push_back({10.0 * (cell % 8), 10.0 * (cell / 8)});
  }
  const Instance inst = with_positions(testing::small_instance(1, 5, 2, 1), points);
  const TravelMatrices tm = testing::euclidean(inst);
  const std::vector<std::size_t> order = hilbert_order(inst);
  const Reordered copy = reorder_tasks(inst, tm, order);
  std::vector<std::size_t> rank(order.size() + 1, 0), node_of(order.size() + 1, 0);
  for (std::size_t k = 0; k < order.size(); ++k) rank[k + 1] = node_of[k + 1] = order[k] + 1;
  const SearchData original(inst, tm, 6), ranked(copy.instance, copy.travel, 6, std::nullopt, rank),
      own(copy.instance, copy.travel, 6);
  std::size_t differ = 0;
  for (std::size_t k = 1; k <= order.size(); ++k) {
    std::vector<std::size_t> back, own_back;
    for (std::size_t v : ranked.neighbours(k)) back.push_back(node_of[v]);
    for (std::size_t v : own.neighbours(k)) own_back.push_back(node_of[v]);
    EXPECT_EQ(back, original.neighbours(node_of[k])) << "node " << k;
    differ += own_back != original.neighbours(node_of[k]);
  }
  EXPECT_GT(differ, 0u);
}

// From spatial_order_min_tasks tasks the memetic searches the renumbered copy: its plan is the plan of the
// copy (whose own order is already the curve's, and whose distances have no ties) with the tasks numbered
// back, and a valid plan of the instance.
TEST(SpatialOrder, TheMemeticOnALargeInstanceIsTheSearchOfTheRenumberedCopy) {
  const Instance inst = testing::small_instance(5, static_cast<int>(spatial_order_min_tasks) + 20, 70, 35);
  const TravelMatrices tm = testing::euclidean(inst);
  const std::vector<std::size_t> order = hilbert_order(inst);
  const Reordered copy = reorder_tasks(inst, tm, order);
  std::vector<std::size_t> identity(order.size());
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  ASSERT_EQ(hilbert_order(copy.instance), identity);
  ASSERT_NE(order, identity);

  const MemeticOptions o = testing::after_offspring(Objective::makespan, 15);
  Rng a(3), b(3);
  const SolveResult original = solve_memetic(inst, tm, o, a);
  const SolveResult renumbered = solve_memetic(copy.instance, copy.travel, o, b);
  ASSERT_EQ(original.assignment.routes.size(), renumbered.assignment.routes.size());
  for (std::size_t v = 0; v < original.assignment.routes.size(); ++v) {
    std::vector<std::size_t> back;
    for (std::size_t t : renumbered.assignment.routes[v]) back.push_back(order[t]);
    EXPECT_EQ(original.assignment.routes[v], back) << "vehicle " << v;
  }
  EXPECT_EQ(original.cost.makespan_s, renumbered.cost.makespan_s);
  EXPECT_EQ(original.status, PlanStatus::feasible) << original.reason;
  const AssignmentCost cost = assignment_cost(inst, tm, original.assignment);
  EXPECT_TRUE(cost.feasible) << cost.reason;
  EXPECT_EQ(cost.makespan_s, original.cost.makespan_s);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
