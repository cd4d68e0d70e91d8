#pragma once
// One way to turn a cairo drawing into a file: PNG or SVG by the file's extension, on a white page, written
// atomically (formulation/atomic_file.h). Every picture of the command (map, timeline, charts) uses it.

#include <cairo.h>

#include <filesystem>
#include <functional>
#include <string>

namespace rescueplan::app {

// Throws std::invalid_argument, naming `what` (e.g. "--picture"), for another extension.
void write_picture(const std::filesystem::path& file, double width, double height, const std::string& what,
                   const std::function<void(cairo_t*)>& draw);

}  // namespace rescueplan::app
