# rescueplan::heuristics: allocation (Random, K-Means, GA, EGA, memetic) and sequencing (CMA-ES over random
# keys). Informed-RRT* leg paths are the paths stage: paths/.
add_library(rescueplan_heuristics STATIC
  chromosome.cpp
  cmaes.cpp
  fitness.cpp
  genetic_algorithm.cpp
  genetic_options.cpp
  kmeans.cpp
  mission_insertion.cpp
  memetic/batch_runner.cpp
  memetic/batch_runner.h
  memetic/circle_sector.h
  memetic/cost_evaluator.h
  memetic/crossover.cpp
  memetic/island.cpp
  memetic/local_search.cpp
  memetic/memetic.cpp
  memetic/memetic_options.cpp
  memetic/mission_route.cpp
  memetic/mission_score_cache.cpp
  memetic/nearest_neighbour_tour.cpp
  memetic/or_opt.cpp
  memetic/population.cpp
  memetic/relocate.cpp
  memetic/resequence_route.cpp
  memetic/search_data.cpp
  memetic/search_solution.cpp
  memetic/spatial_order.cpp
  memetic/split.cpp
  memetic/swap_star.cpp
  memetic/swap_tasks.cpp
  memetic/transfer_task.cpp
  memetic/two_opt.cpp
  memetic/two_opt_star.cpp
  kmeans_allocation.cpp
  pmx.cpp
  random_allocation.cpp
  random_keys.cpp
  relocate_task.cpp
  repair.cpp
  reverse_within_route.cpp
  route_score.cpp
  routes.cpp
  sequencing.cpp
  solve_result.cpp
  swap_between_vehicles.cpp
)
add_library(rescueplan::heuristics ALIAS rescueplan_heuristics)
find_package(Threads REQUIRED)  # the memetic's islands
target_include_directories(rescueplan_heuristics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_heuristics
  PUBLIC rescueplan::formulation Eigen3::Eigen
  PRIVATE rescueplan::exact fmt::fmt Threads::Threads)
rescueplan_warnings(rescueplan_heuristics)
