// The actor-critic schedules and options (agent/actor_critic/actor_critic_train.h).

#include <cmath>

#include "agent/actor_critic/actor_critic_train.h"
#include "agent/common/model_inputs.h"
#include "agent/agent_registry.h"
#include "agent/neonav/model_config.h"
#include "core/error.h"

namespace mjnav::agent {

ActorCriticSchedule ActorCriticSchedule::For(const std::string& agent, const std::string& name) {
  BaselineConfig::Preset(agent, "cpu");  // an unknown agent fails here
  MJNAV_CHECK(name == "paper" || name == "cpu", "--schedule: '" << name << "' (expected paper or cpu)");
  ActorCriticSchedule s;
  s.name = name;
  // "paper": the struct's defaults, the supplement's recipe (BC ~5e4 iterations, then 3e5
  // updates of 6 episodes x 10 steps, lr 1e-4).
  if (name == "cpu") {
    // Minutes on the demo split: more episodes per update and a faster rate for behaviour
    // cloning; actor-critic at the paper's rate, which keeps what cloning learnt (docs/PROTOCOL.md).
    s.bc_updates = 600;
    s.updates = 600;
    s.envs = 16;
    s.lr = 1e-3;
    s.chunk = 100;
  }
  // The agent's own (TD-A3C-U: no supervision; I2A: its environment model's updates).
  if (const auto* row = FindAgent(agent); row->schedule) row->schedule(s);
  return s;
}

void ActorCriticSchedule::Validate() const {
  MJNAV_CHECK(name == "paper" || name == "cpu", "schedule: '" << name << "' (expected paper or cpu)");
  MJNAV_CHECK(model_updates >= 0 && model_updates <= kMaxUpdates, "--model-updates: " << model_updates << " is out of range");
  MJNAV_CHECK(bc_updates >= 0 && bc_updates <= kMaxUpdates, "--bc-updates: " << bc_updates << " is out of range");
  MJNAV_CHECK(updates >= 1 && updates <= kMaxUpdates,
              "--updates: " << updates << " (actor-critic updates must be at least 1)");
  MJNAV_CHECK(envs >= 1 && envs <= 4096, "--envs: " << envs << " is not in [1, 4096]");
  MJNAV_CHECK(unroll >= 1 && unroll <= 1000, "--unroll: " << unroll << " is not in [1, 1000]");
  MJNAV_CHECK(model_batch >= 1 && model_batch <= 65536, "model batch: " << model_batch << " is not in [1, 65536]");
  MJNAV_CHECK(chunk >= 1 && chunk <= kMaxUpdates, "--chunk: " << chunk << " is not positive");
  MJNAV_CHECK(std::isfinite(lr) && lr > 0, "--lr: " << lr << " is not positive");
  MJNAV_CHECK(std::isfinite(ac_lr) && ac_lr > 0, "--ac-lr: " << ac_lr << " is not positive");
  MJNAV_CHECK(std::isfinite(tau) && tau >= 0 && tau <= 1, "tau: " << tau << " is not in [0, 1]");
  for (double w : {alpha_h, alpha_v, alpha_gt})
    MJNAV_CHECK(std::isfinite(w) && w >= 0, "loss weights must be finite and not negative: " << w);
  MJNAV_CHECK(std::isfinite(grad_clip) && grad_clip > 0, "gradient clip: " << grad_clip << " is not positive");
  MJNAV_CHECK(std::isfinite(reward.zeta) && std::isfinite(reward.success_reward) && std::isfinite(reward.collision_reward),
              "rewards must be finite");
  MJNAV_CHECK(reward.max_steps >= 1 && reward.max_steps <= 100000, "--max-steps: " << reward.max_steps << " is out of range");
  MJNAV_CHECK(reward.semantic_steps >= 0 && reward.semantic_steps <= 1000,
              "--semantic-steps: " << reward.semantic_steps << " is out of range [0, 1000]");
  MJNAV_CHECK(std::isfinite(reward.region.radius_m) && reward.region.radius_m > 0 && std::isfinite(reward.region.angle_deg) &&
                  reward.region.angle_deg >= 0 && reward.region.angle_deg <= 180,
              "the goal region needs a positive distance and an angle in [0, 180]");
}

Json ActorCriticSchedule::ToJson() const {
  return {{"name", name}, {"model_updates", model_updates}, {"bc_updates", bc_updates}, {"updates", updates},
          {"envs", envs}, {"unroll", unroll}, {"model_batch", model_batch}, {"lr", lr}, {"ac_lr", ac_lr}, {"tau", tau},
          {"alpha_h", alpha_h}, {"alpha_v", alpha_v}, {"alpha_gt", alpha_gt}, {"grad_clip", grad_clip},
          {"chunk", chunk}, {"zeta", reward.zeta}, {"success_reward", reward.success_reward},
          {"collision_reward", reward.collision_reward}, {"max_steps", reward.max_steps},
          {"success_distance", reward.region.radius_m}, {"success_angle_deg", reward.region.angle_deg},
          {"stop_in_goal_region", reward.stop_in_goal_region}, {"semantic_steps", reward.semantic_steps}};
}

Json ActorCriticOptions::ToJson() const {
  Json j = {{"data_dir", data_dir}, {"split_file", split_file}, {"encoder_run", encoder_run}, {"joint", joint},
            {"modality", modality}, {"schedule", schedule.ToJson()}, {"seed", seed}, {"threads", threads}};
  if (ranks.world > 1) j["world_size"] = ranks.world;  // written only when set: older runs resume
  return j;
}

void ActorCriticOptions::Validate() const {
  BaselineConfig a = agent;
  if (a.views == 0) a.views = 1;  // 0: the data's K, set once the data is read
  a.Validate();
  schedule.Validate();
  MJNAV_CHECK(device == "cpu" || device == "cuda", "--device: '" << device << "' (expected cpu or cuda)");
  MJNAV_CHECK(threads >= 1 && threads <= 256, "--threads: " << threads << " is not in [1, 256]");
  MJNAV_CHECK(dist_timeout_s >= 1 && dist_timeout_s <= 86400,
              "--dist-timeout: " << dist_timeout_s << " is not in [1, 86400] seconds");
  if (agent.TakesImages()) {
    MJNAV_CHECK(encoder_run.empty() && !joint,
                (joint ? "--joint" : "--encoder") << ": td-semantic learns its own convolutions on the images (no shared encoder)");
    if (!modality.empty()) ImageFeatureChannels(modality);
  } else if (!modality.empty()) {
    ChannelsOf(modality);
  }
  MJNAV_CHECK(agent.agent != "td-a3c-u" || (schedule.bc_updates == 0 && schedule.alpha_gt == 0),
              "--bc-updates: td-a3c-u trains without supervision (no behaviour cloning, no ground-truth loss)");
}

}  // namespace mjnav::agent
