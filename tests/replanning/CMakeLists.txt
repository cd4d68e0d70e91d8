# Replanning: the events file, the route clock, the fleet's state at a time, replan, the validator's event
# rules and the mission simulator.
rescueplan_add_test(replanning_tests
  events_test.cpp
  route_clock_test.cpp
  replan_test.cpp
  event_rules_test.cpp
  simulate_test.cpp
  remaining_solve_test.cpp
  carried_order_test.cpp
  LIBS rescueplan::replanning fmt::fmt
)
