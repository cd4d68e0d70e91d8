#pragma once
// PROJ itself, for georeference.h: the only code that includes PROJ, in the solver part rescueplan-geodata.so
// (core/solver_module.h). Points are metres (x east, y north) or degrees; non-finite when PROJ has no answer.

#include <string>

#include "geometry/point.h"
#include "interchange/georeference.h"

namespace rescueplan::interchange::detail {

// Creates the projection of a PROJ definition in a context of its own (PROJ objects are not to be shared
// across threads, and each export or import owns its own). Throws std::runtime_error when PROJ refuses.
Projection* open_projection(const std::string& definition);
void close_projection(Projection* projection) noexcept;

LatLon project_inverse(const Projection& projection, geometry::Point local);
geometry::Point project_forward(const Projection& projection, LatLon geographic);

// The WGS84 geodesic distance (Karney's algorithm, in PROJ's geodesic.h).
double wgs84_geodesic_m(LatLon a, LatLon b);

}  // namespace rescueplan::interchange::detail
