#include "app/methods.h"

#include <chrono>

#include "formulation/constructive_check.h"

namespace rescueplan::app {
namespace {

SolveResult constructive(const Instance& instance, const TravelMatrices& travel) {
  SolveResult r;
  const ConstructiveResult c = constructive_assignment(instance, travel);
  r.assignment.routes = c.routes;
  r.status = c.feasible ? PlanStatus::feasible : PlanStatus::infeasible;
  r.reason = c.reason;
  return r;
}

}  // namespace

void MethodChoice::add_to(CLI::App& command) {
  command.add_option("--allocation", allocation, "constructive")
      ->check(CLI::IsMember({"constructive"}))
      ->capture_default_str();
  command.add_option("--sequencing", sequencing, "none")->check(CLI::IsMember({"none"}))->capture_default_str();
  command.add_option("--paths", paths, "geodesic")->check(CLI::IsMember({"geodesic"}))->capture_default_str();
  command.add_option("--objective", objective, "makespan or distance")
      ->check(CLI::IsMember({"makespan", "distance"}))
      ->capture_default_str();
  command.add_option("--distances", distances, "what allocation sees: geodesic, or euclidean (the paper's Eq. 5)")
      ->check(CLI::IsMember({"geodesic", "euclidean"}))
      ->capture_default_str();
  command.add_option("--seed", seed, "random seed")->capture_default_str();
  command.add_option("--time-limit", time_limit_s, "seconds, 0 for none")->check(CLI::NonNegativeNumber);
}

SolveResult solve_with(const Instance& instance, const TravelMatrices& travel, const MethodChoice& choice) {
  const auto started = std::chrono::steady_clock::now();
  SolveResult result = constructive(instance, travel);
  result.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result.cost = assignment_cost(instance, travel, result.assignment);
  MethodRecord record{{"allocation", choice.allocation}, {"sequencing", choice.sequencing}, {"paths", choice.paths},
                      {"smoothing", std::string("none")}, {"objective", choice.objective},
                      {"distances", choice.distances}, {"seed", static_cast<std::int64_t>(choice.seed)}};
  for (auto& [k, v] : result.method) set_method(record, k, v);
  result.method = std::move(record);
  return result;
}

}  // namespace rescueplan::app
