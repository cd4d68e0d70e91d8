#include "formulation/plan_io.h"

#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <iomanip>
#include <limits>
#include <ostream>
#include <utility>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "formulation/json_fields.h"
#include "formulation/known_fields.h"
#include "formulation/objective.h"

namespace rescueplan {
namespace {

using namespace json_fields;
using ojson = nlohmann::ordered_json;

MethodValue read_method_value(const json& j, const std::string& field) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    return j.get<std::uint64_t>();
  if (j.is_number_integer()) return j.get<std::int64_t>();
  if (j.is_number()) return as_number(j, field);
  // Nested values are kept as their JSON text so that nothing a foreign tool recorded is lost.
  return j.dump();
}

std::vector<std::string> read_task_ids(const json& route, const std::string& path) {
  const json& tasks = array(route, path, "tasks");
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < tasks.size(); ++i) ids.push_back(as_string(tasks[i], index(join(path, "tasks"), i)));
  return ids;
}

Route read_route(const json& r, const std::string& path) {
  require_object(r, path);
  Route route;
  route.vehicle = string(r, path, "vehicle");
  route.tasks = read_task_ids(r, path);
  route.distance_m = number(r, path, "distance_m");
  route.duration_s = number(r, path, "duration_s");
  route.load_kg = number(r, path, "load_kg");
  if (member(r, "sorties")) {
    const json& sorties = array(r, path, "sorties");
    for (std::size_t k = 0; k < sorties.size(); ++k) {
      const std::string at = index(join(path, "sorties"), k);
      if (!sorties[k].is_array()) throw InvalidInstance(at, std::string("expected an array of task ids, got ") + type_name(sorties[k]));
      std::vector<std::string> ids;
      for (std::size_t i = 0; i < sorties[k].size(); ++i) ids.push_back(as_string(sorties[k][i], index(at, i)));
      route.sorties.push_back(std::move(ids));
    }
  }
  if (member(r, "arrivals")) {
    const json& arrivals = array(r, path, "arrivals");
    std::vector<double> a;
    for (std::size_t i = 0; i < arrivals.size(); ++i) a.push_back(as_number(arrivals[i], index(join(path, "arrivals"), i)));
    route.arrivals = std::move(a);
  }
  const json& points = array(r, path, "path");
  for (std::size_t i = 0; i < points.size(); ++i) route.path.push_back(as_point(points[i], index(join(path, "path"), i)));
  if (member(r, "times")) {
    const json& times = array(r, path, "times");
    std::vector<double> t;
    for (std::size_t i = 0; i < times.size(); ++i) t.push_back(as_number(times[i], index(join(path, "times"), i)));
    route.times = std::move(t);
  }
  if (member(r, "notes")) {
    const json& notes = array(r, path, "notes");
    for (std::size_t i = 0; i < notes.size(); ++i) route.notes.push_back(as_string(notes[i], index(join(path, "notes"), i)));
  }
  return route;
}

// A number, or null for "none" (NaN), or the strings "inf" for an infeasibility proof.
double certificate_number(const json& c, const std::string& key) {
  const std::string path = "method.certificate";
  // null is written for "none" and must be read back as such, so it is not the missing field that
  // `required` (which takes null for absent) would report.
  const auto it = c.find(key);
  if (it == c.end()) throw InvalidInstance(join(path, key), "required field is missing");
  const json& v = *it;
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (v.is_string() && v.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
  return as_number(v, join(path, key));
}

Certificate read_certificate(const json& c) {
  const std::string path = "method.certificate";
  require_object(c, path);
  Certificate cert;
  cert.objective = string(c, path, "objective");
  if (!objective_from_string(cert.objective))
    throw InvalidInstance(join(path, "objective"),
                          "unknown value \"" + cert.objective + "\" (expected makespan, distance or latency)");
  cert.model = string(c, path, "model");
  cert.objective_value = certificate_number(c, "objective_value");
  cert.lower_bound = certificate_number(c, "lower_bound");
  cert.lower_bound_name = string(c, path, "lower_bound_name");
  cert.gap_pct = certificate_number(c, "gap_pct");
  return cert;
}

ojson certificate_number_json(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return "inf";
  return v;
}

ojson certificate_json(const Certificate& c) {
  return ojson{{"objective", c.objective},
               {"model", c.model},
               {"objective_value", certificate_number_json(c.objective_value)},
               {"lower_bound", certificate_number_json(c.lower_bound)},
               {"lower_bound_name", c.lower_bound_name},
               {"gap_pct", certificate_number_json(c.gap_pct)}};
}

Plan read_plan_json(const json& root) {
  require_object(root, "");
  Plan plan;
  plan.scenario = member(root, "scenario") ? string(root, "", "scenario") : "";
  if (const json* m = member(root, "method")) {
    require_object(*m, "method");
    for (auto it = m->begin(); it != m->end(); ++it) {
      if (it.key() == "certificate")
        plan.certificate = read_certificate(it.value());
      else
        plan.method.emplace_back(it.key(), read_method_value(it.value(), "method." + it.key()));
    }
  }
  const std::string status = string(root, "", "status");
  const auto parsed = plan_status_from_string(status);
  if (!parsed)
    throw InvalidInstance("status", "unknown value \"" + status + "\" (expected optimal, feasible, infeasible or timeout)");
  plan.status = *parsed;
  if (member(root, "reason")) plan.reason = string(root, "", "reason");
  const json& summary = required(root, "", "summary");
  require_object(summary, "summary");
  plan.summary.makespan_s = number(summary, "summary", "makespan_s");
  plan.summary.total_distance_m = number(summary, "summary", "total_distance_m");
  plan.summary.energy_j = number(summary, "summary", "energy_j");
  plan.summary.weighted_latency_s = optional_number(summary, "summary", "weighted_latency_s");
  if (member(summary, "late_tasks")) {
    const long long late = integer(summary, "summary", "late_tasks");
    if (late < 0 || late > static_cast<long long>(max_tasks))
      throw InvalidInstance("summary.late_tasks", fmt::format("must be between 0 and {}, got {}", max_tasks, late));
    plan.summary.late_tasks = static_cast<int>(late);
  }
  const json& routes = array(root, "", "routes");
  for (std::size_t k = 0; k < routes.size(); ++k) plan.routes.push_back(read_route(routes[k], index("routes", k)));
  if (member(root, "violations")) {
    const json& vs = array(root, "", "violations");
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const std::string path = index("violations", k);
      require_object(vs[k], path);
      Violation v;
      v.code = string(vs[k], path, "code");
      if (member(vs[k], "vehicle")) v.vehicle = string(vs[k], path, "vehicle");
      if (member(vs[k], "where")) v.where = string(vs[k], path, "where");
      v.amount = number_or(vs[k], path, "amount", 0.0);
      if (member(vs[k], "message")) v.message = string(vs[k], path, "message");
      plan.violations.push_back(std::move(v));
    }
  }
  return plan;
}

