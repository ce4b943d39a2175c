// One update of each phase of the actor-critic loop (agent/actor_critic/actor_critic_trainer.h):
// the environment model's (I2A), and the policy's: an unroll of the environments, then the
// network's loss on it (ActorCriticNet::Loss: behaviour cloning or advantage actor-critic with the
// paper's shaped reward by default).

#include <chrono>
#include <cmath>
#include <cstdio>

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"
#include "agent/actor_critic/actor_critic_trainer.h"
#include "agent/actor_critic/baseline_run.h"
#include "agent/common/checkpoint.h"
#include "agent/common/compute_threads.h"
#include "agent/common/data_parallel.h"
#include "agent/common/device.h"
#include "agent/common/encoder.h"
#include "agent/common/model_inputs.h"
#include "agent/common/optimizer_state.h"
#include "agent/common/run_folder.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/neonav_run.h"
#include "benchmark/metrics.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "dataset/dataset_folder.h"
#include "dataset/native_format.h"

namespace mjnav::agent::actor_critic {

UpdateTerms ActorCriticTrainer::ModelUpdate(torch::optim::Optimizer& optimizer, Rng& rng) {
  const int64_t n = opt_.schedule.model_batch, k = config_.views;
  std::vector<int64_t> states;
  std::vector<float> action(size_t(n * 7), 0.f), reward(static_cast<size_t>(n));
  std::vector<TrainingEnvs::Transition> batch;
  for (int64_t i = 0; i < n; ++i) batch.push_back(envs_->SampleTransition(rng));
  for (const auto& t : batch) {
    const int64_t g = offset_[size_t(t.scene)] + t.state;
    for (int64_t v = 0; v < k; ++v) states.push_back(node_views_[size_t(g * k + v)]);
  }
  for (const auto& t : batch) states.push_back(offset_[size_t(t.scene)] + t.target);
  for (const auto& t : batch) {
    const int64_t g = offset_[size_t(t.scene)] + t.next;
    for (int64_t v = 0; v < k; ++v) states.push_back(node_views_[size_t(g * k + v)]);
  }
  for (int64_t i = 0; i < n; ++i) {
    action[size_t(i * 7 + batch[size_t(i)].action)] = 1;
    reward[size_t(i)] = float(batch[size_t(i)].reward);
  }
  torch::Tensor f = Features(states, false);
  torch::Tensor loss = net_->EnvironmentModelLoss(
      f.narrow(0, 0, n * k).reshape({n, k, -1}), f.narrow(0, n * k, n),
      torch::from_blob(action.data(), {n, 7}).clone().to(device_), f.narrow(0, n * k + n, n * k).reshape({n, k, -1}),
      torch::from_blob(reward.data(), {n}).clone().to(device_));
  Step(optimizer, loss, "environment-model");
  UpdateTerms t;
  t.loss = loss.item<double>();
  return t;
}

UpdateTerms ActorCriticTrainer::PolicyUpdate(torch::optim::Optimizer& optimizer, bool cloning, Rng& rng) {
  const ActorCriticSchedule& s = opt_.schedule;
  const int e = envs_->size();
  std::vector<torch::Tensor> logp, entropy, value, ce, aux;
  Rollout rollout;
  std::vector<std::vector<double>> rewards(size_t(s.unroll), std::vector<double>(size_t(e)));
  std::vector<std::vector<char>> done(size_t(s.unroll), std::vector<char>(size_t(e)));
  double correct = 0;
  for (int t = 0; t < s.unroll; ++t) {
    std::vector<float> optimal(size_t(e * 7), 0.f);
    for (int i = 0; i < e; ++i)
      for (int a = 0; a < kNumActions; ++a) optimal[size_t(i * 7 + a)] = float((envs_->observation(i).optimal >> a) & 1);
    torch::Tensor optimal_mask = torch::from_blob(optimal.data(), {e, 7}).clone().to(device_);
    AgentOutput out = net_->Step(Inputs(opt_.joint), memory_);
    if (out.action_values.defined()) {
      std::vector<float> reference;
      for (int i = 0; i < e; ++i)
        for (float v : envs_->ActionValues(i)) reference.push_back(v);
      rollout.action_values.push_back(out.action_values);
      rollout.reference_values.push_back(torch::from_blob(reference.data(), {e, 7}).clone().to(device_));
    }
    torch::Tensor log_probs = torch::log_softmax(out.logits, 1);
    torch::Tensor probs = log_probs.exp();
    torch::Tensor p = probs.detach().to(torch::kCPU).contiguous();
    const float* pp = p.data_ptr<float>();
    std::vector<int64_t> actions(static_cast<size_t>(e));
    for (int i = 0; i < e; ++i) {
      int best = 0;
      for (int a = 1; a < kNumActions; ++a)
        if (pp[i * 7 + a] > pp[i * 7 + best]) best = a;
      correct += optimal[size_t(i * 7 + best)];
      if (cloning) {
        actions[size_t(i)] = envs_->ExpertAction(i, rng);
      } else {  // a draw from the policy
        double u = Uniform01(rng), acc = 0;
        int a = 0;
        for (; a < kNumActions - 1; ++a) {
          acc += pp[i * 7 + a];
          if (u < acc) break;
        }
        actions[size_t(i)] = a;
      }
    }
    torch::Tensor chosen = torch::tensor(actions, torch::kLong).to(device_).unsqueeze(1);
    logp.push_back(log_probs.gather(1, chosen).squeeze(1));
    entropy.push_back(-(probs * log_probs).sum(1));
    value.push_back(out.value);
    ce.push_back(MultiHotCrossEntropy(out.logits, optimal_mask));
    if (out.aux_loss.defined()) aux.push_back(out.aux_loss);
    std::vector<float> keep(size_t(e), 1.f);
    for (int i = 0; i < e; ++i) {
      StepOutcome r = envs_->Step(i, int(actions[size_t(i)]), rng);
      rewards[size_t(t)][size_t(i)] = r.reward;
      done[size_t(t)][size_t(i)] = r.done;
      return_[size_t(i)] += r.reward;
      if (r.done) {
        finished_returns_.push_back(return_[size_t(i)]);
        return_[size_t(i)] = 0;
        head_[size_t(i)] = DrawHead(envs_->observation(i).scene, rng);
        keep[size_t(i)] = 0;
      }
    }
    memory_ = out.memory * torch::from_blob(keep.data(), {e, 1}).clone().to(device_);
  }
  std::vector<double> bootstrap(size_t(e), 0.0);
  if (!cloning && net_->uses_returns()) {
    torch::NoGradGuard no_grad;
    torch::Tensor v = net_->Step(Inputs(false), memory_).value.to(torch::kCPU).to(torch::kDouble).contiguous();
    for (int i = 0; i < e; ++i) bootstrap[size_t(i)] = v.data_ptr<double>()[i];
  }
  std::vector<std::vector<double>> returns = DiscountedReturns(rewards, done, bootstrap, s.tau);
  std::vector<float> flat;
  for (const auto& row : returns)
    for (double r : row) flat.push_back(float(r));
  rollout.returns = torch::from_blob(flat.data(), {s.unroll, e}).clone().to(device_);
  rollout.value = torch::stack(value);
  rollout.log_prob = torch::stack(logp);
  rollout.entropy = torch::stack(entropy);
  rollout.ground_truth = torch::stack(ce).mean();
  rollout.aux = aux.empty() ? torch::zeros({}, rollout.returns.options()) : torch::stack(aux).mean();
  PolicyLoss loss = net_->Loss(rollout, s, cloning);
  Step(optimizer, loss.loss, loss.name);
  memory_ = memory_.detach();  // BPTT is truncated at the update
  UpdateTerms terms;
  terms.loss = loss.loss.item<double>();
  terms.policy = loss.policy;
  terms.value = loss.value;
  terms.entropy = rollout.entropy.mean().item<double>();
  terms.ce = rollout.ground_truth.item<double>();
  terms.aux = rollout.aux.item<double>();
  terms.accuracy = correct / (double(s.unroll) * e);
  return terms;
}

}  // namespace mjnav::agent::actor_critic
