# The speed benchmarks behind `mjnav bench-*`: each figure with a baseline measured in the same
# run (docs/PERFORMANCE.md). Torch stays in this library's .cpp files, as in agent/.
add_library(mjnav_bench
  bench_baselines.cpp
  bench_env.cpp
  bench_render.cpp
  bench_scenes.cpp
  bench_train.cpp
)
add_library(mjnav::bench ALIAS mjnav_bench)
target_link_libraries(mjnav_bench PUBLIC mjnav::agent mjnav::benchmark mjnav::renderer mjnav::dataset mjnav::scenes mjnav::core PRIVATE ${TORCH_LIBRARIES})
target_include_directories(mjnav_bench SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
target_compile_options(mjnav_bench PRIVATE ${TORCH_CXX_FLAGS_LIST})
target_precompile_headers(mjnav_bench REUSE_FROM mjnav_agent)
