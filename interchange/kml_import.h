#pragma once
// `rescueplan import kml`: a scenario from KML 2.2 Placemarks (Point or Polygon geometry), their properties
// as ExtendedData (<Data name="role"><value>task</value></Data>, or SchemaData/SimpleData), mapped exactly
// as GeoJSON features are (interchange/scenario_from_features.h, docs/geographic.md).

#include <filesystem>
#include <string>
#include <vector>

#include "interchange/geo_features.h"
#include "interchange/scenario_from_features.h"

namespace rescueplan::interchange {

// The Placemarks of KML text, in document order, parsed with libxml2 (no network, no external entities).
// A value that reads wholly as a number becomes a number, one that reads as a JSON array or object becomes
// that (the exported vehicle_types); id, role, blocks and name stay text. Throws InputError
// "<source>: Placemark[3]: ..." on malformed XML or coordinates.
std::vector<GeoFeature> parse_kml_features(const std::string& text, const std::string& source);

ImportedScenario import_kml(const std::filesystem::path& path, ImportOptions options);

}  // namespace rescueplan::interchange
