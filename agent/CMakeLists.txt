# The agents: NeoNav and the paper's learned baselines in LibTorch. Torch headers stay inside this library's .cpp files (and its
# tests); a precompiled header keeps its translation units tolerable to compile.
add_library(mjnav_agent
  actor_critic_net.cpp
  actor_critic_options.cpp
  actor_critic_trainer.cpp
  baseline_config.cpp
  baseline_policy.cpp
  baseline_run.cpp
  bench_baselines.cpp
  bench_train.cpp
  checkpoint.cpp
  compute_threads.cpp
  data_parallel.cpp
  feature_distance.cpp
  gated_lstm_a3c.cpp
  goal_checker.cpp
  i2a.cpp
  imagine.cpp
  model_config.cpp
  model_inputs.cpp
  optimizer_state.cpp
  neonav_model.cpp
  neonav_policy.cpp
  td_a3c.cpp
  td_semantic.cpp
  trainer.cpp
  training_envs.cpp
  training_log.cpp
  torchscript_policy.cpp
  torchscript_process.cpp
  torchscript_wire.cpp
  training_samples.cpp
  view_features.cpp
)
add_library(mjnav::agent ALIAS mjnav_agent)
target_link_libraries(mjnav_agent PUBLIC mjnav::benchmark mjnav::dataset mjnav::core PRIVATE ${TORCH_LIBRARIES})
target_include_directories(mjnav_agent SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
target_compile_options(mjnav_agent PRIVATE ${TORCH_CXX_FLAGS_LIST})
target_precompile_headers(mjnav_agent PRIVATE <torch/torch.h>)

# Data-parallel training needs c10d's Gloo backend: Debian's LibTorch exports it from
# libtorch_cpu, its headers need gloo's (libgloo-dev). Without them one rank still trains.
find_path(MJNAV_C10D_GLOO_HEADER torch/csrc/distributed/c10d/ProcessGroupGloo.hpp HINTS ${TORCH_INCLUDE_DIRS})
find_path(MJNAV_GLOO_HEADER gloo/algorithm.h HINTS ${TORCH_INCLUDE_DIRS})
if(MJNAV_C10D_GLOO_HEADER AND MJNAV_GLOO_HEADER)
  set_source_files_properties(data_parallel.cpp PROPERTIES COMPILE_DEFINITIONS "MJNAV_HAVE_GLOO;USE_C10D_GLOO")
  target_sources(mjnav_agent PRIVATE rank_store_c10d.cpp)
  message(STATUS "mjnav: data-parallel training with c10d Gloo")
else()
  message(STATUS "mjnav: no c10d Gloo headers (libgloo-dev): training runs on one rank only")
endif()
