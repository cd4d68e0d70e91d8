#include "core/solver_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>

namespace rescueplan::solver_module {
namespace {

std::filesystem::path executable_folder() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot locate the running executable (/proc/self/exe): " + error.message());
  return self.parent_path();
}

}  // namespace

const void* load_table(const char* name, std::size_t size, const char* needs) {
  // dlopen and dlerror are not reentrant with respect to the error message; one load at a time.
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  const std::filesystem::path file = executable_folder() / (std::string("rescueplan-") + name + ".so");
  const std::string what = std::string("the ") + name + " module (" + needs + ")";
  // RTLD_NOW: a missing symbol fails here, with the module's name, not halfway through a solve.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = dlerror();
    throw std::runtime_error("cannot load " + what + " from " + file.string() + ": " +
                             (reason != nullptr ? reason : "unknown reason") +
                             " (the build writes it beside the executable: copy it with the executable, or rebuild)");
  }
  // Kept loaded to the end: its functions and objects may be in use anywhere.
  const auto function = reinterpret_cast<TableFunction>(dlsym(handle, kTableSymbol));
  if (function == nullptr) throw std::runtime_error(file.string() + " is not a rescueplan module (no entry table)");
  std::size_t found = 0;
  const void* table = function(&found);
  if (found != size) {
    throw std::runtime_error(file.string() + " was built from another version of rescueplan (entry table of " +
                             std::to_string(found) + " bytes, expected " + std::to_string(size) +
                             "); rebuild the project");
  }
  return table;
}

}  // namespace rescueplan::solver_module
