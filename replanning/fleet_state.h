#pragma once
// Where the fleet stands at a time T of a mission flown by a plan: per vehicle, the part of its route
// already flown (kept exactly), the tasks it has reached, the tasks of the sortie it is out on (whose
// supplies it carries), and when and with how many sorties left it can next leave the base.

#include <optional>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/mission_events.h"
#include "formulation/plan.h"

namespace rescueplan::replanning {

struct VehicleState {
  std::size_t vehicle = 0;         // index into Instance::vehicles()
  const Route* route = nullptr;    // its route in the plan; nullptr: idle at the base all along
  geometry::Polyline flown;        // the path up to T (its last point: where it is), empty when idle
  std::vector<double> flown_times;  // one per point of `flown`
  std::vector<std::vector<std::string>> sorties;  // tasks reached by T, per sortie begun (the last may be open)
  std::vector<std::string> carried;  // out on a sortie: its tasks not yet reached, in planned order
  bool out = false;                  // away from the base on a sortie at T
  geometry::Point position;          // at T
  double free_s = 0.0;               // when it may move on from `position` (after a service under way)
  double back_s = 0.0;               // at the base: when it got back (0 if it never left)
  int sorties_begun = 0;
  std::vector<std::string> later;    // tasks of sorties it had not begun by T (back to the pool)
};

struct FleetState {
  double at_s = 0.0;
  std::vector<VehicleState> vehicles;  // one per Instance::vehicles(), in that order
  std::vector<std::string> reached;    // every task reached by T
};

// The supplies (kg) the tasks reached on the sortie `s` is out on used (0 when it is not out); `instance`
// knows those tasks. What a vehicle that loads spare supplies has left is its payload less this, less what
// it still carries for its sortie.
double used_on_open_sortie_kg(const Instance& instance, const VehicleState& s);

// `instance` must know every task and vehicle of `plan`. Throws InputError naming the route when a route's
// times are malformed or its stops are not on its path (nothing then says where the vehicle is).
// The states point into `plan`, which must outlive them. A vehicle lost before T is where it was lost, with what it had reached by then.
FleetState fleet_state_at(const Instance& instance, const Plan& plan, double at_s, const EventTimeline& timeline,
                          const std::string& source);

}  // namespace rescueplan::replanning
