#pragma once

// The solver libraries that few commands need (CBC, CLP and Ipopt for the exact methods, OMPL for RRT*,
// Ceres and Ipopt for smoothing, PROJ and libxml2 for maps, cairo for pictures) are loaded when first used,
// not when the program starts: the dynamic loader's work for their hundred shared objects (about 40 ms)
// would otherwise precede every command, a 10 ms replan included.
//
// Each such part is built from the same objects twice: a static library that the tests and benchmarks link,
// and a module, rescueplan-NAME.so beside the `rescueplan` executable. In the executable, stubs with the
// part's own function names call through the module's table of entry points (docs/architecture.md).

#include <cstddef>

namespace rescueplan::solver_module {

// What a module exports: its table of entry points and the table's size in bytes.
inline constexpr const char* kTableSymbol = "rescueplan_module_table";
using TableFunction = const void* (*)(std::size_t* size);

// Loads rescueplan-NAME.so from the folder of the running executable and returns its table, after checking
// that it is `size` bytes long (a module left from another build fails here, not in a call). `needs` names
// what it brings for the message ("CBC, CLP and Ipopt"). Throws std::runtime_error naming the file and the
// loader's reason.
const void* load_table(const char* name, std::size_t size, const char* needs);

// The table of the module whose entry points `Table` holds, loaded on the first call (thread-safe). A table
// type names its module and what it brings: `static constexpr const char* name`, `needs`.
template <class Table>
const Table& table() {
  static const Table* const loaded = static_cast<const Table*>(load_table(Table::name, sizeof(Table), Table::needs));
  return *loaded;
}

}  // namespace rescueplan::solver_module

// Defines the exported table function of a module; TABLE is an object of the module's table type.
#define RESCUEPLAN_MODULE_EXPORT_TABLE(TABLE)                                                     \
  extern "C" __attribute__((visibility("default"))) const void* rescueplan_module_table(std::size_t* size) { \
    *size = sizeof(TABLE);                                                                       \
    return &(TABLE);                                                                             \
  }
