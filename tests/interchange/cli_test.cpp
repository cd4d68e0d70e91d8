// `rescueplan import` and `rescueplan export` run as subprocesses: exit codes, messages that name the file,
// the feature and the property, and no output left behind on a refusal.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "formulation/scenario_io.h"
#include "tests/app/command_fixture.h"

namespace rescueplan {
namespace {

using namespace app_testing;

const fs::path data = fs::path(RESCUEPLAN_TEST_DATA_DIR) / "interchange";

using ImportCommand = Command;
using ExportCommand = Command;

TEST_F(ImportCommand, GeojsonWritesAScenarioAndWarnsAboutThePolygon) {
  const fs::path out = dir / "s.json";
  const Result run = rescueplan({"import", "geojson", (data / "lisbon.geojson").string(), "--fleet",
                                 (data / "fleet.json").string(), "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("warning: "), std::string::npos);
  EXPECT_NE(run.err.find("smallest enclosing circle"), std::string::npos) << run.err;
  const Instance i = read_scenario(out);
  EXPECT_EQ(i.num_tasks(), 4u);
  EXPECT_TRUE(i.origin().has_value());
}

TEST_F(ImportCommand, BadFeatureExitsTwoNamingFileFeatureAndPropertyAndWritesNothing) {
  const fs::path bad = dir / "bad.geojson";
  std::ofstream(bad) << R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [13.4, 52.5]}, "properties": {"role": "base"}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [13.41, 52.5]}, "properties": {"role": "task", "id": "T1", "demand": "lots"}}]})";
  const fs::path out = dir / "s.json";
  const Result run = rescueplan({"import", "geojson", bad.string(), "--out", out.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(bad.string() + ": features[1].properties.demand: expected a number"), std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(files_in_dir(), std::vector<std::string>{"bad.geojson"});
}

TEST_F(ImportCommand, KmlExitsTwoOnMalformedXml) {
  const fs::path bad = dir / "bad.kml";
  std::ofstream(bad) << "<kml><Document><Placemark>";
  const Result run = rescueplan({"import", "kml", bad.string(), "--out", (dir / "s.json").string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(bad.string()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("malformed XML"), std::string::npos) << run.err;
}

TEST_F(ImportCommand, BadOriginOptionExitsTwo) {
  const Result run = rescueplan({"import", "geojson", (data / "lisbon.geojson").string(), "--origin", "38.7",
                                 "--out", (dir / "s.json").string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--origin"), std::string::npos) << run.err;
}

TEST_F(ExportCommand, EveryFormatExitsZeroAndWritesItsOutput) {
  const std::string scenario = (data / "lisbon-scenario.json").string(), plan = (data / "lisbon-plan.json").string();
  for (const char* format : {"geojson", "kml"}) {
    const fs::path out = dir / (std::string("plan.") + format);
    const Result run = rescueplan({"export", scenario, plan, "--format", format, "--out", out.string()});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::is_regular_file(out)) << format;
  }
  for (const char* format : {"qgc", "waypoints"}) {
    const fs::path out = dir / format;
    const Result run = rescueplan({"export", scenario, plan, "--format", format, "--out", out.string()});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    ASSERT_TRUE(fs::is_directory(out)) << format;
    EXPECT_FALSE(fs::is_empty(out));
    // A second export replaces the folder whole, leaving no temporary folder beside it.
    EXPECT_EQ(rescueplan({"export", scenario, plan, "--format", format, "--out", out.string()}).exit_code, 0);
  }
  std::vector<std::string> names = files_in_dir();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"plan.geojson", "plan.kml", "qgc", "waypoints"}));
}

TEST_F(ExportCommand, ScenarioWithoutOriginNeedsTheOriginOption) {
  // The fixture without its origin.
  nlohmann::json s = nlohmann::json::parse(slurp(data / "lisbon-scenario.json"));
  s.erase("origin");
  const fs::path scenario = dir / "plain.json";
  std::ofstream(scenario) << s.dump();
  const std::string plan = (data / "lisbon-plan.json").string();
  const fs::path out = dir / "out.geojson";
  Result run = rescueplan({"export", scenario.string(), plan, "--format", "geojson", "--out", out.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(scenario.string() + ": origin:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--origin"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
  run = rescueplan({"export", scenario.string(), plan, "--format", "geojson", "--origin", "38.7223,-9.1393", "--out",
                    out.string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(ExportCommand, OriginOptionThatContradictsTheScenarioExitsTwo) {
  const std::string scenario = (data / "lisbon-scenario.json").string(), plan = (data / "lisbon-plan.json").string();
  const fs::path out = dir / "out.geojson";
  Result run = rescueplan({"export", scenario, plan, "--format", "geojson", "--origin", "52.52,13.405", "--out",
                           out.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("would draw it elsewhere"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
  // The same origin again is no contradiction.
  run = rescueplan({"export", scenario, plan, "--format", "geojson", "--origin", "38.7223,-9.1393", "--out", out.string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST_F(ExportCommand, PlanOfAnotherScenarioExitsTwo) {
  nlohmann::json p = nlohmann::json::parse(slurp(data / "lisbon-plan.json"));
  p["routes"][0]["vehicle"] = "zeppelin-1";
  const fs::path plan = dir / "other.json";
  std::ofstream(plan) << p.dump();
  const fs::path out = dir / "qgc";
  const Result run = rescueplan({"export", (data / "lisbon-scenario.json").string(), plan.string(), "--format", "qgc",
                                 "--out", out.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("routes[0].vehicle"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ExportCommand, UnknownFormatAndBadAltitudeExitTwo) {
  const std::string scenario = (data / "lisbon-scenario.json").string(), plan = (data / "lisbon-plan.json").string();
  EXPECT_EQ(rescueplan({"export", scenario, plan, "--format", "gpx", "--out", (dir / "x").string()}).exit_code, 2);
  EXPECT_EQ(rescueplan({"export", scenario, plan, "--format", "qgc", "--altitude", "-5", "--out", (dir / "x").string()})
                .exit_code,
            2);
  EXPECT_TRUE(files_in_dir().empty());
}

}  // namespace
}  // namespace rescueplan
