# Replanning: the events file, the route clock, the fleet's state at a time, replan, the validator's event
# rules and the mission simulator.
rescueplan_add_test(replanning_tests
  replan_test.cpp
  event_rules_test.cpp
  simulate_test.cpp
  remaining_solve_test.cpp
  carried_order_test.cpp
  pickups_test.cpp
  LIBS rescueplan::replanning fmt::fmt
)

# The events file and the route clock need no planner: a binary of their own, linking the formulation alone,
# which the sanitizer pass can afford (docs/testing.md).
rescueplan_add_test(replanning_inputs_tests
  events_test.cpp
  route_clock_test.cpp
  LIBS rescueplan::formulation fmt::fmt
)
