// One golden file per export format (tests/data/interchange/golden/): the bytes of each export of the
// Lisbon fixture, so that any change to an output is seen and reviewed. After an intended change, rewrite
// them with RESCUEPLAN_UPDATE_GOLDEN=1 build/bin/interchange_tests --gtest_filter='Golden*' and read the diff.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "interchange/geojson_export.h"
#include "interchange/kml_export.h"
#include "interchange/mission_files.h"
#include "tests/interchange/interchange_fixtures.h"

namespace rescueplan::interchange {
namespace {

namespace fs = std::filesystem;
using testing::lisbon;
using testing::lisbon_plan;

const fs::path golden_dir = fs::path(testing::data_dir) / "golden";

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_golden(const std::string& name, const std::string& content) {
  const fs::path path = golden_dir / name;
  if (std::getenv("RESCUEPLAN_UPDATE_GOLDEN")) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << content;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " is missing: run with RESCUEPLAN_UPDATE_GOLDEN=1";
  EXPECT_EQ(content, slurp(path)) << "differs from " << path;
}

const Georeference& geo() {
  static const Georeference g(*lisbon().origin());
  return g;
}

TEST(Golden, Geojson) { expect_golden("lisbon.geojson", geojson_export(lisbon(), lisbon_plan(), geo())); }

TEST(Golden, Kml) { expect_golden("lisbon.kml", kml_export(lisbon(), lisbon_plan(), geo())); }

TEST(Golden, QgcPlan) {
  const auto files = qgc_plan_files(plan_missions(lisbon(), lisbon_plan(), geo(), {}));
  ASSERT_FALSE(files.empty());
  for (const MissionFile& f : files) expect_golden("qgc/" + f.name, f.content);
}

TEST(Golden, Waypoints) {
  const auto files = waypoint_files(plan_missions(lisbon(), lisbon_plan(), geo(), {}));
  ASSERT_FALSE(files.empty());
  for (const MissionFile& f : files) expect_golden("waypoints/" + f.name, f.content);
}

TEST(Golden, SameInputsGiveTheSameBytes) {
  EXPECT_EQ(geojson_export(lisbon(), lisbon_plan(), geo()), geojson_export(lisbon(), lisbon_plan(), Georeference(*lisbon().origin())));
}

}  // namespace
}  // namespace rescueplan::interchange
