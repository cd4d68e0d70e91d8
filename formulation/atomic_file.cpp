#include "formulation/atomic_file.h"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <ostream>
#include <system_error>
#include <unistd.h>

#include "formulation/input_error.h"

namespace rescueplan {
namespace {

namespace fs = std::filesystem;

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (std::uintmax_t{1} << 20)) return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  if (path.empty()) throw InputError("output path is empty");
  const fs::path target = path.has_parent_path() ? path : fs::path(".") / path;
  std::error_code status_error;
  const fs::file_status existing = fs::status(target, status_error);
  // The rename below would put a regular file in place of a device node (as root, /dev/null) or fail on a
  // folder only after all the work: refuse anything that is there and is not a regular file.
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    throw InputError(path.string() + ": exists and is not a regular file; refusing to replace it");
  // The pid keeps two concurrent writers of the same target from sharing a temporary file.
  const fs::path temporary =
      target.parent_path() / fmt::format(".{}.tmp.{}", target.filename().string(), static_cast<long>(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string() + ": cannot open for writing (does the folder exist?)");
    try {
      write(out);
    } catch (...) {
      out.close();
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw;
    }
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error(path.string() + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error(path.string() + ": cannot replace: " + ec.message());
  }
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  write_file_atomically(path, [content](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

void require_input_file(const fs::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(path.string() + ": cannot open for reading (no such file)");
  if (fs::is_directory(status)) throw InputError(path.string() + ": is a directory, not a file");
  if (!fs::is_regular_file(status))
    throw InputError(path.string() + ": is not a regular file (a device, pipe or socket); refusing to read it");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path.string() + ": cannot read its size: " + ec.message());
  if (size > max_bytes)
    throw InputError(fmt::format("{}: is {}, larger than the {} limit for input files", path.string(), size_text(size),
                                 size_text(max_bytes)));
}

std::string read_file(const fs::path& path, std::uintmax_t max_bytes) {
  require_input_file(path, max_bytes);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path.string() + ": cannot read its size: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  // Read at most one byte past the limit, in case the file grew since its size was taken.
  std::string text(static_cast<std::size_t>(std::min(size, max_bytes) + 1), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_bytes)
    throw InputError(fmt::format("{}: larger than the {} limit for input files", path.string(), size_text(max_bytes)));
  if (in.bad()) throw InputError(path.string() + ": read failed");
  return text;
}

}  // namespace rescueplan