ojson method_value_json(const MethodValue& v) {
  return std::visit([](const auto& x) { return ojson(x); }, v);
}

}  // namespace

Plan parse_plan(const std::string& text, const std::string& source) {
  const json root = parse_text(text, source, &plan_fields());
  try {
    return read_plan_json(root);
  } catch (const InvalidInstance& e) {
    throw InputError(source + ": " + e.what());
  }
}

Plan read_plan(const std::filesystem::path& path) { return parse_plan(read_file(path), path.string()); }

namespace {

ojson plan_document(const Plan& plan) {
  ojson root = ojson::object();
  root["scenario"] = plan.scenario;
  ojson method = ojson::object();
  for (const auto& [k, v] : plan.method) method[k] = method_value_json(v);
  if (plan.certificate) method["certificate"] = certificate_json(*plan.certificate);
  root["method"] = method;
  root["status"] = to_string(plan.status);
  if (!plan.reason.empty()) root["reason"] = plan.reason;
  root["summary"] = ojson{{"makespan_s", plan.summary.makespan_s},
                          {"total_distance_m", plan.summary.total_distance_m},
                          {"energy_j", plan.summary.energy_j}};
  if (plan.summary.weighted_latency_s) root["summary"]["weighted_latency_s"] = *plan.summary.weighted_latency_s;
  if (plan.summary.late_tasks) root["summary"]["late_tasks"] = *plan.summary.late_tasks;
  ojson routes = ojson::array();
  for (const Route& r : plan.routes) {
    ojson route = ojson::object();
    route["vehicle"] = r.vehicle;
    route["tasks"] = r.tasks;
    route["distance_m"] = r.distance_m;
    route["duration_s"] = r.duration_s;
    route["load_kg"] = r.load_kg;
    if (!r.sorties.empty()) route["sorties"] = r.sorties;
    if (r.arrivals) route["arrivals"] = *r.arrivals;
    ojson path = ojson::array();
    for (const auto& p : r.path) path.push_back(ojson::array({p.x, p.y}));
    route["path"] = std::move(path);
    if (r.times) route["times"] = *r.times;
    if (!r.notes.empty()) route["notes"] = r.notes;
    routes.push_back(std::move(route));
  }
  root["routes"] = std::move(routes);
  if (!plan.violations.empty()) {
    ojson vs = ojson::array();
    for (const Violation& v : plan.violations)
      vs.push_back(ojson{{"code", v.code}, {"vehicle", v.vehicle}, {"where", v.where}, {"amount", v.amount},
                         {"message", v.message}});
    root["violations"] = vs;
  }
  require_finite_numbers(root, "plan");
  return root;
}

}  // namespace

std::string plan_to_json(const Plan& plan) { return plan_document(plan).dump(2) + "\n"; }

void write_plan(const std::filesystem::path& path, const Plan& plan) {
  const ojson root = plan_document(plan);
  // operator<< with a width of 2 is dump(2), serialised straight into the stream.
  write_file_atomically(path, [&root](std::ostream& out) { out << std::setw(2) << root << '\n'; });
}

}  // namespace rescueplan
