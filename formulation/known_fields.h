#pragma once
// The fields docs/formats.md defines for scenarios and plans, including the optional medical-mission
// fields, so that the readers can warn about any other (a misspelt "dead_line" is otherwise silently lost).

#include "formulation/json_document.h"

namespace rescueplan::json_fields {

const KnownFields& scenario_fields();
// A plan's "method" is free-form (every option of the method that made it, by name) and is not checked.
const KnownFields& plan_fields();

}  // namespace rescueplan::json_fields
