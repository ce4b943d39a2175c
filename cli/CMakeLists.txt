add_executable(mjnav
  main.cpp
  neo_command.cpp
  bench_command.cpp
  probe_stop_command.cpp
  bench_merge_command.cpp
  report_command.cpp
  bench_env_command.cpp
  bench_render_command.cpp
  bench_train_command.cpp
  bench_scenes_command.cpp
  catalog_command.cpp
  dataset_command.cpp
  export_command.cpp
  export_tasks_command.cpp
  file_digest.cpp
  flag_suggestion.cpp
  render_command.cpp
  scenes_generate_command.cpp
  scenes_import_avd_command.cpp
  scenes_import_command.cpp
  scenes_export_mesh_command.cpp
  scenes_info_command.cpp
  scenes_map_command.cpp
  split_command.cpp
  study_command.cpp
  torchscript_serve_command.cpp
  train_command.cpp
  validators.cpp
)
find_package(OpenSSL REQUIRED)
target_link_libraries(mjnav PRIVATE OpenSSL::Crypto mjnav::study mjnav::results mjnav::bench mjnav::agent mjnav::benchmark mjnav::renderer mjnav::dataset mjnav::scenes mjnav::core CLI11::CLI11 mujoco::mujoco)

# `cmake --install build` (./run.sh install): the executable into PREFIX/bin (/usr/local/bin).
install(TARGETS mjnav RUNTIME DESTINATION bin)
