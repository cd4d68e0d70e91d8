#include "paths/geodesic_legs.h"

#include <stdexcept>

#include "geometry/sampling.h"

namespace rescueplan::paths {
namespace {

class GeodesicLegs final : public LegPaths {
 public:
  GeodesicLegs(const Instance& instance, const GeometryProfiles& profiles) : instance_(instance), profiles_(profiles) {}
  // Owns its profiles.
  explicit GeodesicLegs(const Instance& instance)
      : instance_(instance), owned_(std::make_unique<const GeometryProfiles>(instance)), profiles_(*owned_) {}

  geometry::Polyline leg(VehicleKind kind, std::size_t from, std::size_t to) const override {
    const geometry::Point a = instance_.location(from), b = instance_.location(to);
    if (instance_.fixed_distances()) return {a, b};
    const KindGeometry& profile = profiles_.of(kind);
    const auto path = profile.paths().path(a, b);
    if (!path)
      throw std::runtime_error("no " + std::string(to_string(kind)) + " path from location " + std::to_string(from) +
                               " to " + std::to_string(to));
    return geometry::sample(*path, profile.field());
  }

 private:
  const Instance& instance_;
  std::unique_ptr<const GeometryProfiles> owned_;
  const GeometryProfiles& profiles_;
};

}  // namespace

std::unique_ptr<LegPaths> geodesic_legs(const Instance& instance, const GeometryProfiles& profiles) {
  return std::make_unique<GeodesicLegs>(instance, profiles);
}

std::unique_ptr<LegPaths> geodesic_legs(const Instance& instance) { return std::make_unique<GeodesicLegs>(instance); }

}  // namespace rescueplan::paths
