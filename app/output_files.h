#pragma once
// Checks on the files a command will write, made before any work so that a bad path never leaves one
// output written and the next one missing.

#include <string>

namespace rescueplan::app {

// Throws InputError (exit 2) when `path` is set and its folder does not exist.
void require_writable_folder(const std::string& path);

// Throws InputError when `path` is set and is not a .png or .svg file in an existing folder; `option`
// names the command-line option in the message.
void require_picture_path(const std::string& path, const std::string& option);

}  // namespace rescueplan::app
