#include "paths/geodesic_legs.h"

#include <stdexcept>

#include "geometry/sampling.h"
#include "geometry/shortest_paths.h"

namespace rescueplan::paths {
namespace {

class GeodesicLegs final : public LegPaths {
 public:
  explicit GeodesicLegs(const Instance& instance)
      : instance_(instance),
        air_(instance.blocking_discs(VehicleKind::air)),
        ground_(instance.blocking_discs(VehicleKind::ground)) {}

  geometry::Polyline leg(VehicleKind kind, std::size_t from, std::size_t to) const override {
    const geometry::Point a = instance_.location(from), b = instance_.location(to);
    if (instance_.fixed_distances()) return {a, b};
    const geometry::ShortestPaths& paths = kind == VehicleKind::air ? air_ : ground_;
    const auto path = paths.path(a, b);
    if (!path)
      throw std::runtime_error("no " + std::string(to_string(kind)) + " path from location " + std::to_string(from) +
                               " to " + std::to_string(to));
    return geometry::sample(*path, paths.field());
  }

 private:
  const Instance& instance_;
  geometry::ShortestPaths air_;
  geometry::ShortestPaths ground_;
};

}  // namespace

std::unique_ptr<LegPaths> geodesic_legs(const Instance& instance) { return std::make_unique<GeodesicLegs>(instance); }

}  // namespace rescueplan::paths
