#include "interchange/georeference.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <geodesic.h>
#include <proj.h>

namespace rescueplan::interchange {

// One PROJ context per Georeference: PROJ objects are not to be shared across threads, and each export or
// import owns its own.
struct Georeference::Proj {
  PJ_CONTEXT* context = nullptr;
  PJ* projection = nullptr;

  ~Proj() {
    if (projection) proj_destroy(projection);
    if (context) proj_context_destroy(context);
  }
};

std::string projection_definition(const GeoOrigin& origin) {
  // %.17g: the origin exactly as given, so that two runs on the same scenario build the same projection.
  return fmt::format("+proj=aeqd +lat_0={:.17g} +lon_0={:.17g} +x_0=0 +y_0=0 +ellps=WGS84 +units=m",
                     origin.lat_deg, origin.lon_deg);
}

Georeference::Georeference(const GeoOrigin& origin) : origin_(origin), proj_(std::make_unique<Proj>()) {
  if (!(origin.lat_deg >= -90.0 && origin.lat_deg <= 90.0) || !(origin.lon_deg >= -180.0 && origin.lon_deg <= 180.0))
    throw std::invalid_argument(fmt::format("origin ({:g}, {:g}) is not a latitude in [-90, 90] and a longitude "
                                            "in [-180, 180]", origin.lat_deg, origin.lon_deg));
  proj_->context = proj_context_create();
  if (!proj_->context) throw std::runtime_error("PROJ: cannot create a context");
  // The definition needs no grid or database file: no network, no proj.db look-up of an EPSG code.
  proj_->projection = proj_create(proj_->context, projection_definition(origin).c_str());
  if (!proj_->projection)
    throw std::runtime_error(fmt::format("PROJ refuses {}: {}", projection_definition(origin),
                                         proj_context_errno_string(proj_->context, proj_context_errno(proj_->context))));
}

Georeference::~Georeference() = default;
Georeference::Georeference(Georeference&&) noexcept = default;
Georeference& Georeference::operator=(Georeference&&) noexcept = default;

LatLon Georeference::to_wgs84(Point local) const {
  PJ_COORD c = proj_coord(local.x, local.y, 0.0, 0.0);
  c = proj_trans(proj_->projection, PJ_INV, c);
  if (!std::isfinite(c.lp.lam) || !std::isfinite(c.lp.phi))
    throw std::invalid_argument(fmt::format("({:g}, {:g}) m has no WGS84 position", local.x, local.y));
  return {proj_todeg(c.lp.phi), proj_todeg(c.lp.lam)};
}

Point Georeference::to_local(LatLon geographic) const {
  if (!(geographic.lat_deg >= -90.0 && geographic.lat_deg <= 90.0) ||
      !(geographic.lon_deg >= -180.0 && geographic.lon_deg <= 180.0))
    throw std::invalid_argument(fmt::format("latitude {:g}, longitude {:g} is out of range", geographic.lat_deg,
                                            geographic.lon_deg));
  PJ_COORD c = proj_coord(proj_torad(geographic.lon_deg), proj_torad(geographic.lat_deg), 0.0, 0.0);
  c = proj_trans(proj_->projection, PJ_FWD, c);
  if (!std::isfinite(c.xy.x) || !std::isfinite(c.xy.y))
    throw std::invalid_argument(fmt::format("latitude {:g}, longitude {:g} cannot be projected around the origin",
                                            geographic.lat_deg, geographic.lon_deg));
  return {c.xy.x, c.xy.y};
}

double geodesic_distance_m(LatLon a, LatLon b) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1.0 / 298.257223563);  // WGS84
  double s12 = 0.0;
  geod_inverse(&g, a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, &s12, nullptr, nullptr);
  return s12;
}

}  // namespace rescueplan::interchange
