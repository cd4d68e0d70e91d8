#pragma once
// The readers of one obstacle and one task object of a scenario, shared with the events file
// (formulation/mission_events.h), whose new tasks and obstacles have the scenario's fields. They check the
// fields' types; what the values must satisfy the Instance checks. And the writer of one vehicle type,
// shared with fleet files (interchange/fleet_file.h), so that both write the same fields.

#include <string>

#include <nlohmann/json.hpp>

#include "formulation/instance.h"

namespace rescueplan::json_fields {

Obstacle read_obstacle(const nlohmann::json& object, const std::string& path);
Task read_task(const nlohmann::json& object, const std::string& path);
// The mission fields only where they differ from their defaults.
nlohmann::ordered_json vehicle_type_json(const VehicleType& type);

}  // namespace rescueplan::json_fields
