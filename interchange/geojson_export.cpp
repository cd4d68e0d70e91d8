#include "interchange/geojson_export.h"

#include "formulation/json_document.h"
#include "interchange/fleet_file.h"
#include "interchange/plan_geometry.h"

namespace rescueplan::interchange {
namespace {

using ojson = nlohmann::ordered_json;

ojson position(const Georeference& geo, Point p) {
  const LatLon g = geo.to_wgs84(p);
  return ojson::array({round_degrees(g.lon_deg), round_degrees(g.lat_deg)});
}

ojson line(const Georeference& geo, const geometry::Polyline& path) {
  ojson coordinates = ojson::array();
  for (const Point& p : path) coordinates.push_back(position(geo, p));
  return {{"type", "LineString"}, {"coordinates", coordinates}};
}

ojson polygon(const Georeference& geo, const std::vector<Point>& ring) {
  ojson coordinates = ojson::array();
  for (const Point& p : ring) coordinates.push_back(position(geo, p));
  return {{"type", "Polygon"}, {"coordinates", ojson::array({coordinates})}};
}

ojson feature(ojson geometry, ojson properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

}  // namespace

std::string geojson_export(const Instance& instance, const Plan& plan, const Georeference& geo) {
  ojson features = ojson::array();
  const geometry::Box& b = instance.bounds();
  // Counterclockwise, closed: RFC 7946's exterior ring.
  const std::vector<Point> corners{b.min, {b.max.x, b.min.y}, b.max, {b.min.x, b.max.y}, b.min};
  features.push_back(feature(polygon(geo, corners),
                             {{"role", "bounds"},
                              {"name", instance.name()},
                              {"safety_distance", instance.safety_distance_m()},
                              {"origin_lat", geo.origin().lat_deg},
                              {"origin_lon", geo.origin().lon_deg},
                              {"vehicle_types", fleet_to_json(instance.vehicle_types())}}));
  features.push_back(feature({{"type", "Point"}, {"coordinates", position(geo, instance.base())}},
                             {{"role", "base"}, {"id", "base"}}));
  for (std::size_t k = 0; k < instance.obstacles().size(); ++k) {
    const Obstacle& o = instance.obstacles()[k];
    features.push_back(feature(polygon(geo, circle_ring(o.center, o.radius_m)),
                               {{"role", "obstacle"},
                                {"index", k},
                                {"radius", o.radius_m},
                                {"blocks", to_string(o.blocks)},
                                {"center", position(geo, o.center)}}));
  }
  for (const Task& t : instance.tasks()) {
    ojson props{{"role", "task"},         {"id", t.id},           {"demand", t.demand_kg},
                {"service_time", t.service_time_s}, {"priority", t.priority}};
    if (t.has_deadline()) props["deadline"] = t.deadline_s;
    if (t.has_release()) props["release"] = t.release_s;
    if (const auto v = vehicle_of(plan, t.id)) props["vehicle"] = *v;
    if (const auto a = arrival_of(plan, t.id)) props["arrival"] = *a;
    features.push_back(feature({{"type", "Point"}, {"coordinates", position(geo, t.position)}}, std::move(props)));
  }
  for (const Route& r : plan.routes) {
    if (r.path.size() < 2) continue;
    const VehicleType* type = instance.type_of_vehicle(r.vehicle);
    ojson props{{"role", "route"}, {"vehicle", r.vehicle}};
    if (type) props["kind"] = to_string(type->kind);
    props["tasks"] = r.tasks;
    props["distance"] = r.distance_m;
    props["duration"] = r.duration_s;
    props["load"] = r.load_kg;
    if (r.arrivals) props["arrivals"] = *r.arrivals;
    features.push_back(feature(line(geo, r.path), std::move(props)));
    const std::vector<SortiePath> sorties = sortie_paths(r, instance.base());
    if (sorties.size() < 2) continue;
    for (std::size_t k = 0; k < sorties.size(); ++k)
      features.push_back(feature(line(geo, sorties[k].path), {{"role", "sortie"},
                                                              {"vehicle", r.vehicle},
                                                              {"sortie", k + 1},
                                                              {"tasks", sorties[k].tasks},
                                                              {"distance", geometry::length(sorties[k].path)}}));
  }
  ojson root{{"type", "FeatureCollection"}, {"features", std::move(features)}};
  json_fields::require_finite_numbers(root, "GeoJSON export");
  return root.dump(1) + "\n";
}

}  // namespace rescueplan::interchange
