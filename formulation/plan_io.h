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
// The same bytes, written to `path` atomically (formulation/atomic_file.h) and streamed, not built as one
// string first: a 1,000-task smoothed plan is 80 MB of text.
void write_plan(const std::filesystem::path& path, const Plan& plan);

}  // namespace rescueplan
