// `rescueplan check`: what a planner wants to know about a scenario before planning.

#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <numeric>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/scenario_input.h"
#include "formulation/constructive_check.h"
#include "formulation/input_error.h"
#include "formulation/obvious_infeasibility.h"
#include "formulation/tolerance.h"

namespace rescueplan::app {
namespace {

std::string limit(double v, const char* unit) {
  return std::isfinite(v) ? fmt::format("{:g} {}", v, unit) : std::string("unlimited");
}

void print_report(const Instance& instance, DistanceModel model, std::ostream& out) {
  const TravelMatrices travel = travel_matrices(instance, model);
  const double total_demand = std::accumulate(instance.tasks().begin(), instance.tasks().end(), 0.0,
                                              [](double s, const Task& t) { return s + t.demand_kg; });
  int blocks_all = 0, blocks_ground = 0;
  for (const Obstacle& o : instance.obstacles()) (o.blocks == Blocks::all ? blocks_all : blocks_ground)++;

  out << fmt::format("scenario {}\n", shortened(instance.name(), 80));
  out << fmt::format("  map        [{:g}, {:g}] x [{:g}, {:g}] m, base ({:g}, {:g}), safety distance {:g} m\n",
                     instance.bounds().min.x, instance.bounds().max.x, instance.bounds().min.y,
                     instance.bounds().max.y, instance.base().x, instance.base().y, instance.safety_distance_m());
  if (instance.fixed_distances())
    out << fmt::format("  distances  fixed by the file ({})\n", instance.fixed_distances()->convention);
  out << fmt::format("  tasks      {}, total demand {:g} kg\n", instance.num_tasks(), total_demand);
  out << fmt::format("  obstacles  {} ({} block all, {} block ground only)\n", instance.obstacles().size(),
                     blocks_all, blocks_ground);
  out << "  fleet\n";
  for (const VehicleType& t : instance.vehicle_types())
    out << fmt::format("    {:<10} {:>3} x {:<6} {:7.2f} km/h  range {:<10} payload {}{}{}\n", t.name, t.count,
                       to_string(t.kind), t.speed_mps * 3.6, limit(t.range_m, "m"), limit(t.payload_kg, "kg"),
                       t.sorties > 1 ? fmt::format("  {} sorties, turnaround {:g} s", t.sorties, t.turnaround_s) : "",
                       t.spare_supplies ? "  spare supplies" : "");

  const auto servable = servable_types(instance, travel);
  out << fmt::format("  who can serve each task alone (payload, and the {} round trip within range):\n",
                     model == DistanceModel::geodesic ? "geodesic" : "straight-line");
  int unservable = 0, unreachable_in_time = 0;
  const std::vector<double> earliest = earliest_arrivals(instance, travel);
  for (std::size_t k = 0; k < instance.num_tasks(); ++k) {
    const Task& t = instance.tasks()[k];
    std::string types;
    for (std::size_t ti : servable[k]) types += (types.empty() ? "" : ", ") + instance.vehicle_types()[ti].name;
    if (types.empty()) {
      types = "NONE";
      ++unservable;
    }
    const double d = travel.ground(0, k + 1);
    // The earliest arrival any type could make alone, against the deadline: the triage question "can
    // anyone get there in time?" answered before planning.
    std::string timing = std::isfinite(earliest[k]) ? fmt::format("  earliest {:7.1f} s", earliest[k]) : "";
    if (t.priority != 1.0) timing += fmt::format("  priority {:g}", t.priority);
    if (t.has_release()) timing += fmt::format("  released {:g} s", t.release_s);
    if (t.has_deadline()) {
      const bool in_time = std::isfinite(earliest[k]) && within_limit(earliest[k], t.deadline_s);
      timing += fmt::format("  deadline {:g} s{}", t.deadline_s, in_time || !std::isfinite(earliest[k]) ? "" : "  CANNOT BE MET");
      if (!in_time && std::isfinite(earliest[k])) ++unreachable_in_time;
    }
    out << fmt::format("    {:<6} demand {:6.1f} kg  at {:7.0f} m  -> {}{}\n", shortened(t.id, 60), t.demand_kg, d, types,
                       timing);
  }
  if (unreachable_in_time > 0)
    out << fmt::format("  warning: {} task(s) whose deadline no vehicle can meet, even on a direct trip\n",
                       unreachable_in_time);
  const ConstructiveResult c = constructive_assignment(instance, travel);
  out << fmt::format("  constructive assignment: {}\n",
                     c.feasible ? "serves every task (the scenario is feasible)" : "fails: " + c.reason);
  if (unservable > 0) out << fmt::format("  warning: {} task(s) no vehicle type can serve alone\n", unservable);
  const std::vector<std::string> reasons = obvious_infeasibility(instance, travel);
  if (!reasons.empty()) out << "  infeasible on its face: no plan can serve every task\n";
  for (const std::string& r : reasons) out << "    - " << r << "\n";
}

}  // namespace

void add_check_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto distances = std::make_shared<std::string>("geodesic");
  CLI::App* cmd = app.add_subcommand("check", "load and validate a scenario, and summarise it");
  input->add_to(*cmd);
  cmd->add_option("--distances", *distances, "geodesic or euclidean")->check(CLI::IsMember({"geodesic", "euclidean"}));
  cmd->callback([&run, input, distances] {
    run = [input, distances] {
      check_outputs({{"", input->path}}, {});
      const Instance instance = input->load();
      print_report(instance, *distances == "euclidean" ? DistanceModel::euclidean : DistanceModel::geodesic, std::cout);
      return 0;
    };
  });
}

}  // namespace rescueplan::app
