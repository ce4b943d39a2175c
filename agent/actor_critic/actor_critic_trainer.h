#pragma once
// The actor-critic loop every baseline shares (agent/actor_critic/actor_critic_train.h),
// internal to agent/actor_critic/: its state, in actor_critic_trainer.cpp (the data, the phases
// and the run), actor_critic_updates.cpp (one update of each phase: its loss) and
// actor_critic_checkpoint.cpp (saving and resuming).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"
#include "agent/actor_critic/baseline_run.h"
#include "agent/agent_registry.h"
#include "agent/common/checkpoint.h"
#include "agent/common/compute_threads.h"
#include "agent/common/data_parallel.h"
#include "agent/common/device.h"
#include "agent/common/model_inputs.h"
#include "agent/common/optimizer_state.h"
#include "agent/common/run_folder.h"
#include "agent/common/training_samples.h"
#include "agent/common/encoder.h"
#include "agent/neonav/neonav_run.h"
#include "benchmark/split.h"

namespace mjnav::agent::actor_critic {

namespace fs = std::filesystem;

inline constexpr const char* kCheckpoint = RunFolder::kCheckpoint;
inline constexpr const char* kLogHeader =
    "phase,update,loss,policy,value,entropy,ce,aux,accuracy,episodes,success_rate,spl,return\n";

enum Phase : int { kModelPhase = 0, kCloningPhase = 1, kActorCriticPhase = 2 };
inline const char* OptimizerOf(int phase) { return phase == kModelPhase ? "model" : "policy"; }
/// The phase's name in progress and logs; a net may rename the policy phases
/// (ActorCriticNet::PolicyPhaseName: TD-Semantic regresses action values in both, the
/// actor-critic phase's place still giving training SR and best.pt).
inline const char* PhaseName(int phase, const ActorCriticNet* net) {
  if (phase != kModelPhase && net)
    if (const char* name = net->PolicyPhaseName(phase == kCloningPhase)) return name;
  return phase == kModelPhase ? "environment model" : phase == kCloningPhase ? "behaviour cloning" : "actor-critic";
}

struct Progress {
  int phase = kModelPhase;
  int64_t update = 0;  ///< updates finished in the phase
  double best_success = -1;
  double last_success = 0, last_spl = 0;
  std::string optimizer_of;  ///< whose optimiser state the checkpoint holds (OptimizerOf)
};

/// Loss terms and counts of one update (or their sums over a log window).
struct UpdateTerms {
  double loss = 0, policy = 0, value = 0, entropy = 0, ce = 0, aux = 0, accuracy = 0;
  void Add(const UpdateTerms& o) {
    loss += o.loss, policy += o.policy, value += o.value, entropy += o.entropy, ce += o.ce, aux += o.aux;
    accuracy += o.accuracy;
  }
};

class ActorCriticTrainer {
 public:
  ActorCriticTrainer(const ActorCriticOptions& o, benchmark::Split split)
      : opt_(o), images_are_features_(o.agent.TakesImages()),
        label_goals_(AgentNamed(o.agent.agent).goal == GoalKind::kLabel), split_(std::move(split)), device_(DeviceNamed(o.device)),
        folder_(o.out_dir, kLogHeader) {
    SetComputeThreads(o.threads);
    CheckDeviceAvailable(o.device);
  }

  ActorCriticReport Run();

 private:
  const char* PhaseName(int phase) const { return actor_critic::PhaseName(phase, net_.get()); }
  void LoadEncoder();
  void LoadData();
  /// The weights and progress of checkpoint.pt (false when there is none), for --resume.
  bool LoadCheckpoint(Progress& p);
  /// Its optimiser state into `optimizer`, when it is the state of the phase `p` goes on with.
  void LoadOptimizer(torch::optim::Optimizer& optimizer, const Progress& p);
  /// `optimizer` is the one of `optimizer_phase` (it may have ended: p.phase is the next).
  void SaveCheckpoint(const fs::path& file, const torch::optim::Optimizer* optimizer, const Progress& p,
                      int optimizer_phase);
  std::vector<torch::Tensor> PhaseParameters(int phase);
  void RunPhase(int phase, int64_t total, Progress& p, torch::optim::Optimizer& optimizer, bool resumed);
  /// Rank 0: creates the run folder, or trims what an interrupted run logged past its checkpoint.
  void StartRunFolder(bool resumed, const Progress& p);

  /// Features [N, F] of global state indices: the cache, or the encoder with --joint.
  torch::Tensor Features(const std::vector<int64_t>& states, bool grad);
  /// The step input of every environment as it stands.
  AgentStep Inputs(bool grad);
  int DrawHead(int scene, Rng& rng) const;
  UpdateTerms ModelUpdate(torch::optim::Optimizer& optimizer, Rng& rng);
  UpdateTerms PolicyUpdate(torch::optim::Optimizer& optimizer, bool cloning, Rng& rng);
  /// One optimiser step on `loss`, its parameters' gradient norm clipped (one group: the
  /// phase's parameters); a loss that is not finite stops training.
  void Step(torch::optim::Optimizer& optimizer, torch::Tensor loss, const char* what);

  ActorCriticOptions opt_;
  /// From the agent's registry row (TD-Semantic both): its own convolutions on the images, no
  /// shared encoder; a category label as the goal (a one-hot target).
  bool images_are_features_, label_goals_;
  benchmark::Split split_;
  torch::Device device_;
  RunFolder folder_;
  BaselineConfig config_;
  ModelConfig encoder_config_;
  std::string modality_;
  Encoder encoder_{nullptr};
  std::shared_ptr<ActorCriticNet> net_;
  std::vector<dataset::Dataset> scenes_;  // training scenes, metadata only once encoded
  std::vector<int64_t> offset_;           // per scene: first global state
  std::vector<int64_t> node_views_;       // per global state: its K view states, global
  torch::Tensor images_, features_;
  std::unique_ptr<TrainingEnvs> envs_;
  torch::Tensor memory_;                  // [E, M]
  std::vector<int> head_;                 // per environment: the head of its episode
  std::vector<double> return_;            // per environment: the episode's return so far
  std::vector<double> finished_returns_;
  Progress progress_;
  int64_t log_every_ = 1;
  double phase_seconds_ = 0;  // the running phase's time and updates in this call
  int64_t phase_updates_ = 0;
  std::unique_ptr<DataParallel> dp_;
  bool leader() const { return !dp_ || dp_->leader(); }
};

}  // namespace mjnav::agent::actor_critic
