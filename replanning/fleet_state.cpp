#include "replanning/fleet_state.h"

#include <algorithm>
#include <fmt/format.h>

#include "formulation/evaluate.h"
#include "formulation/input_error.h"
#include "formulation/route_clock.h"

namespace rescueplan::replanning {
namespace {

constexpr std::size_t base_stop = static_cast<std::size_t>(-1);
// Arc lengths closer than this are one place: a task "reached" at the point the vehicle stands on.
constexpr double same_place_m = 1e-9;

VehicleState state_of(const Instance& instance, const Route& route, std::size_t vehicle, double t,
                      const std::string& where) {
  VehicleState s;
  s.vehicle = vehicle;
  s.route = &route;
  const std::optional<RouteClock> clock = RouteClock::of(instance, route);
  const std::optional<StopArcs> stops = stop_arcs(instance, route);
  if (!clock || !stops)
    throw InputError(where + ": the route's times are malformed or its stops are not on its path, so where " +
                     route.vehicle + " is at a given time is not defined");
  const VehicleType& type = *instance.type_of_vehicle(route.vehicle);
  double arc = clock->arc_at(t);
  double dwell_end = 0.0;
  if (route.times) {
    // Written times (a speed profile's, or another tool's) may carry a stop's dwell, its service or the
    // turnaround, into the segment after it: the vehicle is still at the stop until the dwell ends, not
    // creeping on with the dwell cut short.
    for (std::size_t k = stops->tasks.size(); k-- > 0;) {
      if (stops->arc_m[k] > arc + same_place_m) continue;
      const double dwell = stops->tasks[k] == base_stop ? type.turnaround_s : instance.tasks()[stops->tasks[k]].service_time_s;
      const double end = clock->time_at_arc(stops->arc_m[k]) + dwell;
      if (t < end) {
        arc = stops->arc_m[k];
        dwell_end = end;
      }
      break;
    }
  }
  const std::vector<double>& arcs = clock->vertex_arcs();
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    // A dwell's end (the point again, later) not reached by t is not flown yet.
    if (arcs[i] > arc + same_place_m || (route.times && i > 0 && (*route.times)[i] > t)) break;
    s.flown.push_back(route.path[i]);
    s.flown_times.push_back(route.times ? (*route.times)[i] : clock->time_at_arc(arcs[i]));
  }
  if (s.flown.empty() || arcs[s.flown.size() - 1] < arc - same_place_m) {
    s.flown.push_back(clock->point_at(arc));
    s.flown_times.push_back(std::min(t, clock->time_at_arc(arc)));
  }
  s.position = s.flown.back();
  s.free_s = std::max({t, clock->time_leaving_arc(arc), dwell_end});

  // Which stops are behind it; the sortie it is on.
  bool moved = arc > same_place_m;
  std::size_t next = 0;
  if (moved) s.sorties.emplace_back();
  for (; next < stops->tasks.size() && stops->arc_m[next] <= arc + same_place_m; ++next) {
    if (stops->tasks[next] == base_stop) {
      s.sorties.emplace_back();
      continue;
    }
    s.sorties.back().push_back(instance.tasks()[stops->tasks[next]].id);
  }
  const bool finished = arc >= clock->length_m() - same_place_m;
  // Back at the base between two sorties: the next sortie is not begun yet.
  const bool between = next > 0 && stops->tasks[next - 1] == base_stop && stops->arc_m[next - 1] >= arc - same_place_m;
  if (between) s.sorties.pop_back();
  if (s.sorties.size() == 1 && s.sorties.front().empty() && !moved) s.sorties.clear();
  s.sorties_begun = static_cast<int>(s.sorties.size());
  s.out = moved && !finished && !between;
  // Its tasks not reached: those of the open sortie stay aboard; later ones go back to the pool.
  bool aboard = s.out;
  for (; next < stops->tasks.size(); ++next) {
    if (stops->tasks[next] == base_stop) {
      aboard = false;
      continue;
    }
    (aboard ? s.carried : s.later).push_back(instance.tasks()[stops->tasks[next]].id);
  }
  if (!s.out) s.back_s = moved ? clock->time_at_arc(arc) : 0.0;
  if (!moved) {  // never left: it is at the base and was free from its ready time
    s.flown.clear();
    s.flown_times.clear();
    s.position = instance.base();
    s.free_s = std::max(t, type.ready_s);
  }
  return s;
}

}  // namespace

double used_on_open_sortie_kg(const Instance& instance, const VehicleState& s) {
  double kg = 0.0;
  if (s.out && !s.sorties.empty())
    for (const std::string& id : s.sorties.back()) kg += instance.tasks()[*instance.task_index(id)].demand_kg;
  return kg;
}

FleetState fleet_state_at(const Instance& instance, const Plan& plan, double at_s, const EventTimeline& timeline,
                          const std::string& source) {
  FleetState fleet;
  fleet.at_s = at_s;
  for (std::size_t v = 0; v < instance.vehicles().size(); ++v) {
    VehicleState idle;
    idle.vehicle = v;
    idle.position = instance.base();
    idle.free_s = std::max(at_s, instance.vehicle_types()[instance.vehicles()[v].type].ready_s);
    fleet.vehicles.push_back(std::move(idle));
  }
  for (std::size_t r = 0; r < plan.routes.size(); ++r) {
    const Route& route = plan.routes[r];
    const auto v = instance.vehicle_index(route.vehicle);
    if (!v) throw InputError(fmt::format("{}: routes[{}].vehicle: no vehicle \"{}\" in the scenario", source, r, route.vehicle));
    for (const std::string& id : route.tasks)
      if (!instance.task_index(id)) throw InputError(fmt::format("{}: routes[{}].tasks: no task \"{}\" in the scenario", source, r, id));
    const double t = timeline.lost_s[*v] ? std::min(at_s, *timeline.lost_s[*v]) : at_s;
    fleet.vehicles[*v] = state_of(instance, route, *v, t, fmt::format("{}: routes[{}]", source, r));
  }
  for (const VehicleState& s : fleet.vehicles)
    for (const auto& sortie : s.sorties) fleet.reached.insert(fleet.reached.end(), sortie.begin(), sortie.end());
  return fleet;
}

}  // namespace rescueplan::replanning
