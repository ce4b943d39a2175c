# The agent: NeoNav in LibTorch. Torch headers stay inside this library's .cpp files (and its
# tests); a precompiled header keeps its translation units tolerable to compile.
add_library(mjnav_agent
  bench_train.cpp
  checkpoint.cpp
  imagine.cpp
  model_config.cpp
  model_inputs.cpp
  optimizer_state.cpp
  neonav_model.cpp
  neonav_policy.cpp
  trainer.cpp
  training_samples.cpp
  view_features.cpp
)
add_library(mjnav::agent ALIAS mjnav_agent)
target_link_libraries(mjnav_agent PUBLIC mjnav::benchmark mjnav::dataset mjnav::core PRIVATE ${TORCH_LIBRARIES})
target_include_directories(mjnav_agent SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
target_compile_options(mjnav_agent PRIVATE ${TORCH_CXX_FLAGS_LIST})
target_precompile_headers(mjnav_agent PRIVATE <torch/torch.h>)
