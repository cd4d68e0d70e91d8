#include "brute_force.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numeric>
#include <vector>

#include "core/random.h"
#include "formulation/sortie_schedule.h"

namespace rescueplan::exact::testing {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

DistanceMatrix euclidean(const std::vector<Point>& points) {
  DistanceMatrix m(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j) m(i, j) = geometry::distance(points[i], points[j]);
  return m;
}

// The shortest closed tour through the tasks of `mask`, by trying every permutation.
double best_order_length(const DistanceMatrix& m, unsigned mask, std::size_t n) {
  std::vector<std::size_t> tasks;
  for (std::size_t t = 0; t < n; ++t)
    if (mask >> t & 1) tasks.push_back(t + 1);
  if (tasks.empty()) return 0.0;
  double best = inf;
  do {
    double length = m(0, tasks.front()) + m(tasks.back(), 0);
    for (std::size_t i = 1; i < tasks.size(); ++i) length += m(tasks[i - 1], tasks[i]);
    best = std::min(best, length);
  } while (std::next_permutation(tasks.begin(), tasks.end()));
  return best;
}

}  // namespace

Case random_case(std::uint64_t seed, std::size_t tasks, bool perturb) {
  Rng rng(seed);
  Instance::Data d;
  d.name = fmt::format("random-{}-s{}", tasks, seed);
  d.bounds = {{-1000.0, -1000.0}, {1000.0, 1000.0}};
  d.base = {0.0, 0.0};
  for (std::size_t k = 0; k < tasks; ++k) {
    const bool heavy = rng.bernoulli(0.3);
    const double service = rng.bernoulli(0.5) ? rng.uniform(0.0, 60.0) : 0.0;
    d.tasks.push_back({fmt::format("T{}", k + 1), {rng.uniform(-1000.0, 1000.0), rng.uniform(-1000.0, 1000.0)},
                       heavy ? rng.uniform(6.0, 15.0) : rng.uniform(0.5, 4.0), service});
  }
  d.vehicle_types.push_back({"uav", VehicleKind::air, 1 + rng.below(3), 15.0, rng.uniform(2500.0, 5000.0),
                             rng.uniform(4.0, 9.0), 1.0, 0.0});
  d.vehicle_types.push_back({"ugv", VehicleKind::ground, 1 + rng.below(2), 8.0, rng.uniform(4000.0, 9000.0),
                             rng.uniform(15.0, 30.0), 1.0, 0.0});
  Instance instance(std::move(d));
  std::vector<Point> points;
  for (std::size_t i = 0; i <= tasks; ++i) points.push_back(instance.location(i));
  TravelMatrices travel{euclidean(points), euclidean(points)};
  if (perturb)
    for (std::size_t i = 0; i <= tasks; ++i)
      for (std::size_t j = i + 1; j <= tasks; ++j) {
        const double stretched = i > 0 && rng.bernoulli(0.1) ? inf : travel.ground(i, j) * rng.uniform(1.0, 1.6);
        travel.ground(i, j) = travel.ground(j, i) = stretched;
      }
  return {std::move(instance), std::move(travel)};
}

std::optional<BruteValue> brute_force(const Instance& instance, const TravelMatrices& travel, Objective objective) {
  const std::size_t n = instance.num_tasks();
  const std::size_t full = std::size_t{1} << n;
  const auto& vehicles = instance.vehicles();
  const std::size_t v = vehicles.size();
  std::vector<double> air(full), ground(full), load(full, 0.0), service(full, 0.0);
  for (unsigned s = 0; s < full; ++s) {
    air[s] = best_order_length(travel.air, s, n);
    ground[s] = best_order_length(travel.ground, s, n);
    for (std::size_t t = 0; t < n; ++t)
      if (s >> t & 1) {
        load[s] += instance.tasks()[t].demand_kg;
        service[s] += instance.tasks()[t].service_time_s;
      }
  }
  std::optional<BruteValue> best;
  std::vector<std::size_t> owner(n, 0);  // an odometer over v^n assignments
  for (;;) {
    std::vector<unsigned> mask(v, 0);
    for (std::size_t t = 0; t < n; ++t) mask[owner[t]] |= 1u << t;
    BruteValue value;
    bool ok = true;
    for (std::size_t k = 0; k < v && ok; ++k) {
      const VehicleType& type = instance.vehicle_types()[vehicles[k].type];
      const double length = (type.kind == VehicleKind::air ? air : ground)[mask[k]];
      ok = std::isfinite(length) && length <= type.range_m && load[mask[k]] <= type.payload_kg;
      value.distance_m += length;
      if (mask[k] != 0) value.makespan_s = std::max(value.makespan_s, length / type.speed_mps + service[mask[k]]);
    }
    if (ok) {
      const auto key = [objective](const BruteValue& b) {
        return objective == Objective::makespan ? std::pair(b.makespan_s, b.distance_m)
                                                : std::pair(b.distance_m, b.makespan_s);
      };
      if (!best || key(value) < key(*best)) best = value;
    }
    std::size_t t = 0;
    while (t < n && ++owner[t] == v) owner[t++] = 0;
    if (t == n) break;
  }
  return best;
}

}  // namespace rescueplan::exact::testing

