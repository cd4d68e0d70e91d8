#pragma once
// Checks on the files a command reads and writes, made in one place before any work, so that a bad output
// path never leaves one output written and the next one missing, and no output replaces an input, a
// device, a folder or another output of the same run (docs/robustness.md).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace rescueplan::app {

enum class OutputKind {
  file,     // a regular file, replaced whole
  picture,  // a regular file ending in .png or .svg
  folder,   // a folder the command creates if needed and writes files into
};

// One path of the command line and the option that gave it ("--out"; empty for a positional argument).
// An empty path means the option was not given.
struct NamedPath {
  std::string option;
  std::string path;
  OutputKind kind = OutputKind::file;
};

// Throws InputError (exit 2), naming the option and the path, when an output
// - has a folder that does not exist or cannot be written,
// - exists and is not what it should be (a device such as /dev/null, a pipe, a folder where a file goes),
// - is a picture that is not .png or .svg,
// - is the same file as an input (by inode when both exist, else by resolved path, through "..", symbolic
//   links and hard links), or the same as another output.
void check_outputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// Makes every output option of every subcommand of `app` (--out, --picture, --curvature-picture) refuse an
// empty value: `--out ""` would otherwise mean "no output" and exit 0 having written nothing.
void refuse_empty_output_paths(CLI::App& app);

}  // namespace rescueplan::app
