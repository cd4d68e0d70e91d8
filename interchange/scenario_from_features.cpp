#include "interchange/scenario_from_features.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "formulation/input_error.h"
#include "geometry/enclosing_circle.h"
#include "interchange/fleet_file.h"

namespace rescueplan::interchange {
namespace {

using nlohmann::json;

constexpr double earth_radius_m = 6371008.8;  // the mean radius: enough for an error estimate

// Every message: "<file>: <where>: <problem>".
[[noreturn]] void refuse(const std::string& source, const std::string& where, const std::string& problem) {
  throw InputError(source + ": " + where + ": " + problem);
}

struct Reader {
  const std::string& source;

  std::string property_path(const GeoFeature& f, const std::string& key) const {
    return f.properties_where + "." + key;
  }
  const json* property(const GeoFeature& f, const std::string& key) const {
    auto it = f.properties.find(key);
    return it == f.properties.end() || it->is_null() ? nullptr : &*it;
  }
  std::optional<double> number(const GeoFeature& f, const std::string& key) const {
    const json* v = property(f, key);
    if (!v) return std::nullopt;
    if (!v->is_number())
      refuse(source, property_path(f, key), std::string("expected a number, got ") + v->type_name() + " " +
                                                shortened(v->dump(), 60));
    const double d = v->get<double>();
    if (!std::isfinite(d)) refuse(source, property_path(f, key), "must be a finite number");
    return d;
  }
  std::optional<std::string> text(const GeoFeature& f, const std::string& key) const {
    const json* v = property(f, key);
    if (!v) return std::nullopt;
    if (!v->is_string()) refuse(source, property_path(f, key), std::string("expected a string, got ") + v->type_name());
    return v->get<std::string>();
  }
  // An id may be a string or an integer (GIS tables often number their rows).
  std::string id(const GeoFeature& f) const {
    const json* v = property(f, "id");
    if (!v) refuse(source, property_path(f, "id"), "required for a task: a unique string");
    if (v->is_number_integer()) return v->dump();
    if (v->is_number_float()) {
      const double d = v->get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 1e15) return fmt::format("{:.0f}", d);
    }
    if (!v->is_string() || v->get<std::string>().empty())
      refuse(source, property_path(f, "id"), "expected a non-empty string, got " + shortened(v->dump(), 60));
    return v->get<std::string>();
  }
  void require_shape(const GeoFeature& f, GeoShape shape, const std::string& role) const {
    if (f.shape != shape)
      refuse(source, f.where + ".geometry",
             fmt::format("a feature of role \"{}\" must be a {}, got {}", role,
                         shape == GeoShape::point ? "Point" : "Polygon", quote_input(f.geometry_type)));
  }
  // The polygon's outer ring, checked closed, without the repeated last vertex.
  std::vector<LatLon> ring(const GeoFeature& f) const {
    if (f.points.size() < 4)
      refuse(source, f.where + ".geometry",
             fmt::format("a polygon ring needs at least 4 positions (3 corners and the first again), got {}",
                         f.points.size()));
    const LatLon a = f.points.front(), b = f.points.back();
    if (a.lat_deg != b.lat_deg || a.lon_deg != b.lon_deg)
      refuse(source, f.where + ".geometry",
             "polygon not closed: the ring's last position must repeat its first (RFC 7946, 3.1.6)");
    return {f.points.begin(), f.points.end() - 1};
  }
  Blocks blocks(const GeoFeature& f) const {
    const auto s = text(f, "blocks");
    if (!s || *s == "all") return Blocks::all;
    if (*s == "ground") return Blocks::ground;
    refuse(source, property_path(f, "blocks"), "unknown value " + quote_input(*s) + " (expected \"all\" or \"ground\")");
  }
};

std::string role_of(const Reader& r, const GeoFeature& f) {
  const json* v = r.property(f, "role");
  if (!v)
    refuse(r.source, r.property_path(f, "role"),
           "missing: every feature needs a role (\"base\", \"task\", \"obstacle\" or \"bounds\")");
  if (!v->is_string()) refuse(r.source, r.property_path(f, "role"), std::string("expected a string, got ") + v->type_name());
  return v->get<std::string>();
}

// Roles that `export geojson|kml` writes for people to look at and that a scenario does not hold.
bool is_drawing_role(const std::string& role) { return role == "route" || role == "sortie"; }

std::string feature_label(const Reader& r, const GeoFeature& f) {
  for (const char* key : {"name", "id"}) {
    const json* v = r.property(f, key);
    if (v && v->is_string()) return f.where + " " + quote_input(v->get<std::string>());
  }
  return f.where;
}

}  // namespace

