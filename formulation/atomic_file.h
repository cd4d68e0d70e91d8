#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace rescueplan {

// The largest file any reader accepts. Scenarios, plans and benchmark files are far smaller (the largest
// public CVRPLIB file used is 18 KB); the cap keeps a wrong path (a log, an image, a disk) from being read
// into memory whole.
inline constexpr std::uintmax_t max_input_file_bytes = std::uintmax_t{256} << 20;

// Writes `content` to `path` through a temporary file in the same folder and a rename, so that a reader
// (or a crash) never sees a half-written file. Throws InputError naming the path when the path is empty,
// names something that exists and is not a regular file (a device, folder or pipe would be replaced by the
// rename), or cannot be opened (a bad output argument: commands exit 2); std::runtime_error when writing or
// renaming fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);
// The same, the content streamed by `write` into the temporary file (a plan of 1,000 tasks is 80 MB of
// text, which need not be held in memory as a string first). When `write` throws, the temporary file is
// removed and the target left as it was.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// Throws InputError naming the path unless it is an existing regular file of at most `max_bytes`.
void require_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes = max_input_file_bytes);

// Reads a whole regular file of at most `max_bytes`; throws InputError naming the path when it does not
// exist, is not a regular file (a folder, device or pipe, such as /dev/zero), is larger, or cannot be read.
std::string read_file(const std::filesystem::path& path, std::uintmax_t max_bytes = max_input_file_bytes);

}  // namespace rescueplan
