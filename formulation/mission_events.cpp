#include "formulation/mission_events.h"

#include <fmt/format.h>
#include <set>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "formulation/json_fields.h"
#include "formulation/scenario_objects.h"

namespace rescueplan {
namespace {

using namespace json_fields;

const std::pair<EventType, const char*> event_names[] = {{EventType::new_task, "new_task"},
                                                         {EventType::cancel_task, "cancel_task"},
                                                         {EventType::obstacle, "obstacle"},
                                                         {EventType::vehicle_lost, "vehicle_lost"},
                                                         {EventType::speed_factor, "speed_factor"}};

const KnownFields& event_fields() {
  static const KnownFields fields{{
      {"[]", {"time", "type", "task", "obstacle", "vehicle", "factor"}},
      {"[].task", {"id", "position", "demand", "service_time", "priority", "deadline", "release"}},
      {"[].obstacle", {"center", "radius", "blocks"}},
  }};
  return fields;
}

// The Instance's own checks decide whether a new task or obstacle is acceptable, with its messages; their
// field ("tasks[12].position") is renamed to the event's ("events[3].task.position").
std::string renamed(const std::string& field, const std::string& list, const std::string& to) {
  if (field.rfind(list + "[", 0) != 0) return field;
  const std::size_t close = field.find(']');
  return to + field.substr(close + 1);
}

// What an InvalidInstance says without its field ("<field>: <problem>").
std::string problem_of(const InvalidInstance& e) { return std::string(e.what()).substr(e.field().size() + 2); }

// The scenario's data with the tasks and obstacles known at an event's time.
struct World {
  Instance::Data data;
  std::set<std::string> ids;       // every task id ever used (a cancelled id stays taken)
  std::set<std::string> open_ids;  // tasks that may still be cancelled
};

MissionEvent read_event(const json& e, const std::string& path, const Instance& scenario, World& world,
                        std::set<std::string>& lost) {
  require_object(e, path);
  MissionEvent event;
  event.time_s = number(e, path, "time");
  if (event.time_s < 0.0) throw InvalidInstance(join(path, "time"), fmt::format("must be >= 0, got {:g}", event.time_s));
  if (event.time_s > max_time_s)
    throw InvalidInstance(join(path, "time"), fmt::format("must be at most {:g} s, got {:g}", max_time_s, event.time_s));
  const std::string type = string(e, path, "type");
  bool known = false;
  for (const auto& [t, name] : event_names)
    if (type == name) {
      event.type = t;
      known = true;
    }
  if (!known)
    throw InvalidInstance(join(path, "type"), "unknown event type " + quote_input(type) +
                                                  " (expected new_task, cancel_task, obstacle, vehicle_lost or speed_factor)");
  const auto known_vehicle = [&](const std::string& field) {
    const std::string name = string(e, path, field);
    if (!scenario.vehicle_index(name)) throw InvalidInstance(join(path, field), "no vehicle " + quote_input(name) + " in the scenario");
    if (lost.count(name)) throw InvalidInstance(join(path, field), quote_input(name) + " is already lost");
    return name;
  };
  switch (event.type) {
    case EventType::new_task: {
      event.task = read_task(required(e, path, "task"), join(path, "task"));
      event.task_id = event.task.id;
      if (world.ids.count(event.task.id))
        throw InvalidInstance(join(path, "task.id"), "duplicate task id " + quote_input(event.task.id));
      // A mission time, like every time here: one already past when the task becomes known is most likely a
      // time counted from the event instead.
      if (event.task.has_deadline() && event.task.deadline_s < event.time_s)
        throw InvalidInstance(join(path, "task.deadline"),
                              fmt::format("{:g} s is before the event's time, {:g} s (deadlines count from the mission's start)",
                                          event.task.deadline_s, event.time_s));
      Instance::Data probe = world.data;
      probe.tasks.push_back(event.task);
      try {
        Instance check(std::move(probe));
      } catch (const InvalidInstance& bad) {
        throw InvalidInstance(renamed(bad.field(), "tasks", join(path, "task")), problem_of(bad));
      }
      world.data.tasks.push_back(event.task);
      world.ids.insert(event.task.id);
      world.open_ids.insert(event.task.id);
      break;
    }
    case EventType::cancel_task: {
      event.task_id = string(e, path, "task");
      if (!world.open_ids.count(event.task_id))
        throw InvalidInstance(join(path, "task"), (world.ids.count(event.task_id) ? "already cancelled: " : "no task ") +
                                                      quote_input(event.task_id));
      world.open_ids.erase(event.task_id);
      break;
    }
    case EventType::obstacle: {
      event.obstacle = read_obstacle(required(e, path, "obstacle"), join(path, "obstacle"));
      // Tasks an obstacle covers become unreachable, which replanning reports; only the obstacle's own
      // fields and the base are checked here.
      Instance::Data probe = world.data;
      probe.tasks.clear();
      probe.obstacles.push_back(event.obstacle);
      try {
        Instance check(std::move(probe));
      } catch (const InvalidInstance& bad) {
        const std::string field = bad.field() == "base" ? join(path, "obstacle") : renamed(bad.field(), "obstacles", join(path, "obstacle"));
        throw InvalidInstance(field, bad.field() == "base" ? std::string("covers the base, where every vehicle must return")
                                                           : std::string(problem_of(bad)));
      }
      world.data.obstacles.push_back(event.obstacle);
      break;
    }
    case EventType::vehicle_lost:
      event.vehicle = known_vehicle("vehicle");
      lost.insert(event.vehicle);
      break;
    case EventType::speed_factor:
      event.vehicle = known_vehicle("vehicle");
      event.factor = number(e, path, "factor");
      if (!(event.factor > 0.0 && event.factor <= 1.0))
        throw InvalidInstance(join(path, "factor"), fmt::format("must be in (0, 1], got {:g}", event.factor));
      break;
  }
  return event;
}

using ojson = nlohmann::ordered_json;

ojson point_json(Point p) { return ojson::array({p.x, p.y}); }

}  // namespace

const char* to_string(EventType type) {
  for (const auto& [t, name] : event_names)
    if (t == type) return name;
  return "?";
}

MissionEvents parse_events(const std::string& text, const std::string& source, const Instance& scenario) {
  const json root = parse_text(text, source, &event_fields());
  try {
    if (!root.is_array()) throw InvalidInstance("(top level)", std::string("expected an array of events, got ") + root.type_name());
    World world{scenario.data(), {}, {}};
    for (const Task& t : scenario.tasks()) world.ids.insert(t.id), world.open_ids.insert(t.id);
    std::set<std::string> lost;
    MissionEvents events;
    for (std::size_t i = 0; i < root.size(); ++i) {
      const std::string path = index("events", i);
      events.push_back(read_event(root[i], path, scenario, world, lost));
      if (i > 0 && events[i].time_s < events[i - 1].time_s)
        throw InvalidInstance(join(path, "time"), fmt::format("{:g} s is earlier than the event before ({:g} s)",
                                                              events[i].time_s, events[i - 1].time_s));
    }
    return events;
  } catch (const InvalidInstance& e) {
    throw InputError(source + ": " + e.what());
  }
}

MissionEvents read_events(const std::filesystem::path& path, const Instance& scenario) {
  return parse_events(read_file(path), path.string(), scenario);
}

std::string events_to_json(const MissionEvents& events) {
  ojson root = ojson::array();
  for (const MissionEvent& e : events) {
    ojson o{{"time", e.time_s}, {"type", to_string(e.type)}};
    switch (e.type) {
      case EventType::new_task: {
        ojson t{{"id", e.task.id}, {"position", point_json(e.task.position)}, {"demand", e.task.demand_kg},
                {"service_time", e.task.service_time_s}};
        if (e.task.priority != 1.0) t["priority"] = e.task.priority;
        if (e.task.has_deadline()) t["deadline"] = e.task.deadline_s;
        if (e.task.has_release()) t["release"] = e.task.release_s;
        o["task"] = std::move(t);
        break;
      }
      case EventType::cancel_task: o["task"] = e.task_id; break;
      case EventType::obstacle:
        o["obstacle"] = ojson{{"center", point_json(e.obstacle.center)}, {"radius", e.obstacle.radius_m},
                              {"blocks", to_string(e.obstacle.blocks)}};
        break;
      case EventType::vehicle_lost: o["vehicle"] = e.vehicle; break;
      case EventType::speed_factor:
        o["vehicle"] = e.vehicle;
        o["factor"] = e.factor;
        break;
    }
    root.push_back(std::move(o));
  }
  require_finite_numbers(root, "events");
  return root.dump(2) + "\n";
}

double EventTimeline::factor_at(std::size_t v, double t) const {
  double f = 1.0;
  for (const auto& [from, factor] : speed_factors[v])
    if (from <= t) f = factor;
  return f;
}

EventTimeline timeline_of(const Instance& scenario, const MissionEvents& events) {
  EventTimeline tl;
  tl.tasks = scenario.tasks();
  tl.released_s.assign(tl.tasks.size(), 0.0);
  tl.cancelled_s.assign(tl.tasks.size(), std::nullopt);
  tl.obstacles = scenario.obstacles();
  tl.obstacle_from_s.assign(tl.obstacles.size(), 0.0);
  tl.lost_s.assign(scenario.vehicles().size(), std::nullopt);
  tl.speed_factors.assign(scenario.vehicles().size(), {});
  for (const MissionEvent& e : events) switch (e.type) {
      case EventType::new_task:
        tl.tasks.push_back(e.task);
        tl.released_s.push_back(e.time_s);
        tl.cancelled_s.push_back(std::nullopt);
        break;
      case EventType::cancel_task:
        for (std::size_t k = 0; k < tl.tasks.size(); ++k)
          if (tl.tasks[k].id == e.task_id) tl.cancelled_s[k] = e.time_s;
        break;
      case EventType::obstacle:
        tl.obstacles.push_back(e.obstacle);
        tl.obstacle_from_s.push_back(e.time_s);
        break;
      case EventType::vehicle_lost: tl.lost_s[*scenario.vehicle_index(e.vehicle)] = e.time_s; break;
      case EventType::speed_factor:
        tl.speed_factors[*scenario.vehicle_index(e.vehicle)].emplace_back(e.time_s, e.factor);
        break;
    }
  return tl;
}

Instance with_all_tasks(const Instance& scenario, const EventTimeline& timeline) {
  Instance::Data d = scenario.data();
  d.tasks = timeline.tasks;
  return Instance(std::move(d));
}

}  // namespace rescueplan
