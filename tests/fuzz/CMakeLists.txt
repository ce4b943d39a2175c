# libFuzzer targets (clang only, -DMJNAV_FUZZ=ON): one per reader; tests/fuzz/run_fuzzers.sh
# seeds them from the bad-input corpus and runs them (docs/RELIABILITY.md).
set(MJNAV_FUZZERS)
function(mjnav_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(MJNAV_FUZZERS ${MJNAV_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

mjnav_add_fuzzer(fuzz_scene_json mjnav::scenes)
mjnav_add_fuzzer(fuzz_navgraph_json mjnav::core)
mjnav_add_fuzzer(fuzz_split_json mjnav::benchmark)
mjnav_add_fuzzer(fuzz_tasks_json mjnav::benchmark mjnav::dataset)
mjnav_add_fuzzer(fuzz_java_properties mjnav::scenes)
mjnav_add_fuzzer(fuzz_avd_annotations mjnav::dataset)
add_custom_target(fuzzers DEPENDS ${MJNAV_FUZZERS})
