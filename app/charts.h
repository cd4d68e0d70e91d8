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
  std::vector<double> y;  // x = 0, 1, 2, ...
};

void line_chart(const std::filesystem::path& file, const std::string& title, const std::string& x_label,
                const std::string& y_label, const std::vector<LineSeries>& series);

}  // namespace rescueplan::app
