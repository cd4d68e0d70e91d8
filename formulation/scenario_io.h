#pragma once

#include <filesystem>
#include <string>

#include "formulation/instance.h"

namespace rescueplan {

// Reads a scenario file (docs/formats.md). Throws InputError "<file>: <field>: <problem>" on anything wrong:
// malformed JSON, a missing or mistyped field, or a scenario the Instance refuses.
Instance read_scenario(const std::filesystem::path& path);

// Parses scenario JSON text; `source` names it in messages.
Instance parse_scenario(const std::string& text, const std::string& source);

// The scenario as JSON (docs/formats.md) (2-space indented, fields in the documented order).
std::string scenario_to_json(const Instance& instance);

}  // namespace rescueplan
