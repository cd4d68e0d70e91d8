#pragma once
// The plan: the immutable value that every method returns and every tool reads (docs/formats.md, "Plan").

#include <cstdint>
#include <limits>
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
// A seed above 2^63 - 1 is kept as std::uint64_t; every other integer as std::int64_t.
using MethodValue = std::variant<std::string, double, std::int64_t, bool, std::uint64_t>;
using MethodRecord = std::vector<std::pair<std::string, MethodValue>>;

struct Route {
  std::string vehicle;             // "<type>-<k>"
  std::vector<std::string> tasks;  // visiting order
  double distance_m = 0.0;
  double duration_s = 0.0;
  double load_kg = 0.0;
  // The tasks cut into sorties, in order, concatenating to `tasks`; empty: one sortie. The path returns to
  // the base between two sorties.
  std::vector<std::vector<std::string>> sorties;
  std::optional<std::vector<double>> arrivals;  // one per task: when the vehicle reaches it (docs/formats.md)
  geometry::Polyline path;                   // base -> tasks in order (base between sorties) -> base
  std::optional<std::vector<double>> times;  // per path point, where a speed profile was computed
  std::vector<std::string> notes;            // what a stage wants the reader to know (a leg left unsmoothed)
};

struct PlanSummary {
  double makespan_s = 0.0;
  double total_distance_m = 0.0;
  double energy_j = 0.0;
  // The medical mission figures; absent in plans written before they existed (and then not checked).
  std::optional<double> weighted_latency_s;  // sum over tasks of priority x arrival
  std::optional<int> late_tasks;             // tasks reached after their deadline
};

// A constraint violation found by the validator, recorded in the plan that carries it.
struct Violation {
  std::string code;     // "range-exceeded", "clearance", ...
  std::string vehicle;  // may be empty
  std::string where;    // task id or segment, may be empty
  double amount = 0.0;  // how far over the limit, in the quantity's unit
  std::string message;  // one line for a person
};

// What is proven about the allocation a plan was built from, in the model the proof holds in (geodesic
// travel, constant speed): its objective value, the best valid lower bound on the optimum, and the gap
// between them. It is not recomputed after smoothing: the plan's summary then holds the smoothed figures
// and the certificate the allocation's (docs/formats.md, "Certificate").
struct Certificate {
  std::string objective;     // "makespan" (seconds), "distance" (metres) or "latency" (seconds)
  std::string model = "geodesic";
  double objective_value = std::numeric_limits<double>::quiet_NaN();  // NaN: no feasible allocation
  double lower_bound = std::numeric_limits<double>::quiet_NaN();      // NaN: none known; may be +infinity
  std::string lower_bound_name;  // "optimum (exact DP)" or the bound's name
  double gap_pct = std::numeric_limits<double>::quiet_NaN();          // 100 (value - bound) / bound
};

struct Plan {
  std::string scenario;
  MethodRecord method;
  std::optional<Certificate> certificate;  // written as method.certificate
  PlanStatus status = PlanStatus::feasible;
  std::string reason;  // why, when infeasible or timeout
  PlanSummary summary;
  std::vector<Route> routes;
  std::vector<Violation> violations;
};

// The route's sorties as written, or its tasks as one sortie when it has none (nothing when it has no tasks).
std::vector<std::vector<std::string>> sorties_of(const Route& route);

// Sets (or replaces) one entry of a method record, keeping the order of first insertion.
void set_method(MethodRecord& method, const std::string& key, MethodValue value);
const MethodValue* find_method(const MethodRecord& method, const std::string& key);

}  // namespace rescueplan
