// `import geojson` and `import kml`: the mapping of features to a scenario, and every refusal naming the
// feature and the property.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "formulation/input_error.h"
#include "formulation/scenario_generator.h"
#include "interchange/fleet_file.h"
#include "interchange/geojson_import.h"
#include "interchange/kml_import.h"

namespace rescueplan::interchange {
namespace {

const std::string data_dir = RESCUEPLAN_TEST_DATA_DIR "/interchange/";

ImportedScenario from_geojson(const std::string& text, ImportOptions options = {}) {
  options.default_name = "inline";
  return scenario_from_features(parse_geojson_features(text, "in.geojson"), options, "in.geojson");
}

std::string point(double lon, double lat, const std::string& properties) {
  return R"({"type": "Feature", "geometry": {"type": "Point", "coordinates": [)" + std::to_string(lon) + ", " +
         std::to_string(lat) + R"(]}, "properties": )" + properties + "}";
}

const std::string base = point(13.405, 52.52, R"({"role": "base"})");

std::string collection(const std::vector<std::string>& features) {
  std::string s = R"({"type": "FeatureCollection", "features": [)";
  for (std::size_t k = 0; k < features.size(); ++k) s += (k ? ", " : "") + features[k];
  return s + "]}";
}

// The message of the refusal, which must start with the file name.
std::string refusal(const std::string& text) {
  try {
    from_geojson(text);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("in.geojson: ", 0), 0u) << what;
    return what;
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

TEST(ImportGeojson, MapsBaseTasksObstaclesAndTheirProperties) {
  ImportOptions options;
  options.fleet = read_fleet(data_dir + "fleet.json");
  const ImportedScenario s = import_geojson(data_dir + "lisbon.geojson", options);
  const Instance& i = s.instance;
  EXPECT_EQ(i.name(), "lisbon");
  ASSERT_TRUE(i.origin().has_value());
  EXPECT_DOUBLE_EQ(i.origin()->lat_deg, 38.7223);  // the base, without --origin
  EXPECT_DOUBLE_EQ(i.origin()->lon_deg, -9.1393);
  EXPECT_NEAR(norm(i.base()), 0.0, 1e-9);
  ASSERT_EQ(i.num_tasks(), 4u);
  EXPECT_EQ(i.tasks()[0].id, "T1");
  EXPECT_DOUBLE_EQ(i.tasks()[0].demand_kg, 2.5);
  EXPECT_DOUBLE_EQ(i.tasks()[0].service_time_s, 60.0);
  EXPECT_DOUBLE_EQ(i.tasks()[0].priority, 9.0);
  EXPECT_DOUBLE_EQ(i.tasks()[0].deadline_s, 1800.0);
  EXPECT_FALSE(i.tasks()[1].has_deadline());
  EXPECT_EQ(i.tasks()[3].id, "4");  // an integer id becomes its decimal text
  // T1 is 0.0143 degrees east and 0.0077 north of the base: about 1,243 m east and 855 m north.
  EXPECT_NEAR(i.tasks()[0].position.x, 1243.0, 5.0);
  EXPECT_NEAR(i.tasks()[0].position.y, 855.0, 5.0);
  ASSERT_EQ(i.obstacles().size(), 2u);
  EXPECT_DOUBLE_EQ(i.obstacles()[0].radius_m, 150.0);
  EXPECT_EQ(i.obstacles()[0].blocks, Blocks::all);
  EXPECT_EQ(i.obstacles()[1].blocks, Blocks::ground);
  // The 348 m x 278 m block becomes the circle through its corners: half its diagonal, about 223 m.
  EXPECT_NEAR(i.obstacles()[1].radius_m, 222.6, 2.0);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("features[6] \"collapsed block\""), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("smallest enclosing circle"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("adding"), std::string::npos) << s.warnings[0];
  ASSERT_EQ(i.vehicle_types().size(), 2u);
  EXPECT_EQ(i.vehicle_types()[0].sorties, 3);
}

TEST(ImportGeojson, ComputedBoundsHoldEverythingWithAMargin) {
  const Instance i = import_geojson(data_dir + "lisbon.geojson", {}).instance;
  const geometry::Box& b = i.bounds();
  for (const Task& t : i.tasks()) {
    EXPECT_GE(t.position.x - b.min.x, min_bounds_margin_m);
    EXPECT_GE(b.max.y - t.position.y, min_bounds_margin_m);
  }
}

TEST(ImportGeojson, OriginOptionMovesTheLocalFrame) {
  ImportOptions options;
  options.origin = GeoOrigin{38.7, -9.14};
  const Instance i = import_geojson(data_dir + "lisbon.geojson", options).instance;
  EXPECT_NEAR(i.base().y, 0.0223 * 111000.0, 30.0);  // the base now lies 0.0223 degrees north of the origin
}

TEST(ImportGeojson, DefaultFleetIsTheGenerators) {
  GeneratorOptions g;
  g.tasks = 2;
  const Instance generated = generate_scenario(g);
  const std::vector<VehicleType> fleet = default_fleet();
  ASSERT_EQ(fleet.size(), generated.vehicle_types().size());
  for (std::size_t k = 0; k < fleet.size(); ++k) {
    const VehicleType& a = fleet[k];
    const VehicleType& b = generated.vehicle_types()[k];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.count, b.count);
    EXPECT_DOUBLE_EQ(a.speed_mps, b.speed_mps);
    EXPECT_DOUBLE_EQ(a.range_m, b.range_m);
    EXPECT_DOUBLE_EQ(a.payload_kg, b.payload_kg);
  }
  const Instance imported = import_geojson(data_dir + "lisbon.geojson", {}).instance;
  EXPECT_EQ(imported.vehicles().size(), 15u);
}

struct Refusal {
  const char* name;
  std::string text;
  std::string where;    // the feature and property named
  std::string problem;  // part of the problem stated
};

class GeojsonRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(GeojsonRefusal, NamesTheFeatureAndTheProperty) {
  const std::string what = refusal(GetParam().text);
  EXPECT_NE(what.find(GetParam().where), std::string::npos) << what;
  EXPECT_NE(what.find(GetParam().problem), std::string::npos) << what;
}

const std::string square_ring_open = R"([[13.40, 52.52], [13.41, 52.52], [13.41, 52.53], [13.40, 52.53]])";

INSTANTIATE_TEST_SUITE_P(
    Cases, GeojsonRefusal,
    ::testing::Values(
        Refusal{"BadRole", collection({base, point(13.41, 52.52, R"({"role": "casualty", "id": "T1"})")}),
                "features[1].properties.role", "unknown role \"casualty\""},
        Refusal{"MissingRole", collection({base, point(13.41, 52.52, R"({"id": "T1"})")}),
                "features[1].properties.role", "every feature needs a role"},
        Refusal{"MissingId", collection({base, point(13.41, 52.52, R"({"role": "task"})")}),
                "features[1].properties.id", "required for a task"},
        Refusal{"BooleanId", collection({base, point(13.41, 52.52, R"({"role": "task", "id": true})")}),
                "features[1].properties.id", "expected a non-empty string"},
        Refusal{"DemandNotANumber",
                collection({base, point(13.41, 52.52, R"({"role": "task", "id": "T1", "demand": "heavy"})")}),
                "features[1].properties.demand", "expected a number, got string"},
        Refusal{"NegativeRadius",
                collection({base, point(13.42, 52.52, R"({"role": "obstacle", "radius": -5})")}),
                "features[1].properties.radius", "must be > 0"},
        Refusal{"RadiusNotANumber",
                collection({base, point(13.42, 52.52, R"({"role": "obstacle", "radius": "big"})")}),
                "features[1].properties.radius", "expected a number"},
        Refusal{"PointObstacleWithoutRadius", collection({base, point(13.42, 52.52, R"({"role": "obstacle"})")}),
                "features[1].properties.radius", "required for an obstacle drawn as a Point"},
        Refusal{"PolygonNotClosed",
                collection({base, R"({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [)" +
                                      square_ring_open + R"(]}, "properties": {"role": "obstacle"}})"}),
                "features[1].geometry", "polygon not closed"},
        Refusal{"PolygonTooShort",
                collection({base, R"({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[13.4, 52.5], [13.41, 52.5], [13.4, 52.5]]]}, "properties": {"role": "obstacle"}})"}),
                "features[1].geometry", "at least 4 positions"},
        Refusal{"BadBlocks",
                collection({base, point(13.42, 52.52, R"({"role": "obstacle", "radius": 50, "blocks": "air"})")}),
                "features[1].properties.blocks", "unknown value \"air\""},
        Refusal{"TaskAsPolygon",
                collection({base, R"({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[13.4, 52.5], [13.41, 52.5], [13.41, 52.51], [13.4, 52.5]]]}, "properties": {"role": "task", "id": "T"}})"}),
                "features[1].geometry", "must be a Point"},
        Refusal{"NoBase", collection({point(13.41, 52.52, R"({"role": "task", "id": "T1"})")}), "features",
                "no base"},
        Refusal{"TwoBases", collection({base, base}), "features[1].properties.role", "a second base"},
        Refusal{"LongitudeOutOfRange",
                collection({base, point(213.41, 52.52, R"({"role": "task", "id": "T1"})")}), "features[1].geometry",
                "out of range"},
        Refusal{"PositionNotAPair",
                collection({base, R"({"type": "Feature", "geometry": {"type": "Point", "coordinates": [13.4]}, "properties": {"role": "task", "id": "T"}})"}),
                "features[1].geometry.coordinates", "expected a position [longitude, latitude]"},
        Refusal{"TaskInsideObstacle",
                collection({base, point(13.43, 52.52, R"({"role": "obstacle", "radius": 500})"),
                            point(13.43, 52.52, R"({"role": "task", "id": "T1"})")}),
                "features[2]: tasks[0].position", "inside obstacle 0"},
        Refusal{"DuplicateTaskId",
                collection({base, point(13.41, 52.52, R"({"role": "task", "id": "T1"})"),
                            point(13.42, 52.52, R"({"role": "task", "id": "T1"})")}),
                "features[2]: tasks[1].id", "duplicate task id"},
        Refusal{"NotAFeatureCollection", R"({"type": "Topology"})", "type", "expected \"FeatureCollection\""},
        Refusal{"ProjectedCrs",
                R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}}, "features": []})",
                "crs", "must be WGS84 longitude, latitude"},
        Refusal{"MalformedJson", R"({"type": "FeatureCollection", "features": [)", "", "malformed JSON"},
        Refusal{"BadFleetInBounds",
                collection({base, R"({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[13.3, 52.4], [13.5, 52.4], [13.5, 52.6], [13.3, 52.4]]]}, "properties": {"role": "bounds", "vehicle_types": [{"name": "uav", "kind": "air", "count": 1, "speed": -1, "range": 1, "payload": 1}]}})"}),
                "features[1].properties.vehicle_types: vehicle_types[0].speed", "must be > 0"}),
    [](const ::testing::TestParamInfo<Refusal>& info) { return std::string(info.param.name); });

