// Property test: plans the planner builds are valid; every injected fault is reported with its code.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "core/random.h"
#include "formulation/constructive_check.h"
#include "paths/geodesic_legs.h"
#include "formulation/plan_builder.h"
#include "formulation/scenario_generator.h"
#include "validation/validate.h"

namespace rescueplan::validation {
namespace {

bool has_code(const ValidationReport& r, ViolationCode code) {
  return std::any_of(r.violations.begin(), r.violations.end(), [&](const Violation& v) { return validation::has_code(v, code); });
}

std::string codes(const ValidationReport& r) {
  std::string s;
  for (const Violation& v : r.violations) s += v.code + " ";
  return s;
}

Plan planned(const Instance& instance) {
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  SolveResult result;
  result.assignment.routes = constructive_assignment(instance, travel).routes;
  return build_plan(instance, result, *paths::geodesic_legs(instance));
}

VehicleKind kind_of(const Instance& instance, const Route& r) {
  return instance.vehicle_types()[instance.vehicles()[*instance.vehicle_index(r.vehicle)].type].kind;
}

struct Fault {
  ViolationCode code;
  // Applies the fault; false when this plan offers no place for it.
  std::function<bool(const Instance&, Plan&, Rng&)> apply;
};

const std::vector<Fault>& faults() {
  static const std::vector<Fault> all = {
      {ViolationCode::task_missing,
       [](const Instance&, Plan& p, Rng& rng) {
         Route& r = p.routes[rng.below(static_cast<std::uint64_t>(p.routes.size()))];
         r.tasks.erase(r.tasks.begin() + static_cast<std::ptrdiff_t>(rng.below(static_cast<std::uint64_t>(r.tasks.size()))));
         return true;
       }},
      {ViolationCode::task_duplicated,
       [](const Instance&, Plan& p, Rng& rng) {
         const Route& from = p.routes[rng.below(static_cast<std::uint64_t>(p.routes.size()))];
         const std::string id = from.tasks[rng.below(static_cast<std::uint64_t>(from.tasks.size()))];
         p.routes[rng.below(static_cast<std::uint64_t>(p.routes.size()))].tasks.push_back(id);
         return true;
       }},
      {ViolationCode::clearance,
       [](const Instance& instance, Plan& p, Rng& rng) {
         Route& r = p.routes[rng.below(static_cast<std::uint64_t>(p.routes.size()))];
         std::vector<std::size_t> blocking;
         for (std::size_t k = 0; k < instance.obstacles().size(); ++k)
           if (instance.obstacles()[k].blocks_kind(kind_of(instance, r))) blocking.push_back(k);
         if (blocking.empty() || r.path.size() < 3) return false;
         const std::size_t i = 1 + rng.below(static_cast<std::uint64_t>(r.path.size() - 2));
         r.path[i] = instance.obstacles()[blocking[rng.below(static_cast<std::uint64_t>(blocking.size()))]].center;
         return true;
       }},
      {ViolationCode::range_exceeded,
       [](const Instance& instance, Plan& p, Rng& rng) {
         Route& r = p.routes[rng.below(static_cast<std::uint64_t>(p.routes.size()))];
         const geometry::Box b = instance.bounds();
         const double range = instance.vehicle_types()[instance.vehicles()[*instance.vehicle_index(r.vehicle)].type].range_m;
         while (geometry::length(r.path) <= range) {
           r.path.insert(r.path.end() - 1, b.min);
           r.path.insert(r.path.end() - 1, b.max);
         }
         return true;
       }},
      {ViolationCode::payload_exceeded,
       [](const Instance& instance, Plan& p, Rng&) {
         // Hand every task to a vehicle of the smallest payload: every generated scenario has a task heavier
         // than a UAV carries.
         std::size_t smallest = 0;
         for (std::size_t k = 1; k < instance.vehicle_types().size(); ++k)
           if (instance.vehicle_types()[k].payload_kg < instance.vehicle_types()[smallest].payload_kg) smallest = k;
         auto route = std::find_if(p.routes.begin(), p.routes.end(), [&](const Route& r) {
           return instance.vehicles()[*instance.vehicle_index(r.vehicle)].type == smallest;
         });
         if (route == p.routes.end()) {
           route = p.routes.begin();
           for (const Vehicle& v : instance.vehicles())
             if (v.type == smallest) route->vehicle = v.name;
         }
         route->tasks.clear();
         for (const Task& t : instance.tasks()) route->tasks.push_back(t.id);
         return true;
       }},
      {ViolationCode::path_not_at_base,
       [](const Instance&, Plan& p, Rng& rng) {
         Route& r = p.routes[rng.below(static_cast<std::uint64_t>(p.routes.size()))];
         const double dx = rng.uniform(1.0, 100.0);
         (rng.bernoulli(0.5) ? r.path.front() : r.path.back()).x += dx;
         return true;
       }},
      {ViolationCode::summary_mismatch,
       [](const Instance&, Plan& p, Rng& rng) {
         double* fields[] = {&p.summary.makespan_s, &p.summary.total_distance_m, &p.summary.energy_j,
                             &p.routes.front().distance_m, &p.routes.front().load_kg};
         *fields[rng.below(static_cast<std::uint64_t>(std::size(fields)))] += rng.uniform(1.0, 50.0);
         return true;
       }},
  };
  return all;
}

TEST(FaultInjection, PlannedPlansAreValidAndEveryFaultIsReportedWithItsCode) {
  int injected = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    GeneratorOptions g;
    g.tasks = 8;
    g.uavs = 3;
    g.ugvs = 2;
    g.obstacles = 6;
    g.seed = seed;
    const Instance instance = generate_scenario(g);
    const Plan valid = planned(instance);
    const ValidationReport clean = validate_plan(instance, valid);
    ASSERT_TRUE(clean.valid()) << "seed " << seed << ": " << codes(clean);

    Rng rng(seed);
    for (const Fault& fault : faults()) {
      for (int repeat = 0; repeat < 3; ++repeat) {
        Plan broken = valid;
        if (!fault.apply(instance, broken, rng)) continue;
        ++injected;
        const ValidationReport r = validate_plan(instance, broken);
        EXPECT_TRUE(has_code(r, fault.code)) << "seed " << seed << ", fault " << to_string(fault.code) << ": got " << codes(r);
      }
    }
  }
  EXPECT_GT(injected, 200);
}

}  // namespace
}  // namespace rescueplan::validation
