// The speed-ups of the paper model's move evaluation must not change a decision of the search: an
// evaluation with a limit returns the exact change whenever that change is below the limit (bit for bit),
// and otherwise something not below it; the routes' kept edges are the matrix's numbers; a matrix is called
// symmetric only when every pair is.

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "heuristics/memetic/or_opt.h"
#include "heuristics/memetic/relocate.h"
#include "heuristics/memetic/swap_tasks.h"
#include "heuristics/memetic/transfer_task.h"
#include "heuristics/memetic/two_opt.h"
#include "heuristics/memetic/two_opt_star.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// One random move of one operator, evaluated with `limit` (the operator's value) or exactly (no_limit).
using Evaluation = std::function<double(const SearchSolution&, const CostEvaluator&, double limit)>;
using MoveMaker = std::function<Evaluation(const SearchSolution&, Rng&)>;

std::vector<std::pair<const char*, MoveMaker>> operators() {
  std::vector<std::pair<const char*, MoveMaker>> out;
  out.emplace_back("relocate", [](const SearchSolution& s, Rng& rng) -> Evaluation {
    const auto [ru, i] = testing::random_task(s, rng);
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
    return [=](const SearchSolution& x, const CostEvaluator& ce, double limit) {
      return Relocate{}.evaluate(x, ce, ru, i, rv, j, limit);
    };
  });
  out.emplace_back("swap", [](const SearchSolution& s, Rng& rng) -> Evaluation {
    const auto [ru, i] = testing::random_task(s, rng);
    const auto [rv, j] = testing::random_task(s, rng);
    return [=](const SearchSolution& x, const CostEvaluator& ce, double limit) {
      return SwapTasks{}.evaluate(x, ce, ru, i, rv, j, limit);
    };
  });
  out.emplace_back("or-opt", [](const SearchSolution& s, Rng& rng) -> Evaluation {
    const auto [ru, i] = testing::random_task(s, rng);
    const std::size_t length = 1 + rng.below(std::uint64_t{3});
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
    const bool reversed = rng.bernoulli(0.5);
    return [=](const SearchSolution& x, const CostEvaluator& ce, double limit) {
      return OrOpt{}.evaluate(x, ce, ru, i, length, rv, j, reversed, limit);
    };
  });
  out.emplace_back("2-opt", [](const SearchSolution& s, Rng& rng) -> Evaluation {
    const auto [r, i] = testing::random_task(s, rng);
    const std::size_t j = 1 + rng.below(std::uint64_t{s.route(r).size()});
    return [=](const SearchSolution& x, const CostEvaluator& ce, double limit) {
      return TwoOpt{}.evaluate(x, ce, r, i, j, limit);
    };
  });
  for (bool reversed : {false, true})
    out.emplace_back(reversed ? "2-opt* reversed" : "2-opt*", [reversed](const SearchSolution& s, Rng& rng) -> Evaluation {
      const std::size_t ru = rng.below(std::uint64_t{s.num_routes()});
      const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
      const std::size_t i = rng.below(std::uint64_t{s.route(ru).size() + 1});
      const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
      return [=](const SearchSolution& x, const CostEvaluator& ce, double limit) {
        return reversed ? TwoOptStar{}.evaluate_reversed(x, ce, ru, i, rv, j, limit) : TwoOptStar{}.evaluate(x, ce, ru, i, rv, j, limit);
      };
    });
  out.emplace_back("transfer", [](const SearchSolution& s, Rng& rng) -> Evaluation {
    const auto [ru, i] = testing::random_task(s, rng);
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    return [=](const SearchSolution& x, const CostEvaluator& ce, double limit) {
      return TransferTask{}.evaluate(x, ce, ru, i, rv, limit);
    };
  });
  return out;
}

