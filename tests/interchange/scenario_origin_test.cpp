// The scenario's optional "origin" (docs/formats.md): read, range-checked with the field named, written back.
// Kept beside the interchange tests, which are its users, so that one test binary covers georeferencing.

#include <gtest/gtest.h>

#include "formulation/input_error.h"
#include "formulation/scenario_io.h"

namespace rescueplan {
namespace {

std::string scenario_with(const std::string& origin) {
  return R"({"name": "o", )" + origin + R"("bounds": [[-100, -100], [100, 100]], "base": [0, 0], "tasks": [],
    "vehicle_types": [{"name": "uav", "kind": "air", "count": 1, "speed": 10, "range": 1000, "payload": 5}]})";
}

std::string refusal(const std::string& origin) {
  try {
    parse_scenario(scenario_with(origin), "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted " << origin;
  return {};
}

TEST(ScenarioOrigin, IsOptionalAndReadWhenGiven) {
  EXPECT_FALSE(parse_scenario(scenario_with(""), "s.json").origin().has_value());
  const Instance i = parse_scenario(scenario_with(R"("origin": {"lat": 38.7223, "lon": -9.1393}, )"), "s.json");
  ASSERT_TRUE(i.origin().has_value());
  EXPECT_EQ(i.origin()->lat_deg, 38.7223);
  EXPECT_EQ(i.origin()->lon_deg, -9.1393);
}

TEST(ScenarioOrigin, IsWrittenAfterTheNameAndReadsBackTheSame) {
  const Instance i = parse_scenario(scenario_with(R"("origin": {"lat": -33.87, "lon": 151.21}, )"), "s.json");
  const std::string json = scenario_to_json(i);
  EXPECT_NE(json.find("\"name\": \"o\",\n  \"origin\": {\n    \"lat\": -33.87,\n    \"lon\": 151.21\n  },"),
            std::string::npos)
      << json;
  EXPECT_EQ(*parse_scenario(json, "again.json").origin(), *i.origin());
  // Without an origin nothing is written: old scenarios keep their bytes.
  EXPECT_EQ(scenario_to_json(parse_scenario(scenario_with(""), "s.json")).find("origin"), std::string::npos);
}

TEST(ScenarioOrigin, RefusalsNameTheField) {
  EXPECT_NE(refusal(R"("origin": {"lat": 91, "lon": 0}, )").find("s.json: origin.lat: must be a latitude in [-90, 90]"),
            std::string::npos);
  EXPECT_NE(refusal(R"("origin": {"lat": 0, "lon": -180.5}, )").find("s.json: origin.lon: must be a longitude"),
            std::string::npos);
  EXPECT_NE(refusal(R"("origin": {"lat": 0}, )").find("s.json: origin.lon: required field is missing"),
            std::string::npos);
  EXPECT_NE(refusal(R"("origin": {"lat": "north", "lon": 0}, )").find("s.json: origin.lat: expected a number"),
            std::string::npos);
  EXPECT_NE(refusal(R"("origin": [38.7, -9.1], )").find("s.json: origin: expected an object"), std::string::npos);
}

TEST(ScenarioOrigin, TheInstanceChecksItsRangeToo) {
  Instance::Data d;
  d.bounds = {{-1, -1}, {1, 1}};
  d.vehicle_types = {{"uav", VehicleKind::air, 1, 10.0, 100.0, 1.0, 1.0, 0.0}};
  d.origin = GeoOrigin{0.0, 0.0};
  EXPECT_NO_THROW(Instance{d});
  d.origin = GeoOrigin{std::nan(""), 0.0};
  EXPECT_THROW(Instance{d}, InvalidInstance);
}

}  // namespace
}  // namespace rescueplan
