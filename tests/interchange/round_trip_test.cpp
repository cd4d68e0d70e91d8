// An export imports back to the same scenario: GeoJSON and KML, with the positions as close as the 7
// decimals of the files allow (about 1 cm) and every other field exact.

#include <gtest/gtest.h>

#include "interchange/geojson_export.h"
#include "interchange/geojson_import.h"
#include "interchange/kml_export.h"
#include "interchange/kml_import.h"
#include "tests/interchange/interchange_fixtures.h"

namespace rescueplan::interchange {
namespace {

using testing::lisbon;
using testing::lisbon_plan;

// 7 decimals of a degree: at most 0.5e-7 degrees of latitude, 5.6 mm, each way.
constexpr double position_tolerance_m = 0.012;

void expect_same_scenario(const Instance& a, const Instance& b) {
  EXPECT_EQ(a.name(), b.name());
  ASSERT_TRUE(a.origin() && b.origin());
  EXPECT_EQ(*a.origin(), *b.origin());
  EXPECT_EQ(a.safety_distance_m(), b.safety_distance_m());
  EXPECT_LT(distance(a.base(), b.base()), position_tolerance_m);
  EXPECT_LT(distance(a.bounds().min, b.bounds().min), position_tolerance_m);
  EXPECT_LT(distance(a.bounds().max, b.bounds().max), position_tolerance_m);
  ASSERT_EQ(a.num_tasks(), b.num_tasks());
  for (std::size_t k = 0; k < a.num_tasks(); ++k) {
    const Task &s = a.tasks()[k], &t = b.tasks()[k];
    EXPECT_EQ(s.id, t.id);
    EXPECT_LT(distance(s.position, t.position), position_tolerance_m) << s.id;
    EXPECT_EQ(s.demand_kg, t.demand_kg);
    EXPECT_EQ(s.service_time_s, t.service_time_s);
    EXPECT_EQ(s.priority, t.priority);
    EXPECT_EQ(s.deadline_s, t.deadline_s);
  }
  ASSERT_EQ(a.obstacles().size(), b.obstacles().size());
  for (std::size_t k = 0; k < a.obstacles().size(); ++k) {
    EXPECT_LT(distance(a.obstacles()[k].center, b.obstacles()[k].center), position_tolerance_m);
    EXPECT_EQ(a.obstacles()[k].radius_m, b.obstacles()[k].radius_m);
    EXPECT_EQ(a.obstacles()[k].blocks, b.obstacles()[k].blocks);
  }
  ASSERT_EQ(a.vehicle_types().size(), b.vehicle_types().size());
  for (std::size_t k = 0; k < a.vehicle_types().size(); ++k) {
    const VehicleType &s = a.vehicle_types()[k], &t = b.vehicle_types()[k];
    EXPECT_EQ(s.name, t.name);
    EXPECT_EQ(s.kind, t.kind);
    EXPECT_EQ(s.count, t.count);
    EXPECT_EQ(s.speed_mps, t.speed_mps);
    EXPECT_EQ(s.range_m, t.range_m);
    EXPECT_EQ(s.payload_kg, t.payload_kg);
    EXPECT_EQ(s.sorties, t.sorties);
    EXPECT_EQ(s.turnaround_s, t.turnaround_s);
  }
}

TEST(RoundTrip, GeojsonExportImportsBackToTheSameScenario) {
  const Georeference geo(*lisbon().origin());
  const std::string text = geojson_export(lisbon(), lisbon_plan(), geo);
  const ImportedScenario back = scenario_from_features(parse_geojson_features(text, "export.geojson"), {}, "export.geojson");
  EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();
  expect_same_scenario(lisbon(), back.instance);
}

TEST(RoundTrip, KmlExportImportsBackToTheSameScenario) {
  const Georeference geo(*lisbon().origin());
  const std::string text = kml_export(lisbon(), lisbon_plan(), geo);
  const ImportedScenario back = scenario_from_features(parse_kml_features(text, "export.kml"), {}, "export.kml");
  EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();
  expect_same_scenario(lisbon(), back.instance);
}

TEST(RoundTrip, ImportExportImportIsAFixedPoint) {
  ImportOptions options;
  const ImportedScenario first = import_geojson(testing::data_dir + "lisbon.geojson", options);
  const Georeference geo(*first.instance.origin());
  const std::string text = geojson_export(first.instance, Plan{}, geo);
  const ImportedScenario second = scenario_from_features(parse_geojson_features(text, "e.geojson"), {}, "e.geojson");
  expect_same_scenario(first.instance, second.instance);
}

TEST(RoundTrip, ScenarioOriginSurvivesTheScenarioFile) {
  const Instance again = parse_scenario(scenario_to_json(lisbon()), "again.json");
  ASSERT_TRUE(again.origin().has_value());
  EXPECT_EQ(*again.origin(), *lisbon().origin());
}

}  // namespace
}  // namespace rescueplan::interchange