ImportedScenario scenario_from_features(const std::vector<GeoFeature>& features, const ImportOptions& options,
                                        const std::string& source) {
  const Reader r{source};
  std::vector<std::string> warnings;

  // First pass: the roles, and the base and bounds, which fix the origin everything else is projected from.
  std::vector<std::string> roles;
  std::optional<std::size_t> base_feature, bounds_feature;
  for (std::size_t k = 0; k < features.size(); ++k) {
    const GeoFeature& f = features[k];
    roles.push_back(role_of(r, f));
    const std::string& role = roles.back();
    if (role == "base") {
      if (base_feature) refuse(source, r.property_path(f, "role"), fmt::format("a second base (the first is {})", features[*base_feature].where));
      r.require_shape(f, GeoShape::point, role);
      base_feature = k;
    } else if (role == "bounds") {
      if (bounds_feature) refuse(source, r.property_path(f, "role"), fmt::format("a second bounds (the first is {})", features[*bounds_feature].where));
      r.require_shape(f, GeoShape::polygon, role);
      bounds_feature = k;
    } else if (role == "task") {
      r.require_shape(f, GeoShape::point, role);
    } else if (role == "obstacle") {
      if (f.shape == GeoShape::other)
        refuse(source, f.where + ".geometry",
               "an obstacle must be a Point with a radius or a Polygon, got " + quote_input(f.geometry_type));
    } else if (!is_drawing_role(role)) {
      refuse(source, r.property_path(f, "role"),
             "unknown role " + quote_input(role) + " (expected \"base\", \"task\", \"obstacle\" or \"bounds\")");
    }
  }
  if (!base_feature) refuse(source, "features", "no base: one Point needs the property \"role\": \"base\"");

  GeoOrigin origin{features[*base_feature].points[0].lat_deg, features[*base_feature].points[0].lon_deg};
  if (options.origin) {
    origin = *options.origin;
  } else if (bounds_feature) {
    const GeoFeature& b = features[*bounds_feature];
    const auto lat = r.number(b, "origin_lat"), lon = r.number(b, "origin_lon");
    if (lat.has_value() != lon.has_value())
      refuse(source, r.property_path(b, lat ? "origin_lon" : "origin_lat"), "origin_lat and origin_lon go together");
    if (lat) origin = {*lat, *lon};
  }
  Georeference geo = [&] {
    try {
      return Georeference(origin);
    } catch (const std::invalid_argument& e) {
      throw InputError(source + ": origin: " + e.what());
    }
  }();
  auto local = [&](const GeoFeature& f, LatLon p) {
    try {
      return geo.to_local(p);
    } catch (const std::invalid_argument& e) {
      refuse(source, f.where + ".geometry", e.what());
    }
  };

  Instance::Data d;
  d.origin = origin;
  d.base = local(features[*base_feature], features[*base_feature].points[0]);
  d.safety_distance_m = 0.0;
  d.name = options.default_name;
  if (bounds_feature) {
    const GeoFeature& b = features[*bounds_feature];
    if (const auto name = r.text(b, "name")) d.name = *name;
    if (const auto safety = r.number(b, "safety_distance")) d.safety_distance_m = *safety;
  }
  if (!options.name.empty()) d.name = options.name;
  if (options.safety_distance_m) d.safety_distance_m = *options.safety_distance_m;

  for (std::size_t k = 0; k < features.size(); ++k) {
    const GeoFeature& f = features[k];
    if (roles[k] == "task") {
      Task t;
      t.id = r.id(f);
      t.position = local(f, f.points[0]);
      t.demand_kg = r.number(f, "demand").value_or(0.0);
      t.service_time_s = r.number(f, "service_time").value_or(0.0);
      t.priority = r.number(f, "priority").value_or(1.0);
      t.deadline_s = r.number(f, "deadline").value_or(no_deadline);
      t.release_s = r.number(f, "release").value_or(0.0);
      d.tasks.push_back(std::move(t));
    } else if (roles[k] == "obstacle") {
      Obstacle o;
      o.blocks = r.blocks(f);
      const auto radius = r.number(f, "radius");
      if (f.shape == GeoShape::point) {
        if (!radius) refuse(source, r.property_path(f, "radius"), "required for an obstacle drawn as a Point (metres)");
        o.center = local(f, f.points[0]);
        o.radius_m = *radius;
      } else {
        std::vector<Point> ring;
        for (const LatLon& p : r.ring(f)) ring.push_back(local(f, p));
        const geometry::Disc disc = geometry::smallest_enclosing_disc(ring);
        const json* center = r.property(f, "center");
        if (radius && center) {
          // A circle that `export` drew as a 64-gon: its centre and radius travel as properties, exactly.
          if (!center->is_array() || center->size() != 2 || !(*center)[0].is_number() || !(*center)[1].is_number())
            refuse(source, r.property_path(f, "center"), "expected [longitude, latitude]");
          o.center = local(f, {(*center)[1].get<double>(), (*center)[0].get<double>()});
          o.radius_m = *radius;
        } else {
          o.center = disc.center;
          o.radius_m = disc.radius;
          const double polygon = geometry::polygon_area(ring);
          const double added = M_PI * disc.radius * disc.radius - polygon;
          warnings.push_back(fmt::format(
              "{}: {}: polygon replaced by its smallest enclosing circle (radius {:.1f} m), adding {:.0f} m^2 "
              "({:.0f} % of the polygon's {:.0f} m^2) of obstacle",
              source, feature_label(r, f), disc.radius, added, polygon > 0.0 ? 100.0 * added / polygon : 0.0, polygon));
        }
        if (!(o.radius_m > 0.0)) refuse(source, r.property_path(f, "radius"), "the obstacle has no extent (radius 0)");
      }
      if (!(o.radius_m > 0.0))
        refuse(source, r.property_path(f, "radius"), fmt::format("must be > 0 metres, got {:g}", o.radius_m));
      d.obstacles.push_back(o);
    }
  }

  if (bounds_feature) {
    const GeoFeature& b = features[*bounds_feature];
    std::vector<Point> ring;
    for (const LatLon& p : r.ring(b)) ring.push_back(local(b, p));
    d.bounds = {ring[0], ring[0]};
    for (const Point& p : ring) {
      d.bounds.min = {std::min(d.bounds.min.x, p.x), std::min(d.bounds.min.y, p.y)};
      d.bounds.max = {std::max(d.bounds.max.x, p.x), std::max(d.bounds.max.y, p.y)};
    }
  } else {
    geometry::Box box{d.base, d.base};
    auto grow = [&box](Point p, double r) {
      box.min = {std::min(box.min.x, p.x - r), std::min(box.min.y, p.y - r)};
      box.max = {std::max(box.max.x, p.x + r), std::max(box.max.y, p.y + r)};
    };
    for (const Task& t : d.tasks) grow(t.position, 0.0);
    for (const Obstacle& o : d.obstacles) grow(o.center, o.radius_m + d.safety_distance_m);
    const double margin = std::max(min_bounds_margin_m, 0.1 * std::max(box.max.x - box.min.x, box.max.y - box.min.y));
    d.bounds = {{box.min.x - margin, box.min.y - margin}, {box.max.x + margin, box.max.y + margin}};
  }

  // The projection is exact from the origin only; far from it the plane's distances drift
  // (interchange/georeference.h). Say so rather than plan on a map the projection does not hold.
  double farthest = norm(d.base);
  for (const Task& t : d.tasks) farthest = std::max(farthest, norm(t.position));
  for (const Obstacle& o : d.obstacles) farthest = std::max(farthest, norm(o.center) + o.radius_m);
  if (farthest > max_accurate_distance_m)
    warnings.push_back(fmt::format(
        "{}: features lie up to {:.0f} km from the origin ({:g}, {:g}): plane distances there may be off by up to "
        "{:.2g} %; give an --origin nearer their middle",
        source, farthest / 1000.0, origin.lat_deg, origin.lon_deg,
        100.0 * farthest * farthest / (6.0 * earth_radius_m * earth_radius_m)));

  if (options.fleet) {
    d.vehicle_types = *options.fleet;
  } else if (bounds_feature && r.property(features[*bounds_feature], "vehicle_types")) {
    const GeoFeature& b = features[*bounds_feature];
    d.vehicle_types = parse_fleet(*r.property(b, "vehicle_types"), source + ": " + r.property_path(b, "vehicle_types"));
  } else {
    d.vehicle_types = default_fleet();
  }

  try {
    return {Instance(std::move(d)), std::move(warnings)};
  } catch (const InvalidInstance& e) {
    // The Instance names its own lists ("tasks[3].position"): say which feature that is.
    std::string feature;
    if (e.field().rfind("base", 0) == 0) feature = features[*base_feature].where + ": ";
    if (e.field().rfind("bounds", 0) == 0 && bounds_feature) feature = features[*bounds_feature].where + ": ";
    for (const auto& [list, role] : {std::pair{"tasks[", "task"}, std::pair{"obstacles[", "obstacle"}}) {
      if (e.field().rfind(list, 0) != 0) continue;
      const std::size_t wanted = std::stoul(e.field().substr(std::string(list).size()));
      std::size_t seen = 0;
      for (std::size_t k = 0; k < features.size(); ++k)
        if (roles[k] == role && seen++ == wanted) feature = features[k].where + ": ";
    }
    throw InputError(source + ": " + feature + e.what());
  }
}

}  // namespace rescueplan::interchange
