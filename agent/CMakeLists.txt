# The agents: NeoNav and the paper's learned baselines in LibTorch, one library in four folders:
# common/ (what every agent shares), neonav/, actor_critic/ (the baselines) and torchscript/.
# Torch headers stay inside this library's .cpp files (and its tests); a precompiled header keeps
# its translation units tolerable to compile.
add_library(mjnav_agent
  agent_registry.cpp
  policy_factory.cpp
  actor_critic/actor_critic_agents.cpp
  actor_critic/actor_critic_checkpoint.cpp
  actor_critic/actor_critic_updates.cpp
  common/checkpoint.cpp
  common/compute_threads.cpp
  common/data_parallel.cpp
  common/device.cpp
  common/encoder.cpp
  common/modality.cpp
  common/model_inputs.cpp
  common/optimizer_state.cpp
  common/run_folder.cpp
  common/training_log.cpp
  common/training_samples.cpp
  neonav/feature_distance.cpp
  neonav/goal_checker.cpp
  neonav/imagine.cpp
  neonav/model_config.cpp
  neonav/neonav_model.cpp
  neonav/neonav_policy.cpp
  neonav/neonav_run.cpp
  neonav/neonav_schedule.cpp
  neonav/trainer.cpp
  neonav/trainer_checkpoint.cpp
  neonav/trainer_stages.cpp
  neonav/view_features.cpp
  actor_critic/actor_critic_net.cpp
  actor_critic/actor_critic_options.cpp
  actor_critic/actor_critic_trainer.cpp
  actor_critic/baseline_config.cpp
  actor_critic/baseline_policy.cpp
  actor_critic/baseline_run.cpp
  actor_critic/gated_lstm_a3c.cpp
  actor_critic/i2a.cpp
  actor_critic/td_a3c.cpp
  actor_critic/td_semantic.cpp
  actor_critic/training_envs.cpp
  torchscript/torchscript_policy.cpp
  torchscript/torchscript_process.cpp
  torchscript/torchscript_wire.cpp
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
  set_source_files_properties(common/data_parallel.cpp PROPERTIES COMPILE_DEFINITIONS "MJNAV_HAVE_GLOO;USE_C10D_GLOO")
  target_sources(mjnav_agent PRIVATE common/rank_store_c10d.cpp)
  message(STATUS "mjnav: data-parallel training with c10d Gloo")
else()
  message(STATUS "mjnav: no c10d Gloo headers (libgloo-dev): training runs on one rank only")
endif()
