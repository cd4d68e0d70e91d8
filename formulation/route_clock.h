#pragma once
// Where a vehicle is along its route at any time: the plan's `times` where written, else the timing rule of
// docs/formats.md (its cruise speed from the type's ready time, a dwell of the service time at each task and
// of the turnaround at the base between sorties). Replanning cuts a route at a time with it; the validator
// and the simulator ask it where a vehicle was.
//
//   const auto clock = RouteClock::of(instance, route);   // nothing: some stop is not on the path
//   geometry::Point p = clock->point_at(clock->arc_at(420.0));

#include <optional>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan {

class RouteClock {
 public:
  // Nothing when the route's times are malformed (not one per point, decreasing) or, without times, when
  // some stop is not on the path. Throws std::invalid_argument on a vehicle the instance does not know.
  static std::optional<RouteClock> of(const Instance& instance, const Route& route);

  double start_s() const { return knots_.front().time_s; }
  double end_s() const { return knots_.back().time_s; }
  double length_m() const { return arcs_.back(); }
  // Arc length from the path's start at time t (clamped to the route's span); in a dwell it stays put.
  double arc_at(double t) const;
  // The first time the vehicle is at arc length `arc` (its arrival there).
  double time_at_arc(double arc) const;
  // The last time it is at `arc`: when it leaves a dwell there (the arrival where it does not stop).
  double time_leaving_arc(double arc) const;
  geometry::Point point_at(double arc) const;
  // Arc length of each path point.
  const std::vector<double>& vertex_arcs() const { return arcs_; }

 private:
  struct Knot {
    double arc_m;
    double time_s;
  };
  RouteClock(geometry::Polyline path, std::vector<double> arcs, std::vector<Knot> knots)
      : path_(std::move(path)), arcs_(std::move(arcs)), knots_(std::move(knots)) {}

  geometry::Polyline path_;
  std::vector<double> arcs_;
  std::vector<Knot> knots_;  // (arc, time), both non-decreasing; a dwell is two knots at one arc
};

}  // namespace rescueplan
