#pragma once
// The plan: the immutable value that every method returns and every tool reads (FORMATS.md, "Plan").

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "geometry/polyline.h"

namespace rescueplan {

enum class PlanStatus { optimal, feasible, infeasible, timeout };

const char* to_string(PlanStatus status);
std::optional<PlanStatus> plan_status_from_string(const std::string& s);

// One option of the method that made a plan, recorded so that the plan can be reproduced.
using MethodValue = std::variant<std::string, double, std::int64_t, bool>;
using MethodRecord = std::vector<std::pair<std::string, MethodValue>>;

struct Route {
  std::string vehicle;             // "<type>-<k>"
  std::vector<std::string> tasks;  // visiting order
  double distance_m = 0.0;
  double duration_s = 0.0;
  double load_kg = 0.0;
  geometry::Polyline path;                   // base -> tasks in order -> base
  std::optional<std::vector<double>> times;  // per path point, where a speed profile was computed
  std::vector<std::string> notes;            // what a stage wants the reader to know (a leg left unsmoothed)
};

struct PlanSummary {
  double makespan_s = 0.0;
  double total_distance_m = 0.0;
  double energy_j = 0.0;
};

// A constraint violation found by the validator, recorded in the plan that carries it.
struct Violation {
  std::string code;     // "range-exceeded", "clearance", ...
  std::string vehicle;  // may be empty
  std::string where;    // task id or segment, may be empty
  double amount = 0.0;  // how far over the limit, in the quantity's unit
  std::string message;  // one line for a person
};

struct Plan {
  std::string scenario;
  MethodRecord method;
  PlanStatus status = PlanStatus::feasible;
  std::string reason;  // why, when infeasible or timeout
  PlanSummary summary;
  std::vector<Route> routes;
  std::vector<Violation> violations;
};

// Sets (or replaces) one entry of a method record, keeping the order of first insertion.
void set_method(MethodRecord& method, const std::string& key, MethodValue value);
const MethodValue* find_method(const MethodRecord& method, const std::string& key);

}  // namespace rescueplan
