#pragma once
// What the GeoJSON and KML readers hand to the one scenario builder: each feature's geometry in WGS84 and its
// properties, and where it sits in its file, so that every message names the feature and the property.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "interchange/georeference.h"

namespace rescueplan::interchange {

enum class GeoShape { point, polygon, other };

struct GeoFeature {
  // How messages name the feature ("features[3]", "Placemark[3]") and its properties
  // ("features[3].properties", "Placemark[3].ExtendedData").
  std::string where;
  std::string properties_where;
  GeoShape shape = GeoShape::other;
  std::string geometry_type;    // as the file names it ("Point", "LineString"), for messages
  std::vector<LatLon> points;   // the point, or the polygon's outer ring as written (closed: first == last)
  nlohmann::json properties = nlohmann::json::object();  // numbers as numbers (KML's text already converted)
};

}  // namespace rescueplan::interchange
