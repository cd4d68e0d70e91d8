#include "app/timeline_picture.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/picture_file.h"
#include "app/triage_colour.h"
#include "formulation/evaluate.h"

namespace rescueplan::app {
namespace {

constexpr double kWidth = 1100, kLeft = 110, kRight = 40, kTop = 60, kRow = 34, kBottom = 60;

struct Rgb {
  double r, g, b;
};

Rgb priority_colour(double priority) {
  const TriageColour c = triage_colour(priority);
  return {c.r, c.g, c.b};
}

void colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool right = false) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, right ? x - e.width : x, y);
  cairo_show_text(cr, s.c_str());
}

// The time axis step (minutes) of a 1-2-5 sequence giving about eight ticks.
double tick_step_min(double span_min) {
  double step = std::pow(10.0, std::floor(std::log10(std::max(span_min, 1e-3) / 8.0)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (span_min / (m * step) <= 10.0) return m * step;
  return 10.0 * step;
}

struct Row {
  const Route* route;
  RouteMetrics metrics;
};

void draw(cairo_t* cr, const Instance& instance, const Plan& plan, const std::vector<Row>& rows, double height,
          const std::vector<TimeMarker>& instants) {
  double end_s = 1.0;
  for (const Row& row : rows) {
    end_s = std::max(end_s, row.metrics.duration_s);
    for (const std::string& id : row.route->tasks)
      if (const auto k = instance.task_index(id); k && instance.tasks()[*k].has_deadline())
        end_s = std::max(end_s, instance.tasks()[*k].deadline_s);
  }
  end_s *= 1.03;
  const double plot_w = kWidth - kLeft - kRight;
  const auto x = [&](double t) { return kLeft + t / end_s * plot_w; };

  colour(cr, {0, 0, 0});
  text(cr, kLeft, 28, fmt::format("{}: timeline ({} late task(s))", plan.scenario, plan.summary.late_tasks.value_or(0)), 15.0);
  // Time axis.
  const double axis_y = kTop + kRow * static_cast<double>(rows.size()) + 10;
  cairo_set_line_width(cr, 1.0);
  const double step = tick_step_min(end_s / 60.0);
  for (double m = 0.0; m * 60.0 <= end_s; m += step) {
    colour(cr, {0.85, 0.85, 0.85});
    cairo_move_to(cr, x(m * 60.0), kTop - 5);
    cairo_line_to(cr, x(m * 60.0), axis_y);
    cairo_stroke(cr);
    colour(cr, {0, 0, 0});
    text(cr, x(m * 60.0) - 8, axis_y + 16, fmt::format("{:g}", m), 11.0);
  }
  text(cr, kLeft + plot_w / 2 - 40, axis_y + 36, "time (min)", 12.0);

  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    const double y = kTop + kRow * static_cast<double>(r);
    colour(cr, {0, 0, 0});
    text(cr, kLeft - 8, y + kRow * 0.6, row.route->vehicle, 12.0, true);
    const RouteMetrics& m = row.metrics;
    // Sorties as bars.
    for (std::size_t s = 0; s < m.sortie_start_s.size() && s < m.sortie_end_s.size(); ++s) {
      cairo_rectangle(cr, x(m.sortie_start_s[s]), y + 6, x(m.sortie_end_s[s]) - x(m.sortie_start_s[s]), kRow - 12);
      colour(cr, {0.55, 0.70, 0.90}, 0.8);
      cairo_fill_preserve(cr);
      colour(cr, {0.20, 0.35, 0.60});
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
    }
    // Arrivals as ticks; releases as grey marks below them; deadlines as red marks, joined to a late arrival.
    for (std::size_t i = 0; i < row.route->tasks.size() && i < m.arrivals_s.size(); ++i) {
      const Task& task = instance.tasks()[*instance.task_index(row.route->tasks[i])];
      const double a = m.arrivals_s[i];
      cairo_set_line_width(cr, 3.0);
      colour(cr, priority_colour(task.priority));
      cairo_move_to(cr, x(a), y + 2);
      cairo_line_to(cr, x(a), y + kRow - 2);
      cairo_stroke(cr);
      if (task.has_release()) {
        colour(cr, {0.45, 0.45, 0.45});
        const double r = x(task.release_s);
        cairo_move_to(cr, r - 4, y + kRow - 2);
        cairo_line_to(cr, r + 4, y + kRow - 2);
        cairo_line_to(cr, r, y + kRow - 9);
        cairo_close_path(cr);
        cairo_fill(cr);
      }
      if (!task.has_deadline()) continue;
      colour(cr, {0.85, 0.0, 0.0});
      cairo_set_line_width(cr, 2.0);
      const double d = x(task.deadline_s);
      cairo_move_to(cr, d - 5, y + 2);
      cairo_line_to(cr, d + 5, y + 2);
      cairo_line_to(cr, d, y + 10);
      cairo_close_path(cr);
      cairo_fill(cr);
      if (a > task.deadline_s * (1 + 1e-9)) {
        cairo_move_to(cr, d, y + 4);
        cairo_line_to(cr, x(a), y + 4);
        cairo_stroke(cr);
      }
    }
  }
  // The marked instants: a dashed line over every row, labelled above them (staggered when close).
  const double dash[] = {5.0, 3.0};
  double last_label_x = -1e9;
  int stagger = 0;
  for (const TimeMarker& m : instants) {
    const double tx = x(std::min(m.time_s, end_s));
    colour(cr, {0.45, 0.0, 0.55});
    cairo_set_line_width(cr, 1.5);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, tx, kTop - 4);
    cairo_line_to(cr, tx, axis_y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    stagger = tx - last_label_x < 120 ? (stagger + 1) % 3 : 0;
    text(cr, tx + 3, kTop - 6 - 10.0 * stagger, m.label, 10.0);
    last_label_x = tx;
  }
  // Legend.
  const double ly = height - 14;
  double lx = kLeft;
  for (const auto& [p, label] : {std::pair{9.0, "critical"}, std::pair{3.0, "serious"}, std::pair{1.0, "minor"}}) {
    colour(cr, priority_colour(p));
    cairo_set_line_width(cr, 3.0);
    cairo_move_to(cr, lx, ly - 10);
    cairo_line_to(cr, lx, ly + 2);
    cairo_stroke(cr);
    colour(cr, {0, 0, 0});
    text(cr, lx + 6, ly, fmt::format("arrival, {}", label), 11.0);
    lx += 130;
  }
  colour(cr, {0.85, 0.0, 0.0});
  cairo_move_to(cr, lx - 5, ly - 10);
  cairo_line_to(cr, lx + 5, ly - 10);
  cairo_line_to(cr, lx, ly - 2);
  cairo_close_path(cr);
  cairo_fill(cr);
  colour(cr, {0, 0, 0});
  text(cr, lx + 10, ly, "deadline (red line: late)", 11.0);
  lx += 190;
  cairo_rectangle(cr, lx, ly - 10, 22, 11);
  colour(cr, {0.55, 0.70, 0.90}, 0.8);
  cairo_fill(cr);
  colour(cr, {0, 0, 0});
  text(cr, lx + 28, ly, "sortie (gap: turnaround at the base)", 11.0);
  if (instance.has_release_times()) {
    lx += 240;
    colour(cr, {0.45, 0.45, 0.45});
    cairo_move_to(cr, lx - 4, ly + 2);
    cairo_line_to(cr, lx + 4, ly + 2);
    cairo_line_to(cr, lx, ly - 5);
    cairo_close_path(cr);
    cairo_fill(cr);
    colour(cr, {0, 0, 0});
    text(cr, lx + 10, ly, "release (known from)", 11.0);
  }
}

}  // namespace

void draw_timeline(const Instance& instance, const Plan& plan, const std::filesystem::path& file,
                   const std::vector<TimeMarker>& instants) {
  std::vector<Row> rows;
  for (const Route& r : plan.routes) {
    try {
      rows.push_back({&r, evaluate_route(instance, r)});
    } catch (const std::invalid_argument&) {
      // An unknown vehicle or task: nothing to time; the validator names it.
    }
  }
  const double height = kTop + kRow * static_cast<double>(std::max<std::size_t>(rows.size(), 1)) + kBottom + 20;
  write_picture(file, kWidth, height, "--timeline-picture", [&](cairo_t* cr) { draw(cr, instance, plan, rows, height, instants); });
}

}  // namespace rescueplan::app
