#include "viewer/plan_scenario_match.h"

#include <fmt/format.h>

#include "formulation/input_error.h"

namespace rescueplan::viewer {

void require_plan_of_scenario(const Instance& instance, const Plan& plan, const std::string& plan_file) {
  const auto refuse = [&plan_file](const std::string& field, const std::string& problem) {
    throw InputError(plan_file + ": " + field + ": " + problem);
  };
  if (!plan.scenario.empty() && plan.scenario != instance.name())
    refuse("scenario", fmt::format("the plan is for scenario {}, not for {}", quote_input(plan.scenario),
                                   quote_input(instance.name())));
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const Route& route = plan.routes[k];
    const std::string at = fmt::format("routes[{}]", k);
    if (!instance.vehicle_index(route.vehicle))
      refuse(at + ".vehicle", fmt::format("no vehicle {} in scenario {}", quote_input(route.vehicle), quote_input(instance.name())));
    for (std::size_t i = 0; i < route.tasks.size(); ++i)
      if (!instance.task_index(route.tasks[i]))
        refuse(fmt::format("{}.tasks[{}]", at, i),
               fmt::format("no task {} in scenario {}", quote_input(route.tasks[i]), quote_input(instance.name())));
    if (!route.times) continue;
    const std::vector<double>& times = *route.times;
    if (times.size() != route.path.size())
      refuse(at + ".times", fmt::format("{} times for {} path points (one per point)", times.size(), route.path.size()));
    for (std::size_t i = 1; i < times.size(); ++i)
      if (times[i] < times[i - 1])
        refuse(fmt::format("{}.times[{}]", at, i), fmt::format("{} s is before the previous point's {} s", times[i], times[i - 1]));
  }
}

}  // namespace rescueplan::viewer
