#include "interchange/georeference.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "interchange/projection.h"

namespace rescueplan::interchange {

std::string projection_definition(const GeoOrigin& origin) {
  // %.17g: the origin exactly as given, so that two runs on the same scenario build the same projection.
  return fmt::format("+proj=aeqd +lat_0={:.17g} +lon_0={:.17g} +x_0=0 +y_0=0 +ellps=WGS84 +units=m",
                     origin.lat_deg, origin.lon_deg);
}

void Georeference::Close::operator()(detail::Projection* projection) const noexcept {
  detail::close_projection(projection);
}

Georeference::Georeference(const GeoOrigin& origin) : origin_(origin) {
  if (!(origin.lat_deg >= -90.0 && origin.lat_deg <= 90.0) || !(origin.lon_deg >= -180.0 && origin.lon_deg <= 180.0))
    throw std::invalid_argument(fmt::format("origin ({:g}, {:g}) is not a latitude in [-90, 90] and a longitude "
                                            "in [-180, 180]", origin.lat_deg, origin.lon_deg));
  proj_.reset(detail::open_projection(projection_definition(origin)));
}

Georeference::~Georeference() = default;
Georeference::Georeference(Georeference&&) noexcept = default;
Georeference& Georeference::operator=(Georeference&&) noexcept = default;

LatLon Georeference::to_wgs84(Point local) const {
  const LatLon geographic = detail::project_inverse(*proj_, local);
  if (!std::isfinite(geographic.lat_deg) || !std::isfinite(geographic.lon_deg))
    throw std::invalid_argument(fmt::format("({:g}, {:g}) m has no WGS84 position", local.x, local.y));
  return geographic;
}

Point Georeference::to_local(LatLon geographic) const {
  if (!(geographic.lat_deg >= -90.0 && geographic.lat_deg <= 90.0) ||
      !(geographic.lon_deg >= -180.0 && geographic.lon_deg <= 180.0))
    throw std::invalid_argument(fmt::format("latitude {:g}, longitude {:g} is out of range", geographic.lat_deg,
                                            geographic.lon_deg));
  const Point local = detail::project_forward(*proj_, geographic);
  if (!std::isfinite(local.x) || !std::isfinite(local.y))
    throw std::invalid_argument(fmt::format("latitude {:g}, longitude {:g} cannot be projected around the origin",
                                            geographic.lat_deg, geographic.lon_deg));
  return local;
}

double geodesic_distance_m(LatLon a, LatLon b) { return detail::wgs84_geodesic_m(a, b); }

}  // namespace rescueplan::interchange
