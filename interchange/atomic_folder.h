#pragma once
// A folder of files written whole or not at all, the way formulation/atomic_file.h writes one file.

#include <filesystem>
#include <string>
#include <vector>

namespace rescueplan::interchange {

struct FolderFile {
  std::string name;  // a plain name inside the folder
  std::string content;
};

// Writes every file into a fresh temporary folder beside `folder`, then renames it to `folder`. An existing
// `folder` is replaced whole (moved aside first, removed after), so a reader never sees a mix of an old
// and a new export, and a failure leaves the old folder as it was. Throws InputError when `folder` exists
// and is not a folder or its parent does not exist; std::runtime_error when writing fails.
void write_folder_atomically(const std::filesystem::path& folder, const std::vector<FolderFile>& files);

}  // namespace rescueplan::interchange
