// rescueplan: plan medical-rescue missions for a mixed fleet of UAVs and UGVs.

#include <iostream>

#include "app/commands.h"
#include "app/output_files.h"
#include "formulation/input_error.h"

int main(int argc, char** argv) {
  using namespace rescueplan;
  CLI::App app{"rescueplan: task allocation, exact bounds and safe paths for UAV/UGV rescue missions"};
  app.require_subcommand(1);
  app::Action run;
  app::add_generate_command(app, run);
  app::add_bench_command(app, run);
  app::add_check_command(app, run);
  app::add_distances_command(app, run);
  app::add_export_command(app, run);
  app::add_import_command(app, run);
  app::add_gap_command(app, run);
  app::add_replan_command(app, run);
  app::add_simulate_command(app, run);
  app::add_smooth_command(app, run);
  app::add_solve_command(app, run);
  app::add_validate_command(app, run);
  app::add_view_command(app, run);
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
