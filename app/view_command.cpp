// `rescueplan view`: the mission page, one self-contained HTML file that plays a plan on its map
// (viewer/mission_page.h, docs/viewer.md).

#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/scenario_input.h"
#include "formulation/mission_events.h"
#include "formulation/plan_io.h"
#include "viewer/mission_page.h"
#include "viewer/plan_scenario_match.h"

namespace rescueplan::app {

void add_view_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto plan_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto events_path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("view", "write the mission page: the plan on its map, played in time, with its timeline (HTML)");
  input->add_to(*cmd);
  cmd->add_option("plan", *plan_path, "plan JSON of this scenario (docs/formats.md)")->required();
  cmd->add_option("--out", *out, "the page to write, one self-contained .html file")->required();
  cmd->add_option("--events", *events_path,
                  "events the plan was replanned under (docs/formats.md, \"Events\"): their new tasks are the plan's "
                  "too, drawn with when they became known, and the plan is checked as validate --events does");
  cmd->callback([&run, input, plan_path, out, events_path] {
    run = [input, plan_path, out, events_path] {
      check_outputs({{"", input->path}, {"", *plan_path}, {"--events", *events_path}}, {{"--out", *out}});
      const Instance instance = input->load();
      const Plan plan = read_plan(*plan_path);
      if (events_path->empty()) {
        viewer::require_plan_of_scenario(instance, plan, *plan_path);
        viewer::write_mission_page(*out, instance, plan);
      } else {
        const MissionEvents events = read_events(*events_path, instance);
        viewer::require_plan_of_scenario(with_all_tasks(instance, timeline_of(instance, events)), plan, *plan_path);
        viewer::write_mission_page(*out, instance, plan, &events);
      }
      std::cout << "mission page written to " << *out << "\n";
      return 0;
    };
  });
}

}  // namespace rescueplan::app
