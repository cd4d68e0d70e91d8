#pragma once
// Checks on the files a command will write, made before any work so that a bad path never leaves one
// output written and the next one missing.

#include <string>

namespace rescueplan::app {

// Throws InputError (exit 2) when `path` is set and its folder does not exist; `option`, when given, names
// the command-line option in the message.
void require_writable_folder(const std::string& path, const std::string& option = "");

// Also refuses a picture that is not a .png or .svg file.
void require_picture_path(const std::string& path, const std::string& option);

}  // namespace rescueplan::app
