// rescueplan: plan medical-rescue missions for a mixed fleet of UAVs and UGVs.

#include <algorithm>
#include <iostream>
#include <iterator>
#include <string_view>
#include <utility>

#include "app/commands.h"
#include "app/output_files.h"
#include "formulation/input_error.h"

int main(int argc, char** argv) {
  using namespace rescueplan;
  CLI::App app{"rescueplan: task allocation, exact bounds and safe paths for UAV/UGV rescue missions"};
  app.require_subcommand(1);
  app::Action run;
  using AddCommand = void (*)(CLI::App&, app::Action&);
  constexpr std::pair<const char*, AddCommand> commands[] = {
      {"generate", app::add_generate_command}, {"bench", app::add_bench_command},
      {"check", app::add_check_command},       {"distances", app::add_distances_command},
      {"export", app::add_export_command},     {"import", app::add_import_command},
      {"gap", app::add_gap_command},           {"replan", app::add_replan_command},
      {"simulate", app::add_simulate_command}, {"smooth", app::add_smooth_command},
      {"solve", app::add_solve_command},       {"validate", app::add_validate_command},
      {"view", app::add_view_command},
  };
  // Building every command's options costs more than a quick command itself (2 ms of a 13 ms replan):
  // a command named first is built alone; anything else (help, a mistake) sees them all.
  const std::string_view first = argc > 1 ? argv[1] : "";
  const bool named = std::any_of(std::begin(commands), std::end(commands), [&](const auto& c) { return first == c.first; });
  for (const auto& [name, add] : commands)
    if (!named || first == name) add(app, run);
  app::refuse_empty_output_paths(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // every command-line mistake is bad input
  }
  try {
    return run();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
}
