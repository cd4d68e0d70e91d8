#include "viewer/mission_page.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "core/markup_escape.h"
#include "formulation/atomic_file.h"
#include "formulation/evaluate.h"
#include "formulation/tolerance.h"
#include "validation/event_rules.h"
#include "validation/validate.h"
#include "viewer/vehicle_track.h"
#include "viewer/viewer_assets.h"

namespace rescueplan::viewer {
namespace {

using ojson = nlohmann::ordered_json;

// A millimetre or a millisecond: far below a pixel on any map of a mission, and short to write.
double rounded(double x) { return std::round(x * 1000.0) / 1000.0; }

ojson point_json(Point p) { return ojson::array({rounded(p.x), rounded(p.y)}); }

// A limit as a number, or null where there is none (a benchmark file's unlimited range).
ojson limit_json(double x) { return std::isfinite(x) ? ojson(x) : ojson(nullptr); }

// With a timeline (a replanned plan's events), every obstacle in force at some time, each new one with the
// time it appears ("from"), and each task with when it became known ("known_from", new tasks) and when it
// was cancelled ("cancelled"); `instance` then holds every task (with_all_tasks).
ojson scenario_json(const Instance& instance, const EventTimeline* timeline) {
  ojson obstacles = ojson::array();
  const std::vector<Obstacle>& in_force = timeline ? timeline->obstacles : instance.obstacles();
  for (std::size_t k = 0; k < in_force.size(); ++k) {
    const Obstacle& o = in_force[k];
    obstacles.push_back({{"center", point_json(o.center)}, {"radius", o.radius_m}, {"blocks", rescueplan::to_string(o.blocks)}});
    if (timeline && timeline->obstacle_from_s[k] > 0.0) obstacles.back()["from"] = timeline->obstacle_from_s[k];
  }
  ojson tasks = ojson::array();
  for (std::size_t k = 0; k < instance.tasks().size(); ++k) {
    const Task& t = instance.tasks()[k];
    tasks.push_back({{"id", t.id},
                     {"position", point_json(t.position)},
                     {"demand", t.demand_kg},
                     {"service_time", t.service_time_s},
                     {"priority", t.priority},
                     {"deadline", t.has_deadline() ? ojson(t.deadline_s) : ojson(nullptr)}});
    if (!timeline) continue;
    if (timeline->released_s[k] > 0.0) tasks.back()["known_from"] = timeline->released_s[k];
    if (timeline->cancelled_s[k]) tasks.back()["cancelled"] = *timeline->cancelled_s[k];
  }
  ojson types = ojson::array();
  for (const VehicleType& v : instance.vehicle_types())
    types.push_back({{"name", v.name},
                     {"kind", rescueplan::to_string(v.kind)},
                     {"count", v.count},
                     {"speed", v.speed_mps},
                     {"range", limit_json(v.range_m)},
                     {"payload", limit_json(v.payload_kg)},
                     {"sorties", v.sorties},
                     {"turnaround", v.turnaround_s}});
  const geometry::Box& b = instance.bounds();
  return {{"name", instance.name()},
          {"bounds", ojson::array({point_json(b.min), point_json(b.max)})},
          {"base", point_json(instance.base())},
          {"safety_distance", instance.safety_distance_m()},
          {"obstacles", std::move(obstacles)},
          {"tasks", std::move(tasks)},
          {"vehicle_types", std::move(types)}};
}

ojson method_value_json(const MethodValue& v) {
  return std::visit([](const auto& x) { return ojson(x); }, v);
}

ojson violations_json(const std::vector<Violation>& violations) {
  ojson out = ojson::array();
  for (const Violation& v : violations)
    out.push_back({{"code", v.code}, {"vehicle", v.vehicle}, {"where", v.where}, {"message", v.message}});
  return out;
}

ojson plan_json(const Plan& plan) {
  ojson method = ojson::object();
  for (const auto& [key, value] : plan.method) method[key] = method_value_json(value);
  ojson summary = {{"makespan_s", plan.summary.makespan_s},
                   {"total_distance_m", plan.summary.total_distance_m},
                   {"energy_j", plan.summary.energy_j}};
  if (plan.summary.weighted_latency_s) summary["weighted_latency_s"] = *plan.summary.weighted_latency_s;
  if (plan.summary.late_tasks) summary["late_tasks"] = *plan.summary.late_tasks;
  return {{"scenario", plan.scenario}, {"status", rescueplan::to_string(plan.status)}, {"reason", plan.reason},
          {"method", std::move(method)}, {"summary", std::move(summary)}};
}

ojson route_json(const Instance& instance, const Route& route) {
  const std::size_t type_index = instance.vehicles()[*instance.vehicle_index(route.vehicle)].type;
  const VehicleType& type = instance.vehicle_types()[type_index];
  const RouteMetrics metrics = evaluate_route(instance, route);
  const VehicleTrack track = vehicle_track(instance, route);
  ojson tasks = ojson::array(), late = ojson::array(), sortie_of = ojson::array(), arrivals = ojson::array();
  const auto sorties = sorties_consistent(route) ? sorties_of(route) : std::vector<std::vector<std::string>>{route.tasks};
  for (std::size_t k = 0; k < sorties.size(); ++k)
    for (std::size_t i = 0; i < sorties[k].size(); ++i) sortie_of.push_back(k);
  for (std::size_t i = 0; i < route.tasks.size(); ++i) {
    const std::size_t task = *instance.task_index(route.tasks[i]);
    tasks.push_back(task);
    if (i < metrics.arrivals_s.size()) {
      arrivals.push_back(rounded(metrics.arrivals_s[i]));
      late.push_back(!within_limit(metrics.arrivals_s[i], instance.tasks()[task].deadline_s));
    }
  }
  ojson sortie_spans = ojson::array();
  for (std::size_t s = 0; s < metrics.sortie_start_s.size() && s < metrics.sortie_end_s.size(); ++s)
    sortie_spans.push_back(ojson::array({rounded(metrics.sortie_start_s[s]), rounded(metrics.sortie_end_s[s])}));
  ojson samples = ojson::array();
  for (const TrackSample& s : track.samples)
    samples.push_back(ojson::array({rounded(s.position.x), rounded(s.position.y), rounded(s.time_s)}));
  return {{"vehicle", route.vehicle},
          {"type", type_index},
          {"kind", rescueplan::to_string(type.kind)},
          {"tasks", std::move(tasks)},
          {"arrivals", std::move(arrivals)},
          {"late", std::move(late)},
          {"sortie_of", std::move(sortie_of)},
          {"sorties", std::move(sortie_spans)},
          {"distance_m", metrics.distance_m},
          {"duration_s", metrics.duration_s},
          {"load_kg", metrics.load_kg},
          {"timing", to_string(track.timing)},
          {"stops_located", track.stops_located},
          {"notes", route.notes},
          {"track", std::move(samples)}};
}

// The template with each {{NAME}} replaced by its value; values are not scanned again, so a "{{" in the
// script or the data stays as it is.
struct Placeholder {
  std::string_view name;
  std::string value;
};

std::string fill_placeholders(std::string_view page, const std::vector<Placeholder>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find("{{", at);
    if (open == std::string_view::npos) break;
    const std::size_t close = page.find("}}", open);
    if (close == std::string_view::npos) break;
    const std::string_view name = page.substr(open + 2, close - open - 2);
    const auto it = std::find_if(values.begin(), values.end(), [name](const Placeholder& v) { return v.name == name; });
    if (it == values.end()) throw std::logic_error("viewer.html: unknown placeholder {{" + std::string(name) + "}}");
    out.append(page.substr(at, open - at)).append(it->value);
    at = close + 2;
  }
  return out.append(page.substr(at));
}

template <std::size_t N>
std::string joined(const std::array<std::string_view, N>& chunks) {
  std::string s;
  for (std::string_view c : chunks) s.append(c);
  return s;
}

}  // namespace

