#pragma once
// The mission page: one self-contained HTML file (docs/viewer.md) that shows a plan on its scenario's map and
// plays it in time. Its script and style are inlined from viewer/, the scenario and plan inlined as JSON;
// it loads nothing, so it opens from a file, offline, in any browser.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "formulation/instance.h"
#include "formulation/mission_events.h"
#include "formulation/plan.h"

namespace rescueplan::viewer {

// What the page draws, as the JSON its script reads: the scenario (bounds, base, obstacles, tasks, vehicle
// types), the plan's status, method and summary, the validator's findings, and per route its vehicle, stops,
// arrivals (recomputed, formulation/evaluate.h), late tasks, sorties and the timed track
// (viewer/vehicle_track.h). Coordinates and times are rounded to a millimetre and a millisecond, far below
// a pixel, to keep large plans small. The plan must be of this scenario (viewer/plan_scenario_match.h).
// With `events` (a plan replanned under them), the plan names its tasks in with_all_tasks of the scenario
// and the events, as `validate --events` reads it: the new tasks are drawn with the time they became known,
// the new obstacles with the time they appear, and the validator's findings are validate_with_events'.
nlohmann::ordered_json mission_data(const Instance& instance, const Plan& plan, const MissionEvents* events = nullptr);

// JSON text that can stand inside <script type="application/json"> whatever its strings hold: every '<',
// '>' and '&' written as a \u escape, so that no "</script>" or "<!--" ends or bends the block, and
// JSON.parse still reads the same strings. Invalid UTF-8 is replaced, never thrown on.
std::string json_for_script(const nlohmann::ordered_json& data);

// The whole page.
std::string mission_page(const Instance& instance, const Plan& plan, const MissionEvents* events = nullptr);

// The page, written atomically (formulation/atomic_file.h).
void write_mission_page(const std::filesystem::path& file, const Instance& instance, const Plan& plan,
                        const MissionEvents* events = nullptr);

}  // namespace rescueplan::viewer
