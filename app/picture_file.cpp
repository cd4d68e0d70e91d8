#include "app/picture_file.h"

#include <cairo-svg.h>
#include <stdexcept>

#include "formulation/atomic_file.h"

namespace rescueplan::app {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void write_picture(const std::filesystem::path& file, double width, double height, const std::string& what,
                   const std::function<void(cairo_t*)>& draw) {
  std::string bytes;
  const std::string ext = file.extension().string();
  cairo_surface_t* surface = nullptr;
  if (ext == ".png")
    surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width), static_cast<int>(height));
  else if (ext == ".svg")
    surface = cairo_svg_surface_create_for_stream(append, &bytes, width, height);
  else
    throw std::invalid_argument(file.string() + ": " + what + " must end in .png or .svg");
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw(cr);
  cairo_destroy(cr);
  if (ext == ".png") cairo_surface_write_to_png_stream(surface, append, &bytes);
  cairo_surface_finish(surface);
  cairo_surface_destroy(surface);
  write_file_atomically(file, bytes);
}

}  // namespace rescueplan::app
