#include "app/output_files.h"

#include <filesystem>

#include "formulation/input_error.h"

namespace rescueplan::app {

void require_writable_folder(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw InputError((option.empty() ? "" : option + " ") + path + ": cannot write: folder " + folder.string() +
                     " does not exist");
}

void require_picture_path(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  if (!path.ends_with(".png") && !path.ends_with(".svg")) throw InputError(option + " " + path + ": must end in .png or .svg");
  require_writable_folder(path, option);
}

}  // namespace rescueplan::app
