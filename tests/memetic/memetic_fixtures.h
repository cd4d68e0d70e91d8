#pragma once
// Shared fixtures of the memetic tests: small generated scenarios without obstacles (Euclidean distances),
// random solutions, and a brute-force split that enumerates every cut of a sequence and every type per
// route (respecting the counts), to check split_giant_tour and the solver on tiny instances.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/random.h"
#include "formulation/scenario_generator.h"
#include "formulation/travel_matrices.h"
#include "heuristics/memetic/cost_evaluator.h"
#include "heuristics/memetic/memetic_options.h"
#include "heuristics/memetic/search_data.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic::testing {

inline Instance small_instance(std::uint64_t seed, int tasks, int uavs, int ugvs) {
  GeneratorOptions o;
  o.tasks = tasks;
  o.uavs = uavs;
  o.ugvs = ugvs;
  o.obstacles = 0;
  o.seed = seed;
  return generate_scenario(o);
}

// A small mission scenario on a tight fleet (two UAVs, one UGV, two sorties each), or nothing when the
// generator finds no scenario that fleet can serve.
inline std::optional<Instance> small_mission(std::uint64_t seed, int tasks) {
  GeneratorOptions o;
  o.tasks = tasks;
  o.uavs = 2;
  o.ugvs = 1;
  o.obstacles = 0;
  o.seed = seed;
  o.mission = true;
  o.uav_sorties = 2;
  o.ugv_sorties = 2;
  try {
    return generate_scenario(o);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// The first `count` small mission scenarios of generator seeds 1..max_seed (those the fleet can serve), each
// with its seed.
inline std::vector<std::pair<std::uint64_t, Instance>> small_missions(int count, int tasks, std::uint64_t max_seed) {
  std::vector<std::pair<std::uint64_t, Instance>> out;
  for (std::uint64_t seed = 1; seed <= max_seed && static_cast<int>(out.size()) < count; ++seed)
    if (std::optional<Instance> inst = small_mission(seed, tasks)) out.emplace_back(seed, std::move(*inst));
  return out;
}

// The default options stopped after `offspring` offspring and never by the clock, so that a run is the same
// on any machine.
inline MemeticOptions after_offspring(Objective objective, std::int64_t offspring) {
  MemeticOptions o;
  o.objective = objective;
  o.time_limit_s = 0.0;
  o.max_iterations = offspring;
  o.seed = 5;
  return o;
}

inline TravelMatrices euclidean(const Instance& instance) { return travel_matrices(instance, DistanceModel::euclidean); }

// Every task node to a random vehicle, in random order.
inline std::vector<std::vector<std::size_t>> random_routes(const SearchData& data, Rng& rng) {
  std::vector<std::vector<std::size_t>> routes(data.num_vehicles());
  std::vector<std::size_t> nodes;
  for (std::size_t t = 1; t <= data.num_tasks(); ++t) nodes.push_back(t);
  rng.shuffle(nodes);
  for (std::size_t node : nodes) routes[rng.below(std::uint64_t{data.num_vehicles()})].push_back(node);
  return routes;
}

// Penalty weights large enough to matter, small enough that infeasible solutions are compared.
inline CostEvaluator evaluator(Objective objective) { return CostEvaluator(objective, 1e-3, 50.0, 0.2); }

struct SplitValue {
  double first = std::numeric_limits<double>::infinity();
  double second = std::numeric_limits<double>::infinity();
};

// The split's objective for a list of (segment, type) routes, by brute force (see split.h):
// makespan: (makespan, distance) over payload- and range-feasible routes only (else infinity);
// total_distance: (sum of length + penalty, makespan), segments of more than one task loaded over twice the
// payload excluded, as in the split.
// feasible_only: every route within payload and range, for either objective.
// `caps` (per type, or empty): at most that many routes of each type besides its count.
inline SplitValue brute_force_split(const SearchData& data, const CostEvaluator& ce, const std::vector<std::size_t>& tour,
                                    bool feasible_only = false, const std::vector<std::size_t>& caps = {}) {
  const std::size_t n = tour.size();
  const std::size_t types = data.num_types();
  SplitValue best;
  if (n == 0) return {0.0, 0.0};
  for (std::uint64_t cuts = 0; cuts < (std::uint64_t{1} << (n - 1)); ++cuts) {
    std::vector<std::pair<std::size_t, std::size_t>> segs;
    std::size_t from = 0;
    for (std::size_t k = 0; k + 1 < n; ++k)
      if (cuts & (std::uint64_t{1} << k)) segs.push_back({from, k + 1}), from = k + 1;
    segs.push_back({from, n});
    std::uint64_t assignments = 1;
    for (std::size_t s = 0; s < segs.size(); ++s) assignments *= types;
    for (std::uint64_t a = 0; a < assignments; ++a) {
      std::vector<int> used(types, 0);
      std::uint64_t code = a;
      bool ok = true;
      double sum = 0.0, mx = 0.0, dist = 0.0;
      for (const auto& [i, j] : segs) {
        const std::size_t k = code % types;
        code /= types;
        if (++used[k] > data.type_count(k)) ok = false;
        if (k < caps.size() && static_cast<std::size_t>(used[k]) > caps[k]) ok = false;
        const VehicleProfile& p = data.type_profile(k);
        const DistanceMatrix& m = *p.matrix;
        RouteStats st;
        st.length_m = m(0, tour[i]) + m(tour[j - 1], 0);
        for (std::size_t q = i; q < j; ++q) {
          if (q > i) st.length_m += m(tour[q - 1], tour[q]);
          st.load_kg += data.demand(tour[q]);
          st.service_s += data.service(tour[q]);
        }
        const bool hard = st.load_kg <= p.payload_kg && st.length_m <= p.range_m;
        if ((feasible_only || ce.objective() == Objective::makespan) && !hard) ok = false;
        if (ce.objective() == Objective::distance && j - i > 1 && st.load_kg > 2.0 * p.payload_kg) ok = false;
        sum += st.length_m + ce.route_penalty(st, p);
        dist += st.length_m;
        mx = std::max(mx, CostEvaluator::duration(st, p));
      }
      if (!ok) continue;
      const SplitValue v = ce.objective() == Objective::makespan ? SplitValue{mx, dist} : SplitValue{sum, mx};
      const double tol = 1e-9 * std::max(1.0, std::abs(best.first));
      if (v.first < best.first - tol || (v.first <= best.first + tol && v.second < best.second)) best = v;
    }
  }
  return best;
}

}  // namespace rescueplan::heuristics::memetic::testing

namespace rescueplan::heuristics::memetic::testing {

// Random solutions of 12-task scenarios with a tight heterogeneous fleet (3 UAVs + 2 UGVs, so that payload
// and range are often violated and the penalties count), for both objectives. `move(s, ce, rng)` draws a
// move, returns its evaluated change and applies it to s; the check is that the cost changed by that much
// and every task is still served once.
template <class Move>
void check_evaluate_matches_apply(Move move, int trials_per_instance = 300) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Instance inst = small_instance(seed, 12, 3, 2);
    const TravelMatrices tm = euclidean(inst);
    const SearchData data(inst, tm, 6);
    Rng rng(seed);
    for (Objective objective : {Objective::makespan, Objective::distance}) {
      const CostEvaluator ce = evaluator(objective);
      for (int trial = 0; trial < trials_per_instance; ++trial) {
        SearchSolution s(data, random_routes(data, rng));
        const double before = s.cost(ce);
        const std::optional<double> delta = move(s, ce, rng);
        if (!delta) continue;
        const double after = s.cost(ce);
        ASSERT_NEAR(after - before, *delta, 1e-7 * std::max(1.0, std::abs(before)))
            << "seed " << seed << " trial " << trial << " objective " << to_string(objective);
        std::vector<int> served(data.num_tasks() + 1, 0);
        for (std::size_t r = 0; r < s.num_routes(); ++r)
          for (std::size_t node : s.tasks_of(r)) ++served[node];
        for (std::size_t t = 1; t <= data.num_tasks(); ++t) ASSERT_EQ(served[t], 1);
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 500);
}

// A random task: its route and position.
inline std::pair<std::size_t, std::size_t> random_task(const SearchSolution& s, Rng& rng) {
  const std::size_t node = 1 + rng.below(std::uint64_t{s.data().num_tasks()});
  return {s.route_of(node), s.position_of(node)};
}

}  // namespace rescueplan::heuristics::memetic::testing
