#pragma once
// Local map metres <-> WGS84 latitude and longitude, through PROJ, for a scenario's `origin`
// (docs/geographic.md).
//
// The projection is PROJ's ellipsoidal azimuthal equidistant ("+proj=aeqd") centred on the origin, on the
// WGS84 ellipsoid: x east, y north, in metres. Distances and bearings from the origin (usually the base,
// where every route starts) are exact geodesics; any other distance is off by less than d^2 / (6 R^2) at
// distance d from the origin (about 5e-6 at 35 km, the corner of a 50 km map centred on its origin),
// below the transverse Mercator's d^2 / (2 R^2) and far below the 0.1 % the planner can tolerate
// (tests/interchange/georeference_test.cpp measures it against PROJ's geodesic).

#include <memory>
#include <string>

#include "formulation/instance.h"

namespace rescueplan::interchange {

struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

namespace detail {
struct Projection;  // PROJ's objects (projection.h)
}  // namespace detail

// The PROJ string of the projection for `origin`.
std::string projection_definition(const GeoOrigin& origin);

class Georeference {
 public:
  // Throws std::invalid_argument when the origin is out of range, std::runtime_error when PROJ refuses.
  explicit Georeference(const GeoOrigin& origin);
  ~Georeference();
  Georeference(Georeference&&) noexcept;
  Georeference& operator=(Georeference&&) noexcept;
  Georeference(const Georeference&) = delete;
  Georeference& operator=(const Georeference&) = delete;

  const GeoOrigin& origin() const { return origin_; }
  LatLon to_wgs84(Point local) const;
  // Throws std::invalid_argument when the point cannot be projected (for example the antipode).
  Point to_local(LatLon geographic) const;

 private:
  struct Close {
    void operator()(detail::Projection* projection) const noexcept;
  };
  GeoOrigin origin_;
  std::unique_ptr<detail::Projection, Close> proj_;
};

// The geodesic distance in metres between two points on the WGS84 ellipsoid (PROJ's geod_inverse).
double geodesic_distance_m(LatLon a, LatLon b);

}  // namespace rescueplan::interchange
