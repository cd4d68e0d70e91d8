#include "formulation/known_fields.h"

namespace rescueplan::json_fields {

const KnownFields& scenario_fields() {
  static const KnownFields fields{{
      {"", {"name", "origin", "bounds", "base", "safety_distance", "obstacles", "tasks", "vehicle_types"}},
      {"origin", {"lat", "lon"}},
      {"obstacles[]", {"center", "radius", "blocks"}},
      {"tasks[]", {"id", "position", "demand", "service_time", "priority", "deadline", "release"}},
      {"vehicle_types[]",
       {"name", "kind", "count", "speed", "range", "payload", "energy_per_meter", "min_turn_radius", "sorties",
        "turnaround", "spare_supplies"}},
  }};
  return fields;
}

const KnownFields& plan_fields() {
  static const KnownFields fields{{
      {"", {"scenario", "method", "status", "reason", "summary", "routes", "violations"}},
      {"summary", {"makespan_s", "total_distance_m", "energy_j", "weighted_latency_s", "late_tasks"}},
      {"routes[]",
       {"vehicle", "tasks", "distance_m", "duration_s", "load_kg", "path", "times", "notes", "sorties", "arrivals"}},
      {"violations[]", {"code", "vehicle", "where", "amount", "message"}},
  }};
  return fields;
}

}  // namespace rescueplan::json_fields