// Random solutions of small heterogeneous instances (two matrices, payloads and ranges, so many routes pay
// penalties), both objectives, light and heavy penalty weights, and limits on both sides of the exact
// change, at it, and at the local search's threshold: the value with a limit is the exact change whenever
// that is below the limit, and never below the limit otherwise. The bound must also settle moves (else it
// would not be tested, nor be worth having).
TEST(BoundedDelta, EveryOperatorDecidesAsItsExactChange) {
  int checked = 0, settled = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Instance inst = testing::small_instance(seed, 12, 3, 2);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 6);
    Rng rng(seed);
    for (Objective objective : {Objective::makespan, Objective::distance}) {
      for (const CostEvaluator& ce : {testing::evaluator(objective), CostEvaluator(objective, 1e-6, 1e6, 1e4)}) {
        for (const auto& [name, make] : operators()) {
          for (int trial = 0; trial < 150; ++trial) {
            const SearchSolution s(data, testing::random_routes(data, rng));
            const Evaluation evaluation = make(s, rng);
            const double exact = evaluation(s, ce, no_limit);
            const double cost = s.cost(ce);
            const double threshold = -1e-9 * (std::isfinite(cost) ? std::max(1.0, std::abs(cost)) : 1.0);
            const double step = 1e-3 * std::max(1.0, std::abs(exact));
            for (double limit : {threshold, 0.0, exact, exact - step, exact + step, exact - 1e-12, exact + 1e-12}) {
              if (!std::isfinite(limit)) continue;
              const double value = evaluation(s, ce, limit);
              if (exact < limit) {
                EXPECT_TRUE(same_bits(value, exact)) << name << " seed " << seed << " trial " << trial << ": " << value
                                                     << " for " << exact << " below " << limit;
              } else {
                EXPECT_GE(value, limit) << name << " seed " << seed << " trial " << trial << ": exact " << exact;
              }
              settled += !same_bits(value, exact);
              ++checked;
            }
          }
        }
      }
    }
  }
  EXPECT_GE(checked, 10000);
  EXPECT_GE(settled, 1000);
}

// Every route's kept edge k is matrix(nodes[k], nodes[k + 1]) of its own kind, bit for bit, after random
// moves (set_route) and after a trial undone (the mission model's undo swaps the kept vectors back).
TEST(SearchSolution, KeptEdgesAreTheMatrixNumbers) {
  const Instance inst = testing::small_instance(4, 14, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  const SearchData data(inst, tm, 6);
  Rng rng(4);
  SearchSolution s(data, testing::random_routes(data, rng));
  const auto check = [&](int step) {
    for (std::size_t r = 0; r < s.num_routes(); ++r) {
      const SearchRoute& route = s.route(r);
      ASSERT_EQ(route.edge.size() + 1, route.nodes.size());
      for (std::size_t k = 0; k + 1 < route.nodes.size(); ++k) {
        EXPECT_TRUE(same_bits(route.edge[k], route.matrix()(route.nodes[k], route.nodes[k + 1])))
            << "step " << step << " route " << r << " edge " << k;
      }
    }
  };
  check(-1);
  for (int step = 0; step < 200; ++step) {
    const auto [ru, i] = testing::random_task(s, rng);
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
    const bool undo = rng.bernoulli(0.3);
    if (undo) s.begin_trial(ru, rv);
    Relocate{}.apply(s, ru, i, rv, j);
    if (undo) s.undo_trial();
    check(step);
  }
}

// Euclidean matrices are symmetric; one pair that differs in its last bit makes that kind's profile
// asymmetric and leaves the other kind's alone.
TEST(SearchData, SymmetricOnlyWhenEveryPairIs) {
  const Instance inst = testing::small_instance(2, 10, 2, 2);
  TravelMatrices tm = testing::euclidean(inst);
  const auto kinds_symmetric = [&](const SearchData& data) {
    std::vector<std::pair<VehicleKind, bool>> out;
    for (std::size_t v = 0; v < data.num_vehicles(); ++v)
      out.emplace_back(inst.vehicle_types()[data.vehicle(v).type].kind, data.vehicle(v).symmetric);
    return out;
  };
  for (const auto& [kind, symmetric] : kinds_symmetric(SearchData(inst, tm, 4))) EXPECT_TRUE(symmetric);
  tm.ground(3, 5) = std::nextafter(tm.ground(3, 5), 1e300);
  int air = 0, ground = 0;
  for (const auto& [kind, symmetric] : kinds_symmetric(SearchData(inst, tm, 4))) {
    if (kind == VehicleKind::air) {
      EXPECT_TRUE(symmetric);
      ++air;
    } else {
      EXPECT_FALSE(symmetric);
      ++ground;
    }
  }
  EXPECT_GT(air, 0);
  EXPECT_GT(ground, 0);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
