#pragma once

#include <filesystem>
#include <string_view>

namespace rescueplan {

// Writes `content` to `path` through a temporary file in the same folder and a rename, so that a reader
// (or a crash) never sees a half-written file. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace rescueplan
