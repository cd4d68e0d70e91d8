#pragma once
// The readers of one obstacle and one task object of a scenario, shared with the events file
// (formulation/mission_events.h), whose new tasks and obstacles have the scenario's fields. They check the
// fields' types; what the values must satisfy the Instance checks.

#include <string>

#include <nlohmann/json.hpp>

#include "formulation/instance.h"

namespace rescueplan::json_fields {

Obstacle read_obstacle(const nlohmann::json& object, const std::string& path);
Task read_task(const nlohmann::json& object, const std::string& path);

}  // namespace rescueplan::json_fields