TEST(ImportGeojson, AcceptsTheOldDraftsWgs84Crs) {
  const std::string text = R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}}, "features": [)" +
                           base + "]}";
  EXPECT_EQ(from_geojson(text).instance.num_tasks(), 0u);
}

TEST(ImportGeojson, RouteAndSortieFeaturesOfAnExportAreSkipped) {
  const ImportedScenario s = from_geojson(collection(
      {base, point(13.41, 52.52, R"({"role": "task", "id": "T1"})"),
       R"({"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[13.405, 52.52], [13.41, 52.52]]}, "properties": {"role": "route", "vehicle": "uav-1"}})"}));
  EXPECT_EQ(s.instance.num_tasks(), 1u);
}

TEST(ImportGeojson, BaseOutsideTheBoundsFeatureNamesTheBaseFeature) {
  const std::string bounds =
      R"({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[13.5, 52.6], [13.6, 52.6], [13.6, 52.7], [13.5, 52.6]]]}, "properties": {"role": "bounds"}})";
  const std::string what = refusal(collection({bounds, base}));
  EXPECT_NE(what.find("in.geojson: features[1]: base:"), std::string::npos) << what;
  EXPECT_NE(what.find("outside bounds"), std::string::npos) << what;
}

TEST(ImportGeojson, WarnsWhenFeaturesLieFarFromTheOrigin) {
  const std::string near = collection({base, point(13.5, 52.6, R"({"role": "task", "id": "T1"})")});
  EXPECT_TRUE(from_geojson(near).warnings.empty());
  // 1.5 degrees of latitude: about 167 km north of the base.
  const ImportedScenario far = from_geojson(collection({base, point(13.405, 54.02, R"({"role": "task", "id": "T1"})")}));
  ASSERT_EQ(far.warnings.size(), 1u);
  EXPECT_NE(far.warnings[0].find("167 km from the origin"), std::string::npos) << far.warnings[0];
}

