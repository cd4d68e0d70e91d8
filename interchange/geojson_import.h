#pragma once
// `rescueplan import geojson`: a scenario from a GeoJSON FeatureCollection (RFC 7946), mapped as
// docs/geographic.md describes (interchange/scenario_from_features.h).

#include <filesystem>
#include <string>
#include <vector>

#include "interchange/geo_features.h"
#include "interchange/scenario_from_features.h"

namespace rescueplan::interchange {

// The features of GeoJSON text (a FeatureCollection or one Feature). Throws InputError
// "<source>: features[3].geometry.coordinates: ..." on anything that is not GeoJSON.
std::vector<GeoFeature> parse_geojson_features(const std::string& text, const std::string& source);

ImportedScenario import_geojson(const std::filesystem::path& path, ImportOptions options);

}  // namespace rescueplan::interchange
