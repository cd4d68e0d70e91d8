#pragma once
// The mapping from map features to a scenario shared by `import geojson` and `import kml`
// (docs/geographic.md, "Import"): the base and tasks as Points with a `role`, obstacles as Points with a
// `radius` or as Polygons (replaced by their smallest enclosing circle), the map rectangle and the
// scenario's own fields from an optional `bounds` Polygon.

#include <optional>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "interchange/geo_features.h"

namespace rescueplan::interchange {

struct ImportOptions {
  std::optional<GeoOrigin> origin;                       // --origin; else the bounds feature's, else the base
  std::optional<std::vector<VehicleType>> fleet;         // --fleet; else the bounds feature's, else default_fleet()
  std::optional<double> safety_distance_m;               // else the bounds feature's, else 0
  std::string name;                                      // else the bounds feature's, else `default_name`
  std::string default_name;
};

struct ImportedScenario {
  Instance instance;
  std::vector<std::string> warnings;  // one line each, "<file>: features[2]: ..."
};

// Throws InputError "<source>: <feature>.<property>: <problem>" on any feature or property it cannot map,
// and on a scenario the Instance refuses.
ImportedScenario scenario_from_features(const std::vector<GeoFeature>& features, const ImportOptions& options,
                                        const std::string& source);

// How far the computed map rectangle reaches beyond everything in it, when no bounds feature is given: a
// tenth of the larger side, at least this much, so that paths have room around the outermost obstacles.
inline constexpr double min_bounds_margin_m = 1000.0;

// Beyond this distance from the origin an import warns: the projection's distance error, about
// d^2 / (6 R^2), is 2e-5 at 70 km and grows with the square.
inline constexpr double max_accurate_distance_m = 70000.0;

}  // namespace rescueplan::interchange