ojson mission_data(const Instance& scenario, const Plan& plan, const MissionEvents* events) {
  const std::optional<EventTimeline> timeline = events ? std::optional(timeline_of(scenario, *events)) : std::nullopt;
  const Instance instance = timeline ? with_all_tasks(scenario, *timeline) : scenario;
  ojson routes = ojson::array();
  double end_s = 0.0;
  for (const Route& r : plan.routes) {
    routes.push_back(route_json(instance, r));
    const ojson& track = routes.back()["track"];
    if (!track.empty()) end_s = std::max(end_s, track.back()[2].get<double>());
  }
  const validation::ValidationReport report =
      events ? validation::validate_with_events(scenario, *events, plan) : validation::validate_plan(instance, plan);
  return {{"scenario", scenario_json(instance, timeline ? &*timeline : nullptr)},
          {"plan", plan_json(plan)},
          {"validation", {{"valid", report.valid()}, {"violations", violations_json(report.violations)},
                          {"warnings", violations_json(report.warnings)}}},
          {"routes", std::move(routes)},
          {"end_s", end_s}};
}

std::string json_for_script(const ojson& data) {
  const std::string text = data.dump(-1, ' ', false, ojson::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    // Outside strings JSON has none of these characters, so each is inside a string, where \u is valid.
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else out += c;
  }
  return out;
}

std::string mission_page(const Instance& instance, const Plan& plan, const MissionEvents* events) {
  const std::string title = "rescueplan: " + instance.name() + " (" + rescueplan::to_string(plan.status) + ")";
  const std::vector<Placeholder> values = {{"TITLE", escape_markup(title)},
                                           {"STYLE", joined(assets::style)},
                                           {"SCRIPT", joined(assets::script)},
                                           {"DATA", json_for_script(mission_data(instance, plan, events))}};
  return fill_placeholders(joined(assets::page_html), values);
}

void write_mission_page(const std::filesystem::path& file, const Instance& instance, const Plan& plan,
                        const MissionEvents* events) {
  const std::string page = mission_page(instance, plan, events);
  write_file_atomically(file, page);
}

}  // namespace rescueplan::viewer
