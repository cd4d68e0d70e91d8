#pragma once
// `rescueplan export --format kml`: the scenario and plan for Google Earth (KML 2.2): a "Scenario" folder
// (bounds, base, obstacles, tasks, with the ExtendedData that `import kml` reads back) and one folder per
// vehicle holding its route and, with several sorties, each sortie.

#include <string>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "interchange/georeference.h"

namespace rescueplan::interchange {

// Deterministic, coordinates "longitude,latitude,0" with 7 decimals.
std::string kml_export(const Instance& instance, const Plan& plan, const Georeference& geo);

}  // namespace rescueplan::interchange
