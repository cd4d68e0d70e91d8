#pragma once
// Small cairo charts for the paper's figures: grouped bars with error bars, and lines. PNG or SVG by the
// file's extension, written atomically.

#include <filesystem>
#include <string>
#include <vector>

namespace rescueplan::app {

struct BarGroup {
  std::string label;           // one cluster on the x axis (e.g. "15 tasks")
  std::vector<double> values;  // one bar per series
  std::vector<double> errors;  // half-height of the error bar per series (may be empty)
};

void bar_chart(const std::filesystem::path& file, const std::string& title, const std::string& y_label,
               const std::vector<std::string>& series, const std::vector<BarGroup>& groups);

struct LineSeries {
  std::string label;
  std::vector<double> y;
  std::vector<double> x;  // empty: x = 0, 1, 2, ...
};

// A horizontal line across the chart (a limit), drawn dashed and labelled at its right end.
struct LevelLine {
  double y = 0.0;
  std::string label;
};

// The y axis runs from 0 to the largest finite value (or level); values above `y_clip` (when > 0) are
// drawn at it.
void line_chart(const std::filesystem::path& file, const std::string& title, const std::string& x_label,
                const std::string& y_label, const std::vector<LineSeries>& series,
                const std::vector<LevelLine>& levels = {}, double y_clip = 0.0);

}  // namespace rescueplan::app
