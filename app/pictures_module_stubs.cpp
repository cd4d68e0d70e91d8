// The executable's pictures: each loads rescueplan-pictures.so on first use (core/solver_module.h).
#include "app/picture_modules.h"
#include "core/solver_module.h"

namespace rescueplan::app {
void bar_chart(const std::filesystem::path& file, const std::string& title, const std::string& y_label,
               const std::vector<std::string>& series, const std::vector<BarGroup>& groups) {
  solver_module::table<PicturesModule>().bar_chart(file, title, y_label, series, groups);
}

void line_chart(const std::filesystem::path& file, const std::string& title, const std::string& x_label,
                const std::string& y_label, const std::vector<LineSeries>& series,
                const std::vector<LevelLine>& levels, double y_clip) {
  solver_module::table<PicturesModule>().line_chart(file, title, x_label, y_label, series, levels, y_clip);
}

void draw_plan(const Instance& instance, const Plan& plan, const std::filesystem::path& file,
               const std::vector<MapMarker>& markers) {
  solver_module::table<PicturesModule>().draw_plan(instance, plan, file, markers);
}

void draw_timeline(const Instance& instance, const Plan& plan, const std::filesystem::path& file,
                   const std::vector<TimeMarker>& instants) {
  solver_module::table<PicturesModule>().draw_timeline(instance, plan, file, instants);
}

}  // namespace rescueplan::app
