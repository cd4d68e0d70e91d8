#include "interchange/kml_export.h"

#include <sstream>

#include <fmt/format.h>

#include "core/markup_escape.h"
#include "interchange/fleet_file.h"
#include "interchange/plan_geometry.h"

namespace rescueplan::interchange {
namespace {

// Shortest text that reads back as the same double.
std::string number(double v) { return fmt::format("{}", v); }

struct Writer {
  const Georeference& geo;
  std::ostringstream out;

  std::string coordinates(const std::vector<Point>& points) {
    std::string s;
    for (const Point& p : points) {
      const LatLon g = geo.to_wgs84(p);
      if (!s.empty()) s += ' ';
      s += fmt::format("{:.7f},{:.7f},0", round_degrees(g.lon_deg), round_degrees(g.lat_deg));
    }
    return s;
  }
  void placemark(const std::string& name, const std::string& style, const std::string& geometry,
                 const std::vector<std::pair<std::string, std::string>>& data) {
    out << "   <Placemark>\n    <name>" << escape_markup(name) << "</name>\n";
    if (!style.empty()) out << "    <styleUrl>#" << style << "</styleUrl>\n";
    out << "    <ExtendedData>\n";
    for (const auto& [key, value] : data)
      out << "     <Data name=\"" << escape_markup(key) << "\"><value>" << escape_markup(value) << "</value></Data>\n";
    out << "    </ExtendedData>\n    " << geometry << "\n   </Placemark>\n";
  }
  std::string point(Point p) { return "<Point><coordinates>" + coordinates({p}) + "</coordinates></Point>"; }
  std::string polygon(const std::vector<Point>& ring) {
    return "<Polygon><outerBoundaryIs><LinearRing><coordinates>" + coordinates(ring) +
           "</coordinates></LinearRing></outerBoundaryIs></Polygon>";
  }
  std::string line(const std::vector<Point>& path) {
    return "<LineString><tessellate>1</tessellate><coordinates>" + coordinates(path) + "</coordinates></LineString>";
  }
};

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ",") + i;
  return s;
}

}  // namespace

std::string kml_export(const Instance& instance, const Plan& plan, const Georeference& geo) {
  Writer w{geo, {}};
  auto& out = w.out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n <Document>\n"
      << "  <name>" << escape_markup(instance.name()) << "</name>\n";
  // KML colours are aabbggrr.
  out << "  <Style id=\"route-air\"><LineStyle><color>ffd08020</color><width>3</width></LineStyle></Style>\n"
      << "  <Style id=\"route-ground\"><LineStyle><color>ff2080d0</color><width>3</width></LineStyle></Style>\n"
      << "  <Style id=\"obstacle-all\"><LineStyle><color>ff0000c0</color></LineStyle>"
         "<PolyStyle><color>600000ff</color></PolyStyle></Style>\n"
      << "  <Style id=\"obstacle-ground\"><LineStyle><color>ff008cc0</color></LineStyle>"
         "<PolyStyle><color>60008cff</color></PolyStyle></Style>\n"
      << "  <Style id=\"bounds\"><LineStyle><color>ff808080</color></LineStyle>"
         "<PolyStyle><fill>0</fill></PolyStyle></Style>\n";

  out << "  <Folder>\n   <name>Scenario</name>\n";
  const geometry::Box& b = instance.bounds();
  w.placemark("bounds", "bounds", w.polygon({b.min, {b.max.x, b.min.y}, b.max, {b.min.x, b.max.y}, b.min}),
              {{"role", "bounds"},
               {"name", instance.name()},
               {"safety_distance", number(instance.safety_distance_m())},
               {"origin_lat", number(geo.origin().lat_deg)},
               {"origin_lon", number(geo.origin().lon_deg)},
               {"vehicle_types", fleet_to_json(instance.vehicle_types()).dump()}});
  w.placemark("base", "", w.point(instance.base()), {{"role", "base"}, {"id", "base"}});
  for (std::size_t k = 0; k < instance.obstacles().size(); ++k) {
    const Obstacle& o = instance.obstacles()[k];
    const LatLon c = geo.to_wgs84(o.center);
    w.placemark(fmt::format("obstacle {}", k), std::string("obstacle-") + to_string(o.blocks),
                w.polygon(circle_ring(o.center, o.radius_m)),
                {{"role", "obstacle"},
                 {"radius", number(o.radius_m)},
                 {"blocks", to_string(o.blocks)},
                 {"center", fmt::format("[{:.7f},{:.7f}]", round_degrees(c.lon_deg), round_degrees(c.lat_deg))}});
  }
  for (const Task& t : instance.tasks()) {
    std::vector<std::pair<std::string, std::string>> data{{"role", "task"},
                                                          {"id", t.id},
                                                          {"demand", number(t.demand_kg)},
                                                          {"service_time", number(t.service_time_s)},
                                                          {"priority", number(t.priority)}};
    if (t.has_deadline()) data.emplace_back("deadline", number(t.deadline_s));
    if (t.has_release()) data.emplace_back("release", number(t.release_s));
    if (const auto v = vehicle_of(plan, t.id)) data.emplace_back("vehicle", *v);
    if (const auto a = arrival_of(plan, t.id)) data.emplace_back("arrival", number(*a));
    w.placemark(t.id, "", w.point(t.position), data);
  }
  out << "  </Folder>\n";

  for (const Route& r : plan.routes) {
    if (r.path.size() < 2) continue;
    const VehicleType* type = instance.type_of_vehicle(r.vehicle);
    const std::string style = type && type->kind == VehicleKind::ground ? "route-ground" : "route-air";
    out << "  <Folder>\n   <name>" << escape_markup(r.vehicle) << "</name>\n";
    w.placemark(r.vehicle + " route", style, w.line(r.path),
                {{"role", "route"},
                 {"vehicle", r.vehicle},
                 {"tasks", joined(r.tasks)},
                 {"distance", number(r.distance_m)},
                 {"duration", number(r.duration_s)}});
    const std::vector<SortiePath> sorties = sortie_paths(r, instance.base());
    for (std::size_t k = 0; sorties.size() > 1 && k < sorties.size(); ++k)
      w.placemark(fmt::format("{} sortie {}", r.vehicle, k + 1), style, w.line(sorties[k].path),
                  {{"role", "sortie"}, {"vehicle", r.vehicle}, {"sortie", number(static_cast<double>(k + 1))},
                   {"tasks", joined(sorties[k].tasks)}});
    out << "  </Folder>\n";
  }
  out << " </Document>\n</kml>\n";
  return out.str();
}

}  // namespace rescueplan::interchange
