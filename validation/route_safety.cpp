#include "validation/route_safety.h"

#include <map>

namespace rescueplan::validation {
namespace {

std::map<ViolationCode, int> path_safety_counts(const Instance& instance, const Route& route, const ValidationOptions& o) {
  std::map<ViolationCode, int> counts;
  for (const Violation& v : validate_route(instance, route, o).violations)
    if (const auto code = violation_code(v.code); code && is_path_safety_code(*code)) ++counts[*code];
  return counts;
}

}  // namespace

bool is_path_safety_code(ViolationCode code) {
  switch (code) {
    case ViolationCode::clearance:
    case ViolationCode::range_exceeded:
    case ViolationCode::out_of_bounds:
    case ViolationCode::task_not_on_path:
    case ViolationCode::path_not_at_base:
    case ViolationCode::curvature:
    case ViolationCode::times_invalid: return true;
    default: return false;
  }
}

bool less_safe(const Instance& instance, const Route& before, const Route& after, const ValidationOptions& o) {
  const std::map<ViolationCode, int> was = path_safety_counts(instance, before, o);
  for (const auto& [code, count] : path_safety_counts(instance, after, o)) {
    const auto it = was.find(code);
    if (count > (it == was.end() ? 0 : it->second)) return true;
  }
  return false;
}

}  // namespace rescueplan::validation
