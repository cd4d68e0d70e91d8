#include "interchange/mission_items.h"

#include <cctype>

#include <fmt/format.h>

#include "interchange/path_thinning.h"
#include "interchange/plan_geometry.h"

namespace rescueplan::interchange {

std::vector<Mission> plan_missions(const Instance& instance, const Plan& plan, const Georeference& geo,
                                   const MissionOptions& options) {
  std::vector<Mission> missions;
  const LatLon home = geo.to_wgs84(instance.base());
  for (const Route& route : plan.routes) {
    if (route.path.size() < 2) continue;
    const VehicleType* type = instance.type_of_vehicle(route.vehicle);
    const VehicleKind kind = type ? type->kind : VehicleKind::air;
    const std::vector<geometry::Disc> discs = instance.blocking_discs(kind);
    const std::vector<SortiePath> sorties = sortie_paths(route, instance.base());
    for (std::size_t s = 0; s < sorties.size(); ++s) {
      Mission m;
      m.vehicle = route.vehicle;
      m.sortie = static_cast<int>(s + 1);
      m.sorties = static_cast<int>(sorties.size());
      m.kind = kind;
      m.speed_mps = type ? type->speed_mps : 0.0;
      m.home = home;
      for (const Obstacle& o : instance.obstacles())
        if (o.blocks_kind(kind)) m.fence.push_back({geo.to_wgs84(o.center), o.radius_m});
      const double altitude = kind == VehicleKind::air ? options.altitude_m : 0.0;
      if (kind == VehicleKind::air) {
        MissionItem takeoff;
        takeoff.command = mav_cmd_nav_takeoff;
        takeoff.params = {0.0, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
        takeoff.lat_deg = home.lat_deg;
        takeoff.lon_deg = home.lon_deg;
        takeoff.altitude_m = altitude;
        m.items.push_back(takeoff);
      }
      const geometry::Polyline& path = sorties[s].path;
      const std::vector<std::size_t> pinned = pinned_vertices(instance, path, sorties[s].tasks);
      const geometry::Polyline thinned = thin_path(path, discs, options.tolerance_m, pinned);
      for (std::size_t i = 1; i < thinned.size(); ++i) {
        MissionItem wp;
        const LatLon g = geo.to_wgs84(thinned[i]);
        wp.lat_deg = g.lat_deg;
        wp.lon_deg = g.lon_deg;
        wp.altitude_m = altitude;
        for (const std::string& id : sorties[s].tasks)
          if (const auto k = instance.task_index(id);
              k && geometry::distance(instance.tasks()[*k].position, thinned[i]) <= 1e-6)
            wp.params[0] = instance.tasks()[*k].service_time_s;
        m.items.push_back(wp);
      }
      MissionItem rtl;
      rtl.command = mav_cmd_nav_return_to_launch;
      rtl.frame = mav_frame_mission;
      rtl.params = {0.0, 0.0, 0.0, 0.0};
      m.items.push_back(rtl);
      missions.push_back(std::move(m));
    }
  }
  return missions;
}

std::string mission_file_name(const Mission& mission, const std::string& extension) {
  std::string name = mission.sorties > 1 ? fmt::format("{}-sortie-{}", mission.vehicle, mission.sortie) : mission.vehicle;
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  // Built by append: GCC 12 warns (-Wrestrict) on insert and operator+ here.
  std::string file(name.empty() || name.front() == '.' ? "_" : "");
  file.append(name).append(".").append(extension);
  return file;
}

}  // namespace rescueplan::interchange
