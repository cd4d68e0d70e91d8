#pragma once
// Where a vehicle is at each moment of its route: the path's points with the times the plan implies, so that
// the mission page moves its marker by straight interpolation between two samples (docs/viewer.md).

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::viewer {

struct TrackSample {
  Point position;
  double time_s = 0.0;
};

// How a track was timed, said on the page: by the plan's speed profile, by the cruise speed (with the
// service time and the turnaround spent standing at the stop), or, for benchmark files whose distances are
// not lengths of the path, stop to stop by the evaluator's arrivals.
enum class TrackTiming { times, cruise_speed, stops };

struct VehicleTrack {
  std::vector<TrackSample> samples;  // times non-decreasing; a stop with a dwell appears twice
  TrackTiming timing = TrackTiming::cruise_speed;
  // False when some stop is not on the path (the validator reports it): the track is then the path at
  // cruise speed without dwells, and the route's arrivals are unknown.
  bool stops_located = true;
};

// The track of a route whose vehicle and tasks the instance knows, with `times` (if any) one per path point
// and non-decreasing (viewer/plan_scenario_match.h checks both). The times at the stops are the arrivals of
// formulation/evaluate.h: docs/formats.md, "Timing".
VehicleTrack vehicle_track(const Instance& instance, const Route& route);

const char* to_string(TrackTiming timing);

}  // namespace rescueplan::viewer
