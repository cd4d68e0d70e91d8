#include "formulation/plan.h"

namespace rescueplan {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::optimal: return "optimal";
    case PlanStatus::feasible: return "feasible";
    case PlanStatus::infeasible: return "infeasible";
    case PlanStatus::timeout: return "timeout";
  }
  return "feasible";
}

std::optional<PlanStatus> plan_status_from_string(const std::string& s) {
  for (PlanStatus p : {PlanStatus::optimal, PlanStatus::feasible, PlanStatus::infeasible, PlanStatus::timeout})
    if (s == to_string(p)) return p;
  return std::nullopt;
}

std::vector<std::vector<std::string>> sorties_of(const Route& route) {
  if (!route.sorties.empty()) return route.sorties;
  if (route.tasks.empty()) return {};
  return {route.tasks};
}

void set_method(MethodRecord& method, const std::string& key, MethodValue value) {
  for (auto& [k, v] : method)
    if (k == key) {
      v = std::move(value);
      return;
    }
  method.emplace_back(key, std::move(value));
}

const MethodValue* find_method(const MethodRecord& method, const std::string& key) {
  for (const auto& [k, v] : method)
    if (k == key) return &v;
  return nullptr;
}

}  // namespace rescueplan
