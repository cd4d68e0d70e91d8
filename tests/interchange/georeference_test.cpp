// The projection's accuracy, measured against PROJ's own geodesic (geod_inverse), and its round trip.

#include <geodesic.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "interchange/georeference.h"

namespace rescueplan::interchange {
namespace {

double geod_distance(LatLon a, LatLon b) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1.0 / 298.257223563);
  double s12 = 0.0;
  geod_inverse(&g, a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, &s12, nullptr, nullptr);
  return s12;
}

// A 50 km x 50 km map centred on the origin, sampled every 5 km: 121 points, 7,260 pairs.
std::vector<Point> map_grid() {
  std::vector<Point> points;
  for (double x = -25000.0; x <= 25000.0; x += 5000.0)
    for (double y = -25000.0; y <= 25000.0; y += 5000.0) points.push_back({x, y});
  return points;
}

class Origins : public ::testing::TestWithParam<GeoOrigin> {};

// The planner's distances are the local Euclidean ones: across the map they must stay within 0.1 % of the
// true (geodesic) distance between the same two places.
TEST_P(Origins, PlaneDistancesAreWithinATenthOfAPercentOfGeodesicsAcrossFiftyKilometres) {
  const Georeference geo(GetParam());
  const std::vector<Point> grid = map_grid();
  std::vector<LatLon> wgs;
  for (const Point& p : grid) wgs.push_back(geo.to_wgs84(p));
  double worst = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i)
    for (std::size_t j = i + 1; j < grid.size(); ++j) {
      const double plane = distance(grid[i], grid[j]);
      const double geodesic = geod_distance(wgs[i], wgs[j]);
      worst = std::max(worst, std::abs(plane - geodesic) / geodesic);
    }
  EXPECT_LT(worst, 1e-3);
  // What aeqd promises (docs/geographic.md): about (35 km)^2 / (6 R^2), a few parts per million.
  EXPECT_LT(worst, 2e-5) << "worst relative error " << worst;
  std::ostringstream text;
  text << std::setprecision(3) << worst;
  RecordProperty("worst_relative_error", text.str());
}

// Distances from the origin are exact geodesics on the ellipsoid (the reason for the azimuthal equidistant).
TEST_P(Origins, DistancesFromTheOriginAreGeodesic) {
  const Georeference geo(GetParam());
  const LatLon o{GetParam().lat_deg, GetParam().lon_deg};
  for (const Point& p : map_grid()) {
    if (norm(p) == 0.0) continue;
    EXPECT_NEAR(norm(p), geod_distance(o, geo.to_wgs84(p)), 1e-6 * norm(p));
  }
}

TEST_P(Origins, LocalToWgs84AndBackIsWithinAMillimetre) {
  const Georeference geo(GetParam());
  double worst = 0.0;
  for (const Point& p : map_grid()) {
    const Point back = geo.to_local(geo.to_wgs84(p));
    worst = std::max(worst, distance(p, back));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst, 1e-6) << "PROJ's aeqd inverts to far below a millimetre";
}

TEST_P(Origins, TheOriginIsTheLocalZeroAndXPointsEastYNorth) {
  const Georeference geo(GetParam());
  const LatLon o = geo.to_wgs84({0.0, 0.0});
  EXPECT_NEAR(o.lat_deg, GetParam().lat_deg, 1e-12);
  EXPECT_NEAR(o.lon_deg, GetParam().lon_deg, 1e-12);
  const LatLon east = geo.to_wgs84({1000.0, 0.0}), north = geo.to_wgs84({0.0, 1000.0});
  EXPECT_GT(east.lon_deg, o.lon_deg);
  EXPECT_NEAR(east.lat_deg, o.lat_deg, 1e-3);
  EXPECT_GT(north.lat_deg, o.lat_deg);
  EXPECT_NEAR(north.lon_deg, o.lon_deg, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AroundTheWorld, Origins,
                         ::testing::Values(GeoOrigin{0.0, 0.0}, GeoOrigin{38.7223, -9.1393}, GeoOrigin{-33.87, 151.21},
                                           GeoOrigin{64.15, -21.94}, GeoOrigin{78.22, 15.65}, GeoOrigin{10.0, 179.9}));

TEST(Georeference, RefusesAnOriginOutOfRange) {
  EXPECT_THROW(Georeference(GeoOrigin{91.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(Georeference(GeoOrigin{0.0, -180.5}), std::invalid_argument);
  EXPECT_THROW(Georeference(GeoOrigin{std::nan(""), 0.0}), std::invalid_argument);
}

TEST(Georeference, RefusesAPositionOutOfRange) {
  const Georeference geo(GeoOrigin{38.7, -9.1});
  EXPECT_THROW(geo.to_local({95.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(geo.to_local({0.0, 200.0}), std::invalid_argument);
}

TEST(Georeference, GeodesicDistanceMatchesAKnownValue) {
  // One degree of latitude at the equator on WGS84: 110,574.4 m.
  EXPECT_NEAR(geodesic_distance_m({0.0, 0.0}, {1.0, 0.0}), 110574.4, 0.1);
}

}  // namespace
}  // namespace rescueplan::interchange
