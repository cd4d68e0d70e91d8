#include "interchange/geojson_import.h"

#include <set>

#include <fmt/format.h>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "formulation/json_document.h"

namespace rescueplan::interchange {
namespace {

using nlohmann::json;

[[noreturn]] void refuse(const std::string& source, const std::string& where, const std::string& problem) {
  throw InputError(source + ": " + where + ": " + problem);
}

// RFC 7946, 3.1.1: a position is [longitude, latitude] with an optional altitude, which is ignored.
LatLon position(const json& j, const std::string& source, const std::string& where) {
  if (!j.is_array() || j.size() < 2 || j.size() > 3 || !j[0].is_number() || !j[1].is_number())
    refuse(source, where, "expected a position [longitude, latitude], got " + shortened(j.dump(), 80));
  return {j[1].get<double>(), j[0].get<double>()};
}

GeoFeature read_feature(const json& f, const std::string& source, const std::string& where) {
  if (!f.is_object()) refuse(source, where, std::string("expected a Feature object, got ") + f.type_name());
  const auto type = f.find("type");
  if (type == f.end() || *type != "Feature")
    refuse(source, where + ".type", "expected \"Feature\", got " + (type == f.end() ? std::string("nothing") : shortened(type->dump(), 60)));
  GeoFeature out;
  out.where = where;
  out.properties_where = where + ".properties";
  const auto props = f.find("properties");
  if (props != f.end() && !props->is_null()) {
    if (!props->is_object()) refuse(source, out.properties_where, std::string("expected an object, got ") + props->type_name());
    out.properties = *props;
  }
  const auto geometry = f.find("geometry");
  if (geometry == f.end() || geometry->is_null()) {
    out.geometry_type = "null";
    return out;
  }
  if (!geometry->is_object() || !geometry->contains("type") || !(*geometry)["type"].is_string())
    refuse(source, where + ".geometry", "expected a geometry object with a \"type\"");
  out.geometry_type = (*geometry)["type"].get<std::string>();
  const std::string cwhere = where + ".geometry.coordinates";
  const auto coordinates = geometry->find("coordinates");
  if (out.geometry_type == "Point") {
    if (coordinates == geometry->end()) refuse(source, cwhere, "required field is missing");
    out.shape = GeoShape::point;
    out.points.push_back(position(*coordinates, source, cwhere));
  } else if (out.geometry_type == "Polygon") {
    if (coordinates == geometry->end()) refuse(source, cwhere, "required field is missing");
    if (!coordinates->is_array() || coordinates->empty() || !(*coordinates)[0].is_array())
      refuse(source, cwhere, "expected an array of linear rings, the outer one first");
    out.shape = GeoShape::polygon;
    // Holes are left out: an obstacle is the disc around its outer ring.
    const json& outer = (*coordinates)[0];
    for (std::size_t i = 0; i < outer.size(); ++i)
      out.points.push_back(position(outer[i], source, fmt::format("{}[0][{}]", cwhere, i)));
  }
  return out;
}

}  // namespace

std::vector<GeoFeature> parse_geojson_features(const std::string& text, const std::string& source) {
  const json root = json_fields::parse_document(text, source);
  if (!root.is_object() || !root.contains("type") || !root["type"].is_string())
    refuse(source, "type", "not GeoJSON: expected an object with \"type\": \"FeatureCollection\"");
  // RFC 7946 dropped "crs": coordinates are WGS84 longitude, latitude. Files of the 2008 GeoJSON draft may
  // still name another system (a projected one gives metres, which would land far away): refuse those.
  if (const auto crs = root.find("crs"); crs != root.end() && !crs->is_null()) {
    const json* name = crs->is_object() && crs->contains("properties") && (*crs)["properties"].is_object() &&
                               (*crs)["properties"].contains("name")
                           ? &(*crs)["properties"]["name"]
                           : nullptr;
    static const std::set<std::string> wgs84{"urn:ogc:def:crs:OGC:1.3:CRS84", "urn:ogc:def:crs:OGC::CRS84",
                                             "EPSG:4326", "urn:ogc:def:crs:EPSG::4326"};
    if (!name || !name->is_string() || !wgs84.count(name->get<std::string>()))
      refuse(source, "crs",
             "coordinates must be WGS84 longitude, latitude (RFC 7946), got " + shortened(crs->dump(), 80) +
                 "; reproject first, e.g. ogr2ogr -t_srs EPSG:4326 out.geojson in.geojson");
  }
  const std::string type = root["type"].get<std::string>();
  std::vector<GeoFeature> features;
  if (type == "Feature") {
    features.push_back(read_feature(root, source, "features[0]"));
  } else if (type == "FeatureCollection") {
    const auto list = root.find("features");
    if (list == root.end() || !list->is_array()) refuse(source, "features", "expected an array of Features");
    for (std::size_t k = 0; k < list->size(); ++k)
      features.push_back(read_feature((*list)[k], source, fmt::format("features[{}]", k)));
  } else {
    refuse(source, "type", "expected \"FeatureCollection\" or \"Feature\", got " + quote_input(type));
  }
  return features;
}

ImportedScenario import_geojson(const std::filesystem::path& path, ImportOptions options) {
  if (options.default_name.empty()) options.default_name = path.stem().string();
  return scenario_from_features(parse_geojson_features(read_file(path), path.string()), options, path.string());
}

}  // namespace rescueplan::interchange
