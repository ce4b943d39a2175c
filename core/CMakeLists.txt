add_library(mjnav_core
  atomic_file.cpp
  interrupt.cpp
  canvas.cpp
  environment.cpp
  error.cpp
  fd_io.cpp
  isolated_run.cpp
  json_io.cpp
  label_layout.cpp
  machine.cpp
  nav_graph.cpp
  path_name.cpp
  png_chunks.cpp
  progress.cpp
  rank_store.cpp
  rank_store_client.cpp
  ranks.cpp
  shard.cpp
  shell_words.cpp
  text_sinks.cpp
)
add_library(mjnav::core ALIAS mjnav_core)
target_include_directories(mjnav_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mjnav_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ${STB_LIBRARY} Threads::Threads)
target_compile_definitions(mjnav_core PUBLIC MJNAV_VERSION="${PROJECT_VERSION}")
