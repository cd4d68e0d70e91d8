#include "brute_force.h"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <numeric>
#include <vector>

#include "core/random.h"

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
