# The exact methods: Held-Karp, subset DP, CBC MILP and Ipopt bounds, against brute force and known optima.
rescueplan_add_test(exact_tests
  brute_force.cpp
  branch_and_price_test.cpp
  capacity_cuts_test.cpp
  column_generation_test.cpp
  held_karp_test.cpp
  lower_bounds_test.cpp
  shortest_paths_test.cpp
  milp_test.cpp
  exact_dp_test.cpp
  exact_dp_mission_test.cpp
  gap_report_test.cpp
  labelling_pricer_test.cpp
  route_enumeration_test.cpp
  release_times_test.cpp
  LIBS rescueplan::exact fmt::fmt nlohmann_json::nlohmann_json
  # The cross-checks over a hundred random scenarios and the 30/60-task bounds: tens of seconds each.
  SLOW Milp.AgreesWithDpAndBruteForceOnRandomScenarios
       BranchAndPrice.ProvesTheDpOptimumOnRandomScenarios
       ColumnGeneration.NeverExceedsTheOptimumAndDominatesTheBoundsItExtends
       ExactDpMission.MatchesBruteForceWithPrioritiesDeadlinesAndSorties
       ReleaseTimes.ExactDpMatchesBruteForceForEveryObjective
       ReleaseTimes.MilpAgreesWithTheDp
       ReleaseTimes.BranchAndPriceProvesTheDpOptimumWithDeadlinesAndReleases
       LowerBounds.NeverExceedTheOptimum
       LowerBounds.NeverExceedTheMissionOptimum
       LowerBounds.WalkRelaxationNeverExceedsTheOptimumUnderTightRanges
       LowerBounds.SetPartitioningBoundOnTwelveToFifteenTasks
       LowerBounds.PaperThirtyAndSixtyGetTheSizeFreeBounds
       LowerBounds.WalkRelaxationStaysBelowPublishedCvrpOptima
)
