#include "interchange/atomic_folder.h"

#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "formulation/input_error.h"

namespace rescueplan::interchange {
namespace fs = std::filesystem;

namespace {

// A sibling name that does not exist yet. The suffix need not be reproducible: the folder is renamed away.
fs::path fresh_sibling(const fs::path& folder, const char* what) {
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    fs::path candidate = folder;
    candidate += fmt::format(".{}-{:08x}", what, device());
    std::error_code ec;
    if (!fs::exists(candidate, ec) && !ec) return candidate;
  }
  throw std::runtime_error("cannot find a free temporary name beside " + folder.string());
}

}  // namespace

void write_folder_atomically(const fs::path& folder, const std::vector<FolderFile>& files) {
  if (folder.empty()) throw InputError("output folder: the path is empty");
  std::error_code ec;
  const fs::path absolute = fs::absolute(folder);
  const fs::path parent = absolute.parent_path();
  if (!fs::is_directory(parent, ec)) throw InputError(folder.string() + ": the folder " + parent.string() + " does not exist");
  const bool replacing = fs::exists(absolute, ec);
  if (replacing && !fs::is_directory(absolute, ec))
    throw InputError(folder.string() + ": exists and is not a folder (refusing to replace it)");

  const fs::path temp = fresh_sibling(absolute, "tmp");
  fs::create_directory(temp);
  try {
    for (const FolderFile& f : files) {
      if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == "." || f.name == "..")
        throw std::logic_error("write_folder_atomically: bad file name " + quote_input(f.name));
      std::ofstream out(temp / f.name, std::ios::binary);
      out << f.content;
      out.close();
      if (!out) throw std::runtime_error("cannot write " + (temp / f.name).string());
    }
    if (replacing) {
      const fs::path old = fresh_sibling(absolute, "old");
      fs::rename(absolute, old);
      try {
        fs::rename(temp, absolute);
      } catch (...) {
        fs::rename(old, absolute);
        throw;
      }
      fs::remove_all(old, ec);
    } else {
      fs::rename(temp, absolute);
    }
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
}

}  // namespace rescueplan::interchange
