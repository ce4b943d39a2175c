#pragma once
// Training the actor-critic baselines (TD-A3C, TD-A3C-U, Gated-LSTM-A3C, I2A) as the paper's
// supplement does (DESIGN.md section 8): I2A's environment model first, then behaviour cloning
// on shortest paths, then advantage actor-critic with the shaped reward and, except for
// TD-A3C-U, the ground-truth cross-entropy kept in the loss. Synchronous: `envs` episodes are
// unrolled `unroll` steps per update (batch envs x unroll), the CPU-efficient form of A3C.
// No torch in this header.
//
// Every agent takes the views' features from one frozen encoder shared by all agents of a
// split (`encoder_run`: a NeoNav run's encoder, its stage-1 training), cached once; `joint`
// trains the encoder with the agent instead. RUN_DIR holds checkpoint.pt (the latest, with the
// optimiser state, for --resume), best.pt (the weights with the highest training success
// rate, what `bench` scores), run.json and log.csv.

#include <cstdint>
#include <string>

#include "agent/actor_critic/baseline_config.h"
#include "agent/actor_critic/training_envs.h"
#include "core/ranks.h"

namespace mjnav::agent {

/// Most updates a phase may be given.
constexpr int64_t kMaxUpdates = int64_t(1) << 40;

struct ActorCriticSchedule {
  std::string name = "paper";
  int64_t model_updates = 0;  ///< I2A: environment-model updates before anything else
  int64_t bc_updates = 50000; ///< behaviour cloning on the expert's shortest paths
  int64_t updates = 300000;   ///< actor-critic updates
  int envs = 6;               ///< episodes per update
  int unroll = 10;            ///< steps per episode per update (BPTT length)
  int model_batch = 256;      ///< I2A: transitions per environment-model update
  double lr = 1e-4;            ///< Adam's rate for the environment model and behaviour cloning
  double ac_lr = 1e-4;         ///< and for the actor-critic updates (the paper: 1e-4 for both)
  double tau = 0.99;          ///< discount
  double alpha_h = 0.01;      ///< entropy
  double alpha_v = 0.5;       ///< value loss
  double alpha_gt = 0.5;      ///< ground-truth cross-entropy (0: TD-A3C-U)
  double grad_clip = 40;      ///< global gradient norm (Zhu et al.'s)
  int64_t chunk = 1000;       ///< updates between checkpoints; environments restart there
  RewardSettings reward;

  /// "paper": the supplement's recipe for `agent` (TD-A3C-U: 1e6 updates, no supervision);
  /// "cpu": a short schedule that trains on the demo split in minutes.
  static ActorCriticSchedule For(const std::string& agent, const std::string& name);
  void Validate() const;
  Json ToJson() const;
};

struct ActorCriticOptions {
  std::string data_dir;
  std::string split_file;
  std::string out_dir;
  std::string encoder_run;      ///< a NeoNav run whose encoder gives the shared features; none and
                                ///< no --joint: a fresh frozen encoder (random features: timing only)
  bool joint = false;           ///< train the encoder with the agent (from the run's, or from scratch)
  std::string modality;         ///< with --joint and no encoder run: depth, rgb or rgbd
  BaselineConfig agent;         ///< widths from a preset; views, feature and scenes set by training
  ActorCriticSchedule schedule;
  uint64_t seed = 0;
  int threads = 2;              ///< torch's intra-op threads (part of the run's config)
  std::string device = "cpu";
  bool resume = false;
  /// A data-parallel group (docs/SCALING.md): each rank runs its own `schedule.envs`
  /// environments on its own random streams, the gradients are averaged, rank 0 writes the run
  /// (its log and best.pt from its own environments' episodes). One of one by default.
  RankInfo ranks;
  int dist_timeout_s = 300;     ///< seconds the ranks wait for each other

  /// Everything that must match for --resume (the data and options, not the paths).
  Json ToJson() const;
  void Validate() const;
};

struct ActorCriticReport {
  int64_t updates = 0;       ///< actor-critic updates done
  std::string last_phase;    ///< their phase's name: "actor-critic", TD-Semantic's "value regression (own actions)"
  double best_success = 0;   ///< highest training success rate of a chunk (best.pt)
  double last_success = 0;   ///< of the last chunk
  double last_spl = 0;
  double updates_per_second = 0;  ///< of the last phase's updates in this call (0: none ran)
};

/// Runs (or resumes) training; progress on stderr, one line per chunk on stdout.
ActorCriticReport TrainActorCritic(const ActorCriticOptions& options);

}  // namespace mjnav::agent
