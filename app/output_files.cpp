#include "app/output_files.h"

#include <filesystem>
#include <system_error>
#include <unistd.h>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"

namespace rescueplan::app {
namespace {

namespace fs = std::filesystem;

std::string named(const NamedPath& p) { return (p.option.empty() ? "" : p.option + " ") + p.path; }

[[noreturn]] void refuse(const NamedPath& p, const std::string& problem) {
  throw InputError(named(p) + ": " + problem);
}

// The path with "..", "." and symbolic links resolved as far as it exists.
fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal() : r;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  return resolved(a) == resolved(b);
}

void check_one(const NamedPath& out) {
  std::error_code ec;
  const fs::file_status status = fs::status(out.path, ec);
  const bool exists = fs::exists(status);
  if (out.kind == OutputKind::picture && !out.path.ends_with(".png") && !out.path.ends_with(".svg"))
    refuse(out, "must end in .png or .svg");
  if (out.kind == OutputKind::folder) {
    if (exists && !fs::is_directory(status)) refuse(out, "exists and is not a folder");
    if (exists && ::access(out.path.c_str(), W_OK | X_OK) != 0) refuse(out, "cannot write into this folder");
    return;  // created with its parents when missing
  }
  if (exists && fs::is_directory(status)) refuse(out, "is a folder, not a file");
  if (exists && !fs::is_regular_file(status))
    refuse(out, "exists and is not a regular file (a device, pipe or socket); refusing to replace it");
  const fs::path folder = fs::absolute(out.path).parent_path();
  if (!fs::is_directory(folder, ec)) refuse(out, "cannot write: folder " + folder.string() + " does not exist");
  // The file is replaced by a rename in its folder, so it is the folder that must be writable.
  if (::access(folder.c_str(), W_OK | X_OK) != 0) refuse(out, "cannot write: folder " + folder.string() + " is not writable");
}

}  // namespace

void check_outputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  // A missing or unreadable input is refused here too, before any output is checked or any work done.
  for (const NamedPath& in : inputs)
    if (!in.path.empty()) require_input_file(in.path);
  std::vector<const NamedPath*> given;
  for (const NamedPath& out : outputs) {
    if (out.path.empty()) continue;
    check_one(out);
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path))
        refuse(out, "is the input " + named(in) + "; refusing to overwrite an input");
    for (const NamedPath* other : given)
      if (same_file(out.path, other->path)) refuse(out, "is also the output of " + named(*other));
    given.push_back(&out);
  }
}

void refuse_empty_output_paths(CLI::App& app) {
  for (CLI::App* command : app.get_subcommands({})) {
    for (const char* name : {"--out", "--picture", "--curvature-picture"}) {
      CLI::Option* option = command->get_option_no_throw(name);
      if (option)
        option->check(CLI::Validator(
            [](std::string& value) { return value.empty() ? std::string("must not be empty") : std::string(); },
            "PATH"));
    }
    refuse_empty_output_paths(*command);
  }
}

}  // namespace rescueplan::app
