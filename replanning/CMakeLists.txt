# rescueplan::replanning: the fleet's state at a time of a mission and replanning from it (replan.h).
add_library(rescueplan_replanning STATIC
  carried_order.cpp
  event_streams.cpp
  fleet_state.cpp
  pickups.cpp
  remaining_solve.cpp
  replan.cpp
  servable.cpp
  simulate.cpp
)
add_library(rescueplan::replanning ALIAS rescueplan_replanning)
target_include_directories(rescueplan_replanning PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_replanning PUBLIC rescueplan::pipeline PRIVATE fmt::fmt)
rescueplan_warnings(rescueplan_replanning)