namespace rescueplan::exact::testing {
namespace {

// Every plan of one vehicle of `type` for each subset, reduced to those not dominated in (duration,
// distance, latency).
std::vector<std::vector<MissionValue>> all_plans(const Instance& instance, const VehicleType& type,
                                                 const DistanceMatrix& m) {
  const std::size_t n = instance.num_tasks();
  std::vector<std::vector<MissionValue>> plans(std::size_t{1} << n);
  plans[0] = {MissionValue{}};
  for (std::size_t s = 1; s < plans.size(); ++s) {
    std::vector<std::size_t> order;
    for (std::size_t t = 0; t < n; ++t)
      if (s >> t & 1) order.push_back(t);
    const std::size_t k = order.size();
    do {
      for (std::size_t cuts = 0; cuts < std::size_t{1} << (k - 1); ++cuts) {
        if (std::popcount(cuts) + 1 > type.sorties) continue;
        std::vector<std::size_t> sizes{1};
        for (std::size_t gap = 0; gap + 1 < k; ++gap) {
          if (cuts >> gap & 1)
            sizes.push_back(1);
          else
            ++sizes.back();
        }
        const SortieSchedule plan = schedule_sorties(instance, type, m, order, sizes);
        if (schedule_violation(instance, type, plan) || !std::isfinite(plan.distance_m)) continue;
        const MissionValue v{plan.duration_s, plan.distance_m, plan.weighted_latency_s};
        const auto dominates = [](const MissionValue& a, const MissionValue& b) {
          return a.makespan_s <= b.makespan_s && a.distance_m <= b.distance_m && a.latency_s <= b.latency_s;
        };
        auto& front = plans[s];
        if (std::any_of(front.begin(), front.end(), [&](const MissionValue& f) { return dominates(f, v); })) continue;
        std::erase_if(front, [&](const MissionValue& f) { return dominates(v, f); });
        front.push_back(v);
      }
    } while (std::next_permutation(order.begin(), order.end()));
  }
  return plans;
}

}  // namespace

Case random_mission_case(std::uint64_t seed, std::size_t tasks, bool perturb) {
  Case c = random_case(seed, tasks, perturb);
  Rng rng(seed * 7919 + 13);
  Instance::Data d = c.instance.data();
  d.name = fmt::format("mission-{}-s{}", tasks, seed);
  double fastest = 0.0;
  for (const VehicleType& t : d.vehicle_types) fastest = std::max(fastest, t.speed_mps);
  for (std::size_t k = 0; k < d.tasks.size(); ++k) {
    Task& t = d.tasks[k];
    t.priority = std::array{9.0, 3.0, 1.0}[rng.below(3)];
    if (rng.bernoulli(0.5)) t.deadline_s = rng.uniform(0.9, 3.0) * c.travel.air(0, k + 1) / fastest + 1.0;
  }
  for (VehicleType& t : d.vehicle_types) {
    t.sorties = 1 + static_cast<int>(rng.below(3));
    t.turnaround_s = rng.bernoulli(0.3) ? 0.0 : rng.uniform(0.0, 300.0);
  }
  c.instance = Instance(std::move(d));
  return c;
}

MissionOptima mission_brute_force(const Instance& instance, const TravelMatrices& travel, double tie_tolerance) {
  // a before b: less by more than the tolerance, or tied within it and less in the tie-break.
  const auto before = [tie_tolerance](double a, double a_tie, double b, double b_tie) {
    if (tie_tolerance == 0.0) return a < b || (a == b && a_tie < b_tie);
    const double tol = tie_tolerance * std::max(1.0, std::abs(b));
    return a < b - tol || (a <= b + tol && a_tie < b_tie);
  };
  const std::size_t n = instance.num_tasks();
  const auto& vehicles = instance.vehicles();
  const std::size_t v = vehicles.size();
  std::vector<std::vector<std::vector<MissionValue>>> plans;  // by type
  for (const VehicleType& type : instance.vehicle_types()) plans.push_back(all_plans(instance, type, travel.of(type.kind)));
  MissionOptima best;
  const auto offer = [&](Objective o, const MissionValue& value) {
    const auto key = [o](const MissionValue& b) {
      switch (o) {
        case Objective::makespan: return std::pair(b.makespan_s, b.distance_m);
        case Objective::distance: return std::pair(b.distance_m, b.makespan_s);
        case Objective::latency: return std::pair(b.latency_s, b.makespan_s);
      }
      return std::pair(0.0, 0.0);
    };
    auto& slot = best.of[static_cast<int>(o)];
    if (!slot || before(key(value).first, key(value).second, key(*slot).first, key(*slot).second)) slot = value;
  };
  std::vector<std::size_t> owner(n, 0);  // an odometer over v^n assignments
  for (;;) {
    std::vector<unsigned> mask(v, 0);
    for (std::size_t t = 0; t < n; ++t) mask[owner[t]] |= 1u << t;
    std::vector<const std::vector<MissionValue>*> fronts;
    bool ok = true;
    for (std::size_t k = 0; k < v && ok; ++k) {
      fronts.push_back(&plans[vehicles[k].type][mask[k]]);
      ok = !fronts.back()->empty();
    }
    if (ok) {
      // Distance and latency add over vehicles: each vehicle's least (cost, duration) plan.
      for (Objective o : {Objective::distance, Objective::latency}) {
        MissionValue total;
        for (const auto* front : fronts) {
          const MissionValue* pick = nullptr;
          for (const MissionValue& p : *front) {
            const double cost = o == Objective::distance ? p.distance_m : p.latency_s;
            const double best_cost = pick ? (o == Objective::distance ? pick->distance_m : pick->latency_s) : 0.0;
            if (!pick || before(cost, p.makespan_s, best_cost, pick->makespan_s)) pick = &p;
          }
          total.makespan_s = std::max(total.makespan_s, pick->makespan_s);
          total.distance_m += pick->distance_m;
          total.latency_s += pick->latency_s;
        }
        offer(o, total);
      }
      // Makespan: for each duration T some plan has, each vehicle's least distance within T.
      for (const auto* of : fronts)
        for (const MissionValue& limit : *of) {
          MissionValue total;
          bool fits = true;
          for (const auto* front : fronts) {
            const MissionValue* pick = nullptr;
            for (const MissionValue& p : *front)
              if (p.makespan_s <= limit.makespan_s &&
                  (!pick || before(p.distance_m, p.makespan_s, pick->distance_m, pick->makespan_s)))
                pick = &p;
            if (!pick) {
              fits = false;
              break;
            }
            total.makespan_s = std::max(total.makespan_s, pick->makespan_s);
            total.distance_m += pick->distance_m;
          }
          if (fits) offer(Objective::makespan, total);
        }
    }
    std::size_t t = 0;
    while (t < n && ++owner[t] == v) owner[t++] = 0;
    if (t == n) break;
  }
  return best;
}

std::vector<detail::SubsetRowDual> random_subset_rows(const std::vector<std::size_t>& eligible, std::size_t n,
                                                      int count, double scale, std::mt19937_64& gen) {
  std::vector<detail::SubsetRowDual> rows;
  for (int k = 0; k < count; ++k) {
    std::vector<std::size_t> pick = eligible;
    std::shuffle(pick.begin(), pick.end(), gen);
    std::array<std::size_t, 3> triple{pick[0], pick[1], pick[2]};
    std::sort(triple.begin(), triple.end());
    std::vector<bool> memory;
    if (k % 2 == 1) {
      memory.assign(n, false);
      for (std::size_t t = 0; t < n; ++t) memory[t] = std::bernoulli_distribution(0.4)(gen);
      for (std::size_t t : triple) memory[t] = true;
    }
    rows.push_back({triple, memory, std::uniform_real_distribution<double>(0.05, 0.5)(gen) * scale});
  }
  return rows;
}

}  // namespace rescueplan::exact::testing
