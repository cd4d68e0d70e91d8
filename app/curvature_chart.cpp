#include "app/curvature_chart.h"

#include <algorithm>
#include <fmt/format.h>
#include <set>
#include <vector>

#include "app/charts.h"
#include "geometry/turning_radius.h"

namespace rescueplan::app {

void draw_curvature(const Instance& instance, const Plan& plan, const std::filesystem::path& file) {
  const auto type_of = [&](const Route& r) { return instance.type_of_vehicle(r.vehicle); };
  bool any_limit = false;
  for (const Route& r : plan.routes)
    if (const VehicleType* t = type_of(r); t && t->min_turn_radius_m > 0.0 && !r.tasks.empty()) any_limit = true;

  std::vector<LineSeries> series;
  std::set<double> radii;
  double finite_top = 0.0;
  for (const Route& r : plan.routes) {
    const VehicleType* t = type_of(r);
    if (r.path.size() < 2 || (any_limit && (!t || !(t->min_turn_radius_m > 0.0)))) continue;
    if (t && t->min_turn_radius_m > 0.0) radii.insert(t->min_turn_radius_m);
    LineSeries s;
    s.label = r.vehicle;
    // A step per segment: the measure belongs to the whole segment.
    for (const geometry::CurvatureSample& c : geometry::curvature_profile(r.path)) {
      for (double x : {c.from_m, c.to_m}) {
        s.x.push_back(x / 1000.0);
        s.y.push_back(c.curvature_per_m);
      }
      finite_top = std::max(finite_top, c.curvature_per_m);
    }
    series.push_back(std::move(s));
  }
  std::vector<LevelLine> levels;
  for (double r : radii) levels.push_back({1.0 / r, fmt::format("1 / {:g} m", r)});
  // A path that doubles back has a curvature of about 1e16 there; beyond three times the tightest limit
  // the chart would show nothing else, so such values are drawn at the clip and the title says so.
  const double clip = radii.empty() ? 0.0 : 3.0 / *radii.begin();
  std::string title = fmt::format("{}: curvature along the paths", plan.scenario);
  if (clip > 0.0 && finite_top > clip) title += fmt::format(" (clipped at {:.3g} 1/m)", clip);
  line_chart(file, title, "distance along the path (km)", "curvature (1/m)", series, levels, clip);
}

}  // namespace rescueplan::app
