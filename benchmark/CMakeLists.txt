add_library(mjnav_benchmark
  basic_policies.cpp
  episode_records.cpp
  episodes.cpp
  free_space_geodesic.cpp
  habitat_episodes.cpp
  metrics.cpp
  nav_env.cpp
  optimal_moves.cpp
  scene_graph.cpp
  stop_probe.cpp
  split.cpp
  tasks_file.cpp
  task_sampler.cpp
)
add_library(mjnav::benchmark ALIAS mjnav_benchmark)
find_package(ZLIB REQUIRED)
target_link_libraries(mjnav_benchmark PUBLIC mjnav::dataset mjnav::core PRIVATE ZLIB::ZLIB)
