// The executable's PROJ and KML functions: each loads rescueplan-geodata.so on first use
// (core/solver_module.h).
#include "core/solver_module.h"
#include "interchange/geodata_module.h"

namespace rescueplan::interchange {
namespace detail {

Projection* open_projection(const std::string& definition) {
  return solver_module::table<GeodataModule>().open_projection(definition);
}

// Only a projection that was opened is closed, so the module is loaded by then.
void close_projection(Projection* projection) noexcept {
  solver_module::table<GeodataModule>().close_projection(projection);
}

LatLon project_inverse(const Projection& projection, geometry::Point local) {
  return solver_module::table<GeodataModule>().project_inverse(projection, local);
}

geometry::Point project_forward(const Projection& projection, LatLon geographic) {
  return solver_module::table<GeodataModule>().project_forward(projection, geographic);
}

double wgs84_geodesic_m(LatLon a, LatLon b) {
  return solver_module::table<GeodataModule>().wgs84_geodesic_m(a, b);
}

}  // namespace detail

std::vector<GeoFeature> parse_kml_features(const std::string& text, const std::string& source) {
  return solver_module::table<GeodataModule>().parse_kml_features(text, source);
}

ImportedScenario import_kml(const std::filesystem::path& path, ImportOptions options) {
  return solver_module::table<GeodataModule>().import_kml(path, std::move(options));
}

}  // namespace rescueplan::interchange
