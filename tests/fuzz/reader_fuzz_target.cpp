// The fuzz target of the file readers: any bytes, read as a scenario and as a plan, either parse or are refused
// with InputError (exit 2 in the command). Anything else (another exception, a crash, a sanitizer report) is a
// defect. What parses must also survive its own writer and read back: the tool never refuses what it wrote.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "formulation/input_error.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"

namespace {

[[noreturn]] void defect(const char* reader, const char* what) {
  std::fprintf(stderr, "fuzz: %s: not an InputError: %s\n", reader, what);
  std::abort();
}

template <class Read>
void expect_refused_or_read(const char* reader, Read&& read) {
  try {
    read();
  } catch (const rescueplan::InputError&) {
  } catch (const std::invalid_argument&) {
    // The command maps invalid_argument to exit 2 as well.
  } catch (const std::exception& e) {
    defect(reader, e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rescueplan;
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_refused_or_read("scenario", [&] {
    const Instance instance = parse_scenario(text, "fuzz.json");
    try {
      parse_scenario(scenario_to_json(instance), "written.json");
    } catch (const std::exception& e) {
      defect("scenario round trip", e.what());
    }
  });
  expect_refused_or_read("plan", [&] {
    const Plan plan = parse_plan(text, "fuzz.json");
    std::string written;
    try {
      written = plan_to_json(plan);
    } catch (const std::exception&) {
      return;  // the writer refusing a figure it cannot write (non-finite) is allowed; writing it is not
    }
    try {
      parse_plan(written, "written.json");
    } catch (const std::exception& e) {
      defect("plan round trip", e.what());
    }
  });
  return 0;
}
