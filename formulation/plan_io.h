#pragma once

#include <filesystem>
#include <string>

#include "formulation/plan.h"

namespace rescueplan {

// Reads a plan file (docs/formats.md): its structure only, without the scenario (the validator checks the rest).
// Throws InputError "<file>: <field>: <problem>".
Plan read_plan(const std::filesystem::path& path);
Plan parse_plan(const std::string& text, const std::string& source);

// The plan as JSON (docs/formats.md), fields in the documented order. Deterministic: same plan, same bytes.
std::string plan_to_json(const Plan& plan);

}  // namespace rescueplan
