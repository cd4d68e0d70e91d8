#include "app/charts.h"

#include <algorithm>
#include <cairo-svg.h>
#include <cairo.h>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <stdexcept>

#include "app/picture_file.h"

namespace rescueplan::app {
namespace {

constexpr double kWidth = 980, kHeight = 560, kLeft = 90, kRight = 260, kTop = 50, kBottom = 70;

struct Rgb {
  double r, g, b;
};
constexpr Rgb kPalette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                            {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}};

void render(const std::filesystem::path& file, const std::function<void(cairo_t*)>& draw) {
  write_picture(file, kWidth, kHeight, "a chart", draw);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool centred = false) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, centred ? x - e.width / 2 : x, y);
  cairo_show_text(cr, s.c_str());
}

// A "nice" axis top and step for values up to `top`.
std::pair<double, double> nice_axis(double top) {
  if (!(top > 0)) return {1, 0.2};
  const double raw = top / 5;
  const double magnitude = std::pow(10, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  return {std::ceil(top / step) * step, step};
}

void axes(cairo_t* cr, const std::string& title, const std::string& y_label, double y_top, double step) {
  const double h = kHeight - kTop - kBottom;
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, kLeft, kTop - 20, title, 16);
  cairo_set_line_width(cr, 1);
  for (double v = 0; v <= y_top + 1e-9 * y_top; v += step) {
    const double y = kTop + h * (1 - v / y_top);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, kLeft, y);
    cairo_line_to(cr, kWidth - kRight, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const std::string tick = fmt::format("{:g}", v);
    cairo_set_font_size(cr, 11);
    cairo_text_extents_t e;
    cairo_text_extents(cr, tick.c_str(), &e);
    text(cr, kLeft - 6 - e.width, y + 4, tick, 11);
  }
  cairo_save(cr);
  cairo_translate(cr, 18, kTop + h / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, y_label, 12, true);
  cairo_restore(cr);
  cairo_move_to(cr, kLeft, kTop);
  cairo_line_to(cr, kLeft, kHeight - kBottom);
  cairo_line_to(cr, kWidth - kRight, kHeight - kBottom);
  cairo_stroke(cr);
}

void legend(cairo_t* cr, const std::vector<std::string>& series) {
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Rgb c = kPalette[s % std::size(kPalette)];
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, kWidth - kRight + 15, kTop + 20 * s, 14, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, kWidth - kRight + 35, kTop + 20 * s + 11, series[s], 12);
  }
}

}  // namespace

void bar_chart(const std::filesystem::path& file, const std::string& title, const std::string& y_label,
               const std::vector<std::string>& series, const std::vector<BarGroup>& groups) {
  double top = 0;
  for (const BarGroup& g : groups)
    for (std::size_t s = 0; s < g.values.size(); ++s)
      if (std::isfinite(g.values[s])) top = std::max(top, g.values[s] + (s < g.errors.size() ? g.errors[s] : 0.0));
  const auto [y_top, step] = nice_axis(top);
  render(file, [&](cairo_t* cr) {
    axes(cr, title, y_label, y_top, step);
    const double w = kWidth - kLeft - kRight, h = kHeight - kTop - kBottom;
    const double group_w = w / std::max<std::size_t>(groups.size(), 1);
    const double bar_w = 0.8 * group_w / std::max<std::size_t>(series.size(), 1);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const double x0 = kLeft + g * group_w + 0.1 * group_w;
      for (std::size_t s = 0; s < groups[g].values.size(); ++s) {
        const double v = groups[g].values[s];
        if (!std::isfinite(v)) continue;
        const Rgb c = kPalette[s % std::size(kPalette)];
        const double x = x0 + s * bar_w, y = kTop + h * (1 - v / y_top);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_rectangle(cr, x, y, bar_w * 0.9, kHeight - kBottom - y);
        cairo_fill(cr);
        if (s < groups[g].errors.size() && groups[g].errors[s] > 0) {
          const double e = h * groups[g].errors[s] / y_top, xm = x + bar_w * 0.45;
          cairo_set_source_rgb(cr, 0, 0, 0);
          cairo_move_to(cr, xm, y - e);
          cairo_line_to(cr, xm, std::min(y + e, kHeight - kBottom));
          cairo_stroke(cr);
        }
      }
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, kLeft + (g + 0.5) * group_w, kHeight - kBottom + 20, groups[g].label, 12, true);
    }
    legend(cr, series);
  });
}

void line_chart(const std::filesystem::path& file, const std::string& title, const std::string& x_label,
                const std::string& y_label, const std::vector<LineSeries>& series,
                const std::vector<LevelLine>& levels, double y_clip) {
  const auto clipped = [&](double v) { return y_clip > 0.0 ? std::min(v, y_clip) : v; };
  const auto x_of = [](const LineSeries& s, std::size_t i) { return s.x.empty() ? static_cast<double>(i) : s.x[i]; };
  double top = 0, x_max = 0;
  for (const LineSeries& s : series)
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      if (std::isfinite(clipped(s.y[i]))) top = std::max(top, clipped(s.y[i]));
      x_max = std::max(x_max, x_of(s, i));
    }
  for (const LevelLine& l : levels) top = std::max(top, l.y);
  if (!(x_max > 0)) x_max = 1;
  const auto [y_top, step] = nice_axis(top);
  render(file, [&](cairo_t* cr) {
    axes(cr, title, y_label, y_top, step);
    const double w = kWidth - kLeft - kRight, h = kHeight - kTop - kBottom;
    auto px = [&](double x) { return kLeft + w * x / x_max; };
    auto py = [&](double y) { return kTop + h * (1 - y / y_top); };
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, kLeft + w / 2, kHeight - 25, x_label, 12, true);
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double x = t * x_max;
      const std::string tick = fmt::format("{:g}", std::abs(x) >= 10 ? std::round(x) : std::round(x * 100) / 100);
      text(cr, px(x), kHeight - kBottom + 16, tick, 11, true);
    }
    const double dash[] = {6.0, 4.0};
    for (const LevelLine& l : levels) {
      cairo_set_source_rgb(cr, 0.8, 0.0, 0.0);
      cairo_set_line_width(cr, 1.5);
      cairo_set_dash(cr, dash, 2, 0);
      cairo_move_to(cr, kLeft, py(l.y));
      cairo_line_to(cr, kWidth - kRight, py(l.y));
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      // Above the line at its right end, inside the plot (the legend is to the right).
      cairo_set_font_size(cr, 11);
      cairo_text_extents_t e;
      cairo_text_extents(cr, l.label.c_str(), &e);
      text(cr, kWidth - kRight - e.width - 4, py(l.y) - 5, l.label, 11);
    }
    cairo_set_line_width(cr, 2);
    for (std::size_t s = 0; s < series.size(); ++s) {
      const Rgb c = kPalette[s % std::size(kPalette)];
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      bool started = false;
      for (std::size_t i = 0; i < series[s].y.size(); ++i) {
        const double v = clipped(series[s].y[i]);
        if (!std::isfinite(v)) continue;
        started ? cairo_line_to(cr, px(x_of(series[s], i)), py(v)) : cairo_move_to(cr, px(x_of(series[s], i)), py(v));
        started = true;
      }
      cairo_stroke(cr);
    }
    std::vector<std::string> labels;
    for (const LineSeries& s : series) labels.push_back(s.label);
    legend(cr, labels);
  });
}

}  // namespace rescueplan::app
