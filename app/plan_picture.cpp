#include "app/plan_picture.h"

#include <cairo.h>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/picture_file.h"
#include "app/triage_colour.h"

namespace rescueplan::app {
namespace {

constexpr double kSize = 1000.0;    // drawing area, px
constexpr double kLegend = 300.0;   // legend column, px
constexpr double kMargin = 30.0;

struct Rgb {
  double r, g, b;
};

// A qualitative palette (Tableau 10), cycled.
constexpr Rgb kPalette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                            {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                            {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};

class Canvas {
 public:
  Canvas(cairo_t* cr, const geometry::Box& bounds) : cr_(cr), bounds_(bounds) {
    const double w = bounds.max.x - bounds.min.x, h = bounds.max.y - bounds.min.y;
    scale_ = (kSize - 2 * kMargin) / std::max(w, h);
  }
  double x(double wx) const { return kMargin + (wx - bounds_.min.x) * scale_; }
  double y(double wy) const { return kSize - kMargin - (wy - bounds_.min.y) * scale_; }  // y up
  double length(double metres) const { return metres * scale_; }
  cairo_t* cr() const { return cr_; }

 private:
  cairo_t* cr_;
  geometry::Box bounds_;
  double scale_ = 1.0;
};

void colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void text(cairo_t* cr, double x, double y, const std::string& s, double size = 13.0) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

void draw_obstacles(const Canvas& c, const Instance& instance) {
  cairo_t* cr = c.cr();
  for (const Obstacle& o : instance.obstacles()) {
    const bool all = o.blocks == Blocks::all;
    // The safety margin as a faint ring, the obstacle itself shaded by kind.
    cairo_arc(cr, c.x(o.center.x), c.y(o.center.y), c.length(o.radius_m + instance.safety_distance_m()), 0, 2 * std::numbers::pi);
    colour(cr, {0.5, 0.5, 0.5}, 0.15);
    cairo_fill(cr);
    cairo_arc(cr, c.x(o.center.x), c.y(o.center.y), c.length(o.radius_m), 0, 2 * std::numbers::pi);
    colour(cr, all ? Rgb{0.35, 0.35, 0.35} : Rgb{0.80, 0.65, 0.45}, 0.7);
    cairo_fill(cr);
  }
}

// The path cut where it passes the base between two sorties (exactly: the planner and the smoother put the
// base there as a vertex).
std::vector<geometry::Polyline> sortie_paths(const Route& r, geometry::Point base) {
  std::vector<geometry::Polyline> pieces{{}};
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    pieces.back().push_back(r.path[i]);
    if (i > 0 && i + 1 < r.path.size() && geometry::distance(r.path[i], base) < 1e-6) pieces.push_back({r.path[i]});
  }
  return pieces;
}

void draw_routes(const Canvas& c, const Instance& instance, const Plan& plan) {
  cairo_t* cr = c.cr();
  cairo_set_line_width(cr, 2.0);
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const Route& r = plan.routes[k];
    if (r.path.empty()) continue;
    const VehicleType* type = instance.type_of_vehicle(r.vehicle);
    const bool ground = type && type->kind == VehicleKind::ground;
    const double dash[] = {8.0, 5.0};
    const std::vector<geometry::Polyline> sorties =
        r.sorties.size() > 1 ? sortie_paths(r, instance.base()) : std::vector<geometry::Polyline>{r.path};
    for (std::size_t s = 0; s < sorties.size(); ++s) {
      const geometry::Polyline& path = sorties[s];
      if (path.empty()) continue;
      cairo_set_dash(cr, dash, ground ? 2 : 0, 0);
      // Later sorties of the same vehicle fade, so that each can be told apart.
      colour(cr, kPalette[k % std::size(kPalette)], 1.0 - 0.45 * static_cast<double>(s) / static_cast<double>(sorties.size()));
      // Points closer than a pixel to the last one drawn add nothing but break the dash pattern.
      double last_x = c.x(path[0].x), last_y = c.y(path[0].y);
      cairo_move_to(cr, last_x, last_y);
      for (std::size_t i = 1; i < path.size(); ++i) {
        const double x = c.x(path[i].x), y = c.y(path[i].y);
        if (std::hypot(x - last_x, y - last_y) < 1.0 && i + 1 < path.size()) continue;
        cairo_line_to(cr, x, y);
        last_x = x;
        last_y = y;
      }
      cairo_stroke(cr);
      if (sorties.size() > 1) {
        // The sortie's number at its farthest point from the base.
        geometry::Point far = path[0];
        for (const geometry::Point& p : path)
          if (geometry::distance(p, instance.base()) > geometry::distance(far, instance.base())) far = p;
        cairo_set_dash(cr, nullptr, 0, 0);
        text(cr, c.x(far.x) + 4, c.y(far.y) + 14, fmt::format("{}#{}", r.vehicle, s + 1), 9.0);
      }
    }
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

Rgb priority_colour(double priority) {
  const TriageColour c = triage_colour(priority);
  return {c.r, c.g, c.b};
}

bool has_priorities(const Instance& instance) {
  for (const Task& t : instance.tasks())
    if (t.priority != 1.0) return true;
  return false;
}

void draw_stops(const Canvas& c, const Instance& instance) {
  cairo_t* cr = c.cr();
  const bool triage = has_priorities(instance);
  for (const Task& t : instance.tasks()) {
    cairo_arc(cr, c.x(t.position.x), c.y(t.position.y), triage ? 5.0 : 4.0, 0, 2 * std::numbers::pi);
    colour(cr, triage ? priority_colour(t.priority) : Rgb{0.8, 0.0, 0.0});
    cairo_fill(cr);
    if (t.has_deadline()) {
      // A ring: this task has a deadline.
      cairo_set_line_width(cr, 1.5);
      cairo_arc(cr, c.x(t.position.x), c.y(t.position.y), 8.0, 0, 2 * std::numbers::pi);
      colour(cr, {0, 0, 0});
      cairo_stroke(cr);
    }
    colour(cr, {0, 0, 0});
    text(cr, c.x(t.position.x) + 6, c.y(t.position.y) - 6, t.id, 11.0);
  }
  const double bx = c.x(instance.base().x), by = c.y(instance.base().y);
  cairo_rectangle(cr, bx - 7, by - 7, 14, 14);
  colour(cr, {0, 0, 0});
  cairo_fill(cr);
  text(cr, bx + 9, by + 16, "base", 12.0);
}

void draw_scale_bar(const Canvas& c, const geometry::Box& bounds) {
  cairo_t* cr = c.cr();
  // The largest 1-2-5 length that fits a fifth of the map.
  const double target = (bounds.max.x - bounds.min.x) / 5.0;
  double step = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * step <= target) {
      step *= m;
      break;
    }
  const double x0 = kMargin + 10, y0 = kSize - kMargin - 12;
  colour(cr, {0, 0, 0});
  cairo_set_line_width(cr, 3.0);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x0 + c.length(step), y0);
  cairo_stroke(cr);
  text(cr, x0, y0 - 6, step >= 1000 ? fmt::format("{:g} km", step / 1000) : fmt::format("{:g} m", step), 12.0);
}

void draw_legend(cairo_t* cr, const Instance& instance, const Plan& plan) {
  double y = kMargin + 10;
  const double x = kSize + 10;
  colour(cr, {0, 0, 0});
  text(cr, x, y, plan.scenario, 15.0);
  y += 20;
  text(cr, x, y, fmt::format("makespan {:.1f} min", plan.summary.makespan_s / 60.0), 12.0);
  y += 16;
  text(cr, x, y, fmt::format("distance {:.2f} km", plan.summary.total_distance_m / 1000.0), 12.0);
  y += 24;
  const double dash[] = {8.0, 5.0};
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const Route& r = plan.routes[k];
    const VehicleType* type = instance.type_of_vehicle(r.vehicle);
    const bool ground = type && type->kind == VehicleKind::ground;
    cairo_set_line_width(cr, 2.5);
    cairo_set_dash(cr, dash, ground ? 2 : 0, 0);
    colour(cr, kPalette[k % std::size(kPalette)]);
    cairo_move_to(cr, x, y - 4);
    cairo_line_to(cr, x + 30, y - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    colour(cr, {0, 0, 0});
    text(cr, x + 38, y,
         r.sorties.size() > 1 ? fmt::format("{} ({} tasks, {} sorties)", r.vehicle, r.tasks.size(), r.sorties.size())
                              : fmt::format("{} ({} tasks)", r.vehicle, r.tasks.size()),
         12.0);
    y += 17;
  }
  y += 10;
  colour(cr, {0.35, 0.35, 0.35}, 0.7);
  cairo_rectangle(cr, x, y - 10, 14, 12);
  cairo_fill(cr);
  colour(cr, {0, 0, 0});
  text(cr, x + 20, y, "blocks all", 12.0);
  y += 17;
  colour(cr, {0.80, 0.65, 0.45}, 0.7);
  cairo_rectangle(cr, x, y - 10, 14, 12);
  cairo_fill(cr);
  colour(cr, {0, 0, 0});
  text(cr, x + 20, y, "blocks ground only", 12.0);
  y += 17;
  text(cr, x, y, "solid: UAV, dashed: UGV", 12.0);
  if (has_priorities(instance) || instance.has_deadlines()) {
    y += 24;
    for (const auto& [p, label] : {std::pair{9.0, "critical (priority 9+)"}, std::pair{3.0, "serious (3+)"}, std::pair{1.0, "minor"}}) {
      cairo_arc(cr, x + 7, y - 4, 5.0, 0, 2 * std::numbers::pi);
      colour(cr, priority_colour(p));
      cairo_fill(cr);
      colour(cr, {0, 0, 0});
      text(cr, x + 20, y, label, 12.0);
      y += 17;
    }
    cairo_set_line_width(cr, 1.5);
    cairo_new_path(cr);  // the ring alone, not joined to the end of the text before it
    cairo_arc(cr, x + 7, y - 4, 8.0, 0, 2 * std::numbers::pi);
    cairo_stroke(cr);
    text(cr, x + 20, y, "ring: has a deadline", 12.0);
    if (plan.summary.weighted_latency_s) {
      y += 20;
      text(cr, x, y, fmt::format("weighted latency {:.1f} min", *plan.summary.weighted_latency_s / 60.0), 12.0);
      y += 16;
      text(cr, x, y, fmt::format("late tasks {}", plan.summary.late_tasks.value_or(0)), 12.0);
    }
  }
}

void draw_markers(const Canvas& c, const std::vector<MapMarker>& markers) {
  cairo_t* cr = c.cr();
  const double dash[] = {6.0, 4.0};
  for (const MapMarker& m : markers) {
    const double x = c.x(m.at.x), y = c.y(m.at.y);
    cairo_set_line_width(cr, 2.0);
    colour(cr, {0.80, 0.0, 0.0});
    switch (m.kind) {
      case MapMarker::Kind::obstacle:
        cairo_set_dash(cr, dash, 2, 0);
        cairo_arc(cr, x, y, std::max(3.0, c.length(m.radius_m)), 0, 2 * std::numbers::pi);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        break;
      case MapMarker::Kind::new_task:  // a star: four strokes
        for (int k = 0; k < 4; ++k) {
          const double a = k * std::numbers::pi / 4;
          cairo_move_to(cr, x - 9 * std::cos(a), y - 9 * std::sin(a));
          cairo_line_to(cr, x + 9 * std::cos(a), y + 9 * std::sin(a));
        }
        cairo_stroke(cr);
        break;
      case MapMarker::Kind::vehicle_lost:  // a cross
        cairo_set_line_width(cr, 3.0);
        cairo_move_to(cr, x - 8, y - 8);
        cairo_line_to(cr, x + 8, y + 8);
        cairo_move_to(cr, x + 8, y - 8);
        cairo_line_to(cr, x - 8, y + 8);
        cairo_stroke(cr);
        break;
    }
    text(cr, x + 10, y - 10, m.label, 11.0);
  }
}

void draw(cairo_t* cr, const Instance& instance, const Plan& plan, const std::vector<MapMarker>& markers) {
  const Canvas c(cr, instance.bounds());
  cairo_rectangle(cr, c.x(instance.bounds().min.x), c.y(instance.bounds().max.y),
                  c.x(instance.bounds().max.x) - c.x(instance.bounds().min.x),
                  c.y(instance.bounds().min.y) - c.y(instance.bounds().max.y));
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  draw_obstacles(c, instance);
  draw_routes(c, instance, plan);
  draw_stops(c, instance);
  draw_markers(c, markers);
  draw_scale_bar(c, instance.bounds());
  draw_legend(cr, instance, plan);
}

}  // namespace

void draw_plan(const Instance& instance, const Plan& plan, const std::filesystem::path& file,
               const std::vector<MapMarker>& markers) {
  write_picture(file, kSize + kLegend, kSize, "--picture", [&](cairo_t* cr) { draw(cr, instance, plan, markers); });
}

}  // namespace rescueplan::app
