# One Catch2 executable per library, registered with ctest (tags: [gl], [torch], [slow]).
function(mjnav_add_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Catch2::Catch2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/ helpers
  # --warn NoTests: a name ctest cannot pass whole (CMake splits it at ';') runs nothing and fails.
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} EXTRA_ARGS --warn NoTests
                       PROPERTIES ENVIRONMENT "MJNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

mjnav_add_test_executable(core_tests
  test_main.cpp
  core/atomic_file_test.cpp
  core/canvas_test.cpp
  core/json_io_test.cpp
  core/label_layout_test.cpp
  core/reliability_test.cpp
  core/nav_graph_test.cpp
  core/rng_test.cpp
  core/shard_test.cpp
  core/shell_words_test.cpp
  core/text_sinks_test.cpp
  core/isolated_run_test.cpp
  core/rank_store_test.cpp
)
target_link_libraries(core_tests PRIVATE mjnav::core)

mjnav_add_test_executable(scenes_tests
  test_main.cpp
  scenes/catalog_test.cpp
  scenes/category_test.cpp
  scenes/generator_test.cpp
  scenes/house_layout_test.cpp
  scenes/java_properties_test.cpp
  scenes/mesh_import_test.cpp
  scenes/mesh_scene_import_test.cpp
  scenes/nav_grid_test.cpp
  scenes/realistic_style_test.cpp
  scenes/scene_spec_test.cpp
  scenes/zip_security_test.cpp
)
target_link_libraries(scenes_tests PRIVATE mjnav::scenes mjnav::core PkgConfig::LIBZIP)

# The Python package (python/): mjnav.Dataset and mjnav.Split against h5py and json.
add_test(NAME python.dataset
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/test_dataset.py $<TARGET_FILE:mjnav>
                 ${CMAKE_BINARY_DIR}/python ${CMAKE_BINARY_DIR}/python_test_out/dataset)
# mjnav.bench: Python policies give the CLI's results.json (the oracle replayed, the random walk).
add_test(NAME python.bench
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/test_bench.py $<TARGET_FILE:mjnav>
                 ${CMAKE_BINARY_DIR}/python ${CMAKE_BINARY_DIR}/python_test_out/bench)
# mjnav.VectorEnv and mjnav.Env: the Gymnasium contract, the reward by hand, the oracle replayed.
add_test(NAME python.env
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/test_env.py $<TARGET_FILE:mjnav>
                 ${CMAKE_BINARY_DIR}/python ${CMAKE_BINARY_DIR}/python_test_out/env)
# The examples in examples/python/: the random walk and the oracle through info; PPO trained on a
# small house, beating the random walk, its TorchScript export scored by `mjnav bench`.
add_test(NAME python.example_random_and_oracle
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/python/random_and_oracle.py
                 --mjnav $<TARGET_FILE:mjnav> --work ${CMAKE_BINARY_DIR}/python_test_out/random_and_oracle)
set_tests_properties(python.example_random_and_oracle PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
add_test(NAME python.example_ppo
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/python/ppo.py --mjnav $<TARGET_FILE:mjnav>
                 --work ${CMAKE_BINARY_DIR}/python_test_out/ppo --check)
set_tests_properties(python.example_ppo PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
# cmake --install (./run.sh install) into a scratch prefix: the installed package imports.
add_test(NAME python.install
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/test_install.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/python_test_out/install)

# The command line: bad flags fail with one clear line and a non-zero exit.
add_subdirectory(cli)

mjnav_add_test_executable(renderer_tests
  test_main.cpp
  renderer/render_scenes_test.cpp
  renderer/scene_dataset_test.cpp
  renderer/view_renderer_test.cpp
)
target_link_libraries(renderer_tests PRIVATE mjnav::renderer mjnav::dataset mjnav::scenes mjnav::core)

mjnav_add_test_executable(dataset_tests
  test_main.cpp
  dataset/avd_format_test.cpp
  dataset/native_format_test.cpp
  dataset/view_gather_test.cpp
)
target_include_directories(dataset_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(dataset_tests PRIVATE mjnav::dataset mjnav::core ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})

mjnav_add_test_executable(agent_tests
  test_main.cpp
  agent/agent_registry_test.cpp
  agent/actor_critic/actor_critic_loss_test.cpp
  agent/actor_critic/actor_critic_test.cpp
  agent/common/run_folder_test.cpp
  agent/neonav/goal_checker_test.cpp
  agent/neonav/neonav_model_test.cpp
  agent/neonav/trainer_test.cpp
)
target_link_libraries(agent_tests PRIVATE mjnav::study mjnav::agent mjnav::dataset mjnav::core ${TORCH_LIBRARIES})
target_include_directories(agent_tests SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
target_compile_options(agent_tests PRIVATE ${TORCH_CXX_FLAGS_LIST})
target_precompile_headers(agent_tests REUSE_FROM mjnav_agent)

mjnav_add_test_executable(benchmark_tests
  test_main.cpp
  benchmark/episodes_test.cpp
  benchmark/free_space_geodesic_test.cpp
  benchmark/nav_env_test.cpp
  benchmark/task_sampler_test.cpp
  benchmark/suites_test.cpp
  benchmark/stop_probe_test.cpp
)
target_link_libraries(benchmark_tests PRIVATE mjnav::benchmark mjnav::dataset mjnav::core)

mjnav_add_test_executable(results_tests
  test_main.cpp
  results/bench_merge_test.cpp
  results/curves_test.cpp
  results/tables_test.cpp
  results/training_curves_test.cpp
)
target_link_libraries(results_tests PRIVATE mjnav::results mjnav::benchmark mjnav::dataset mjnav::core)

mjnav_add_test_executable(study_tests
  test_main.cpp
  study/bench_scores_test.cpp
  study/study_claims_test.cpp
  study/study_test.cpp
  study/slurm_groups_test.cpp
)
target_link_libraries(study_tests PRIVATE mjnav::study mjnav::core)

# No operator[] on const JSON in the code base: undefined behaviour on a missing key in a release
# build; readers use JsonField, .at() or .find() (docs/RELIABILITY.md).
add_test(NAME lint.json_const_index
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/lint/json_const_index.py ${PROJECT_SOURCE_DIR})
