#include "app/plan_picture.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>
#include <string>

#include "formulation/atomic_file.h"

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

void draw_routes(const Canvas& c, const Instance& instance, const Plan& plan) {
  cairo_t* cr = c.cr();
  cairo_set_line_width(cr, 2.0);
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const Route& r = plan.routes[k];
    if (r.path.empty()) continue;
    const VehicleType* type = instance.type_of_vehicle(r.vehicle);
    const bool ground = type && type->kind == VehicleKind::ground;
    const double dash[] = {8.0, 5.0};
    cairo_set_dash(cr, dash, ground ? 2 : 0, 0);
    colour(cr, kPalette[k % std::size(kPalette)]);
    // Points closer than a pixel to the last one drawn add nothing but break the dash pattern.
    double last_x = c.x(r.path[0].x), last_y = c.y(r.path[0].y);
    cairo_move_to(cr, last_x, last_y);
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const double x = c.x(r.path[i].x), y = c.y(r.path[i].y);
      if (std::hypot(x - last_x, y - last_y) < 1.0 && i + 1 < r.path.size()) continue;
      cairo_line_to(cr, x, y);
      last_x = x;
      last_y = y;
    }
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

void draw_stops(const Canvas& c, const Instance& instance) {
  cairo_t* cr = c.cr();
  for (const Task& t : instance.tasks()) {
    cairo_arc(cr, c.x(t.position.x), c.y(t.position.y), 4.0, 0, 2 * std::numbers::pi);
    colour(cr, {0.8, 0.0, 0.0});
    cairo_fill(cr);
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
    text(cr, x + 38, y, fmt::format("{} ({} tasks)", r.vehicle, r.tasks.size()), 12.0);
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
}

void draw(cairo_t* cr, const Instance& instance, const Plan& plan) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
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
  draw_scale_bar(c, instance.bounds());
  draw_legend(cr, instance, plan);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void draw_plan(const Instance& instance, const Plan& plan, const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  std::string bytes;
  if (ext == ".png") {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(kSize + kLegend),
                                                          static_cast<int>(kSize));
    cairo_t* cr = cairo_create(surface);
    draw(cr, instance, plan);
    cairo_destroy(cr);
    cairo_surface_write_to_png_stream(surface, append, &bytes);
    cairo_surface_destroy(surface);
  } else if (ext == ".svg") {
    cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &bytes, kSize + kLegend, kSize);
    cairo_t* cr = cairo_create(surface);
    draw(cr, instance, plan);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    cairo_surface_destroy(surface);
  } else {
    throw std::invalid_argument(file.string() + ": --picture must end in .png or .svg");
  }
  write_file_atomically(file, bytes);
}

}  // namespace rescueplan::app
