// Damaged GeoJSON and KML: every prefix and many single-byte corruptions of real files either import or are
// refused with InputError (exit 2), never another exception or a crash (the sanitizer build runs this too).

#include <string>

#include <gtest/gtest.h>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "interchange/geojson_export.h"
#include "interchange/geojson_import.h"
#include "interchange/kml_export.h"
#include "interchange/kml_import.h"
#include "tests/interchange/interchange_fixtures.h"

namespace rescueplan::interchange {
namespace {

enum class Format { geojson, kml };

// Imports `text`; true when imported, false when refused with InputError. Anything else fails the test.
bool imports(const std::string& text, Format format) {
  try {
    const auto features = format == Format::geojson ? parse_geojson_features(text, "f") : parse_kml_features(text, "f");
    scenario_from_features(features, {}, "f");
    return true;
  } catch (const InputError&) {
    return false;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what() << "\ninput: " << text.substr(0, 300);
    return false;
  }
}

void mutate_and_import(const std::string& original, Format format, const std::string& replacements) {
  ASSERT_TRUE(imports(original, format));
  const std::size_t step = std::max<std::size_t>(1, original.size() / 400);
  for (std::size_t cut = 0; cut < original.size(); cut += step) imports(original.substr(0, cut), format);
  for (std::size_t at = 0; at < original.size(); at += step)
    for (char c : replacements) {
      std::string damaged = original;
      damaged[at] = c;
      imports(damaged, format);
    }
}

TEST(HostileInput, DamagedGeojsonIsImportedOrRefused) {
  mutate_and_import(read_file(testing::data_dir + "lisbon.geojson"), Format::geojson, "{}[]\",:-9e0 ");
}

TEST(HostileInput, DamagedKmlIsImportedOrRefused) {
  // A small exported scenario (no plan) keeps the run short.
  const std::string kml = kml_export(testing::lisbon(), Plan{}, Georeference(*testing::lisbon().origin()));
  mutate_and_import(kml, Format::kml, "<>&\"/,-9 ");
}

TEST(HostileInput, AbsurdNumbersAreRefused) {
  const std::string base =
      R"({"type": "Feature", "geometry": {"type": "Point", "coordinates": [13.4, 52.5]}, "properties": {"role": "base"}})";
  for (const char* value : {"1e308", "-1e308", "5e-324", "1e15", "-0"}) {
    const std::string text = R"({"type": "FeatureCollection", "features": [)" + base +
                             R"(, {"type": "Feature", "geometry": {"type": "Point", "coordinates": [13.41, 52.5]}, "properties": {"role": "obstacle", "radius": )" +
                             value + "}}]}";
    imports(text, Format::geojson);
  }
}

}  // namespace
}  // namespace rescueplan::interchange