// --- KML --------------------------------------------------------------------------------------------------

ImportedScenario from_kml(const std::string& placemarks) {
  const std::string text = R"(<?xml version="1.0" encoding="UTF-8"?><kml xmlns="http://www.opengis.net/kml/2.2"><Document>)" +
                           placemarks + "</Document></kml>";
  ImportOptions options;
  options.default_name = "inline";
  return scenario_from_features(parse_kml_features(text, "in.kml"), options, "in.kml");
}

std::string placemark(const std::string& data, const std::string& geometry) {
  return "<Placemark><ExtendedData>" + data + "</ExtendedData>" + geometry + "</Placemark>";
}
std::string kml_data(const std::string& key, const std::string& value) {
  return "<Data name=\"" + key + "\"><value>" + value + "</value></Data>";
}
const std::string kml_base = placemark(kml_data("role", "base"), "<Point><coordinates>13.405,52.52,0</coordinates></Point>");

std::string kml_refusal(const std::string& placemarks) {
  try {
    from_kml(placemarks);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(ImportKml, ReadsPlacemarksWithDataAndSimpleData) {
  const ImportedScenario s = from_kml(
      kml_base +
      placemark(kml_data("role", "task") + kml_data("id", "007") + kml_data("demand", "2.5") +
                    kml_data("deadline", "900"),
                "<Point><coordinates>13.41,52.52</coordinates></Point>") +
      "<Folder>" +
      placemark("<SchemaData schemaUrl=\"#s\"><SimpleData name=\"role\">obstacle</SimpleData>"
                "<SimpleData name=\"blocks\">ground</SimpleData></SchemaData>",
                "<Polygon><outerBoundaryIs><LinearRing><coordinates>13.42,52.52 13.425,52.52 13.425,52.525 "
                "13.42,52.52</coordinates></LinearRing></outerBoundaryIs></Polygon>") +
      "</Folder>");
  ASSERT_EQ(s.instance.num_tasks(), 1u);
  EXPECT_EQ(s.instance.tasks()[0].id, "007");  // ids stay text
  EXPECT_DOUBLE_EQ(s.instance.tasks()[0].demand_kg, 2.5);
  EXPECT_DOUBLE_EQ(s.instance.tasks()[0].deadline_s, 900.0);
  ASSERT_EQ(s.instance.obstacles().size(), 1u);
  EXPECT_EQ(s.instance.obstacles()[0].blocks, Blocks::ground);
  EXPECT_EQ(s.warnings.size(), 1u);
}

TEST(ImportKml, RefusalsNameThePlacemarkAndTheProperty) {
  const std::string task_point = "<Point><coordinates>13.41,52.52</coordinates></Point>";
  std::string what = kml_refusal(kml_base + placemark(kml_data("role", "victim"), task_point));
  EXPECT_NE(what.find("in.kml: Placemark[1].ExtendedData.role: unknown role \"victim\""), std::string::npos) << what;
  what = kml_refusal(kml_base + placemark(kml_data("role", "task"), task_point));
  EXPECT_NE(what.find("Placemark[1].ExtendedData.id: required"), std::string::npos) << what;
  what = kml_refusal(kml_base + placemark(kml_data("role", "obstacle") + kml_data("radius", "wide"), task_point));
  EXPECT_NE(what.find("Placemark[1].ExtendedData.radius: expected a number"), std::string::npos) << what;
  what = kml_refusal(kml_base + placemark(kml_data("role", "obstacle"),
                                          "<Polygon><outerBoundaryIs><LinearRing><coordinates>13.42,52.52 "
                                          "13.425,52.52 13.425,52.525 13.421,52.52</coordinates></LinearRing>"
                                          "</outerBoundaryIs></Polygon>"));
  EXPECT_NE(what.find("Placemark[1].geometry: polygon not closed"), std::string::npos) << what;
  what = kml_refusal(kml_base + placemark(kml_data("role", "task") + kml_data("id", "T"),
                                          "<Point><coordinates>13.41;52.52</coordinates></Point>"));
  EXPECT_NE(what.find("Placemark[1].Point.coordinates"), std::string::npos) << what;
}

TEST(ImportKml, RefusesMalformedXmlAndOtherDocuments) {
  EXPECT_THROW(parse_kml_features("<kml><Document>", "in.kml"), InputError);
  EXPECT_THROW(parse_kml_features("<gpx></gpx>", "in.kml"), InputError);
}

TEST(ImportKml, DoesNotExpandExternalEntities) {
  const std::string text = R"(<?xml version="1.0"?><!DOCTYPE kml [<!ENTITY x SYSTEM "file:///etc/passwd">]>)"
                           R"(<kml><Placemark><name>&x;</name><ExtendedData><Data name="role"><value>base</value></Data>)"
                           R"(</ExtendedData><Point><coordinates>13.4,52.5</coordinates></Point></Placemark></kml>)";
  const std::vector<GeoFeature> features = parse_kml_features(text, "in.kml");
  ASSERT_EQ(features.size(), 1u);
  EXPECT_EQ(features[0].properties.value("name", std::string()).find("root"), std::string::npos);
}

}  // namespace
}  // namespace rescueplan::interchange
