#pragma once

// The entry points of rescueplan-geodata.so (core/solver_module.h): PROJ's projections and geodesics, and
// the KML reader (libxml2).

#include "interchange/kml_import.h"
#include "interchange/projection.h"

namespace rescueplan::interchange {

struct GeodataModule {
  static constexpr const char* name = "geodata";
  static constexpr const char* needs = "PROJ and libxml2, for WGS84 positions and KML";
  decltype(&detail::open_projection) open_projection;
  decltype(&detail::close_projection) close_projection;
  decltype(&detail::project_inverse) project_inverse;
  decltype(&detail::project_forward) project_forward;
  decltype(&detail::wgs84_geodesic_m) wgs84_geodesic_m;
  decltype(&interchange::parse_kml_features) parse_kml_features;
  decltype(&interchange::import_kml) import_kml;
};

}  // namespace rescueplan::interchange
