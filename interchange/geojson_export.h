#pragma once
// `rescueplan export --format geojson`: the scenario and the plan as one RFC 7946 FeatureCollection
// (docs/geographic.md, "Export"), readable back by `import geojson`.

#include <string>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "interchange/georeference.h"

namespace rescueplan::interchange {

// Deterministic: the same scenario, plan and origin give the same bytes. Coordinates [longitude, latitude]
// rounded to 7 decimals; every other number as the scenario and plan hold it.
std::string geojson_export(const Instance& instance, const Plan& plan, const Georeference& geo);

}  // namespace rescueplan::interchange
