#include "interchange/projection.h"

#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <geodesic.h>
#include <proj.h>

namespace rescueplan::interchange::detail {

struct Projection {
  PJ_CONTEXT* context = nullptr;
  PJ* projection = nullptr;

  ~Projection() {
    if (projection) proj_destroy(projection);
    if (context) proj_context_destroy(context);
  }
};

Projection* open_projection(const std::string& definition) {
  auto p = std::make_unique<Projection>();
  p->context = proj_context_create();
  if (!p->context) throw std::runtime_error("PROJ: cannot create a context");
  // The definitions used need no grid or database file: no network, no proj.db look-up of an EPSG code.
  p->projection = proj_create(p->context, definition.c_str());
  if (!p->projection)
    throw std::runtime_error(fmt::format("PROJ refuses {}: {}", definition,
                                         proj_context_errno_string(p->context, proj_context_errno(p->context))));
  return p.release();
}

void close_projection(Projection* projection) noexcept { delete projection; }

LatLon project_inverse(const Projection& projection, geometry::Point local) {
  PJ_COORD c = proj_coord(local.x, local.y, 0.0, 0.0);
  c = proj_trans(projection.projection, PJ_INV, c);
  return {proj_todeg(c.lp.phi), proj_todeg(c.lp.lam)};
}

geometry::Point project_forward(const Projection& projection, LatLon geographic) {
  PJ_COORD c = proj_coord(proj_torad(geographic.lon_deg), proj_torad(geographic.lat_deg), 0.0, 0.0);
  c = proj_trans(projection.projection, PJ_FWD, c);
  return {c.xy.x, c.xy.y};
}

double wgs84_geodesic_m(LatLon a, LatLon b) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1.0 / 298.257223563);  // WGS84
  double s12 = 0.0;
  geod_inverse(&g, a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, &s12, nullptr, nullptr);
  return s12;
}

}  // namespace rescueplan::interchange::detail
