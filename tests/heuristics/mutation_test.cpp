#include <algorithm>

#include <gtest/gtest.h>

#include "heuristics/relocate_task.h"
#include "heuristics/reverse_within_route.h"
#include "heuristics/swap_between_vehicles.h"

namespace rescueplan::heuristics {
namespace {

std::vector<std::size_t> all_tasks(const Routes& routes) {
  std::vector<std::size_t> t;
  for (const auto& r : routes) t.insert(t.end(), r.begin(), r.end());
  std::sort(t.begin(), t.end());
  return t;
}

const Routes start{{0, 1, 2}, {3}, {}, {4, 5}};

TEST(SwapBetweenVehicles, ExchangesTasksAcrossVehiclesKeepingSizes) {
  Rng rng(1);
  for (int k = 0; k < 100; ++k) {
    Routes r = start;
    ASSERT_TRUE(SwapBetweenVehicles::apply(r, rng));
    EXPECT_EQ(all_tasks(r), all_tasks(start));
    for (std::size_t v = 0; v < r.size(); ++v) EXPECT_EQ(r[v].size(), start[v].size());
    EXPECT_NE(r, start);
  }
  Routes lone{{0, 1}, {}};
  EXPECT_FALSE(SwapBetweenVehicles::apply(lone, rng));
}

TEST(RelocateTask, MovesOneTaskToAnotherVehicle) {
  Rng rng(2);
  for (int k = 0; k < 100; ++k) {
    Routes r = start;
    ASSERT_TRUE(RelocateTask::apply(r, rng));
    EXPECT_EQ(all_tasks(r), all_tasks(start));
    int changed = 0;
    for (std::size_t v = 0; v < r.size(); ++v) changed += r[v].size() != start[v].size();
    EXPECT_EQ(changed, 2);
  }
  Routes one{{0}};
  EXPECT_FALSE(RelocateTask::apply(one, rng));
}

TEST(ReverseWithinRoute, ReordersInsideOneRoute) {
  Rng rng(3);
  for (int k = 0; k < 100; ++k) {
    Routes r = start;
    ASSERT_TRUE(ReverseWithinRoute::apply(r, rng));
    EXPECT_NE(r, start);
    for (std::size_t v = 0; v < r.size(); ++v) {
      auto a = r[v], b = start[v];
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b);
    }
  }
  Routes singles{{0}, {1}};
  EXPECT_FALSE(ReverseWithinRoute::apply(singles, rng));
}

}  // namespace
}  // namespace rescueplan::heuristics
