#include "pipeline/legs.h"

#include "paths/geodesic_legs.h"

namespace rescueplan::pipeline {

ChosenLegs::ChosenLegs(const Instance& instance, const GeometryProfiles& profiles, const SolveOptions& options) {
  if (options.paths == LegKind::rrt) {
    paths::RrtOptions o = options.rrt;
    o.seed = options.seed;
    auto made = std::make_unique<paths::RrtLegs>(instance, profiles, o);
    rrt_ = made.get();
    legs_ = std::move(made);
  } else {
    legs_ = paths::geodesic_legs(instance, profiles);
  }
}

std::vector<paths::LegReport> ChosenLegs::rrt_reports() const { return rrt_ ? rrt_->reports() : std::vector<paths::LegReport>{}; }

}  // namespace rescueplan::pipeline
