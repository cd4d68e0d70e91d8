#pragma once

#include <filesystem>
#include <string_view>

namespace rescueplan {

// Writes `content` to `path` through a temporary file in the same folder and a rename, so that a reader
// (or a crash) never sees a half-written file. Throws InputError naming the path when it cannot be opened
// (a bad output argument: commands exit 2), std::runtime_error when writing or renaming fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace rescueplan
