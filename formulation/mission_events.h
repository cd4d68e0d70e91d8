#pragma once
// What happens during a mission, as an events file describes it (docs/formats.md, "Events"): new and
// cancelled tasks, obstacles that appear, vehicles lost or slowed. Read and checked against the scenario, so
// that nothing downstream (replanning, the simulator, the validator) meets an event it cannot apply.
//
//   const MissionEvents events = read_events("events.json", scenario);
//   for (const MissionEvent& e : events) std::cout << e.time_s << " " << to_string(e.type) << "\n";

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "formulation/instance.h"

namespace rescueplan {

enum class EventType { new_task, cancel_task, obstacle, vehicle_lost, speed_factor };

const char* to_string(EventType type);

struct MissionEvent {
  double time_s = 0.0;  // from the mission start
  EventType type = EventType::new_task;
  Task task;             // new_task
  std::string task_id;   // cancel_task (new_task: task.id)
  Obstacle obstacle;     // obstacle: in force from time_s on
  std::string vehicle;   // vehicle_lost, speed_factor
  double factor = 1.0;   // speed_factor, in (0, 1]
};

// In file order, which is also time order (times never decrease; events at one time apply in file order).
using MissionEvents = std::vector<MissionEvent>;

// Throws InputError "<source>: events[i].<field>: <problem>" on anything wrong: an unknown type, task or
// vehicle, a time negative or earlier than the one before, a new task with a duplicate id or inside an
// obstacle in force at its time (or out of the map), a factor outside (0, 1], a vehicle lost twice, or an
// obstacle with the base inside it.
MissionEvents parse_events(const std::string& text, const std::string& source, const Instance& scenario);
MissionEvents read_events(const std::filesystem::path& path, const Instance& scenario);

std::string events_to_json(const MissionEvents& events);

// What the events say about each task, vehicle and obstacle over the whole mission: the rules a plan that
// was replanned must keep (validation/event_rules.h) and the world a replan sees at its time.
struct EventTimeline {
  // The scenario's tasks, then every new task, in event order; each with when it became known (0 for the
  // scenario's) and when it was cancelled, if it was.
  std::vector<Task> tasks;
  std::vector<double> released_s;
  std::vector<std::optional<double>> cancelled_s;
  // The scenario's obstacles (from 0), then every new one, with the time it is in force from.
  std::vector<Obstacle> obstacles;
  std::vector<double> obstacle_from_s;
  // Per vehicle of the scenario (Instance::vehicles order).
  std::vector<std::optional<double>> lost_s;
  std::vector<std::vector<std::pair<double, double>>> speed_factors;  // (from time, factor), in time order

  // The speed factor of vehicle `v` at time `t` (1 before any event).
  double factor_at(std::size_t v, double t) const;
};

EventTimeline timeline_of(const Instance& scenario, const MissionEvents& events);

// The scenario with every task any event adds (cancelled ones included) and its own obstacles: the
// instance a replanned plan names its tasks in. Its tasks are EventTimeline::tasks, in that order.
Instance with_all_tasks(const Instance& scenario, const EventTimeline& timeline);

}  // namespace rescueplan
