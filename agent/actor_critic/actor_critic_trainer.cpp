// The actor-critic loop every baseline shares (agent/actor_critic/actor_critic_train.h): environment-model
// updates (I2A), behaviour cloning and advantage actor-critic over batched training
// environments, checkpoints at every chunk, the CSV log and resuming.
//
// Resuming equals a straight run because each chunk is a function of (seed, phase, chunk) and
// the weights and optimiser state at its start: the environments restart at every chunk with
// a generator of that chunk (an episode under way is dropped there), recurrent memory starts
// empty, and the action draws come from that generator.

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

namespace mjnav::agent {

namespace actor_critic {

void ActorCriticTrainer::LoadEncoder() {
  if (images_are_features_) {  // its own convolutions, no shared encoder
    modality_ = opt_.modality = opt_.modality.empty() ? "semantic" : opt_.modality;
    return;
  }
  if (!opt_.encoder_run.empty()) {
    LoadedRun run = LoadRun(opt_.encoder_run, device_);
    encoder_config_ = run.config;
    modality_ = run.modality;
    encoder_ = run.encoder;
    MJNAV_CHECK(opt_.modality.empty() || opt_.modality == modality_,
                "--modality " << opt_.modality << ": the encoder of " << opt_.encoder_run << " takes " << modality_);
  } else {
    // --joint from scratch: the preset's encoder for the modality (without --joint it stays as
    // initialised: random features, for timing).
    modality_ = opt_.modality.empty() ? "depth" : opt_.modality;
    encoder_config_ = ModelConfig::Preset(opt_.agent.preset);
    encoder_config_.in_channels = ChannelsOf(modality_);
    torch::manual_seed(opt_.seed);
    encoder_ = Encoder(encoder_config_.encoder, encoder_config_.in_channels, encoder_config_.feature);
    encoder_->to(device_);
  }
  opt_.modality = modality_;
}

void ActorCriticTrainer::LoadData() {
  benchmark::Split& split = split_;
  benchmark::CheckSplit(split, opt_.split_file, opt_.data_dir);
  auto files = dataset::ListDatasetFiles(opt_.data_dir);
  config_ = opt_.agent;
  config_.feature = encoder_config_.feature;
  config_.in_channels = images_are_features_ ? ImageFeatureChannels(modality_) : encoder_config_.in_channels;
  config_.scenes = split.train;
  std::vector<torch::Tensor> images;
  std::vector<std::vector<int>> targets;
  int64_t total = 0;
  for (const std::string& scene : split.train) {
    dataset::Dataset d = dataset::ReadDataset(files[scene]);
    if (config_.views == 0) config_.views = d.grid.views;
    CheckModelViews(d, config_.views, files[scene].string());
    torch::Tensor x = images_are_features_ ? ImageFeatureInputs(d, modality_, files[scene].string())
                                           : ModelInputs(d, modality_, files[scene].string());
    // The encoder's image size; an agent's own convolutions take the first scene's.
    const int64_t side = !images_are_features_ ? encoder_config_.image_size
                         : images.empty()      ? x.size(3)
                                               : images[0].size(3);
    MJNAV_CHECK(x.size(2) == side && x.size(3) == side,
                files[scene].string() << ": images are " << x.size(3) << "x" << x.size(2) << ", "
                                      << (images_are_features_ ? "the first scene's are " : "the encoder takes ") << side);
    if (images_are_features_) config_.feature = int(x.size(1) * side * side);
    images.push_back(x);
    offset_.push_back(total);
    const std::vector<int64_t> views = AllNodeViews(d, config_.views, total);
    node_views_.insert(node_views_.end(), views.begin(), views.end());
    std::vector<int> t;
    for (const auto& view : split.targets[scene]) t.push_back(view.state);
    targets.push_back(t);
    total += d.num_states();
    d.views = {};
    scenes_.push_back(std::move(d));
  }
  config_.Validate();
  images_ = torch::cat(images, 0);  // encoded once the encoder's weights are settled (Run)
  std::vector<const dataset::Dataset*> pointers;
  for (const auto& d : scenes_) pointers.push_back(&d);
  if (label_goals_) {
    bool any = false;
    for (const auto& d : scenes_)
      for (const auto& c : benchmark::SemanticCategories()) any = any || !dataset::CategoryViews(d, c).empty();
    MJNAV_CHECK(any, opt_.split_file << ": no training scene has a view of " << benchmark::SemanticCategoryList()
                                     << " (the label goals " << config_.AgentName() << " trains on)");
  }
  envs_ = label_goals_ ? std::make_unique<TrainingEnvs>(pointers, opt_.schedule.reward, opt_.schedule.envs)
               : std::make_unique<TrainingEnvs>(pointers, targets, opt_.schedule.reward, opt_.schedule.envs);
}

torch::Tensor ActorCriticTrainer::Features(const std::vector<int64_t>& states, bool grad) {
  torch::Tensor idx = torch::tensor(states, torch::kLong);
  if (!opt_.joint) return features_.index_select(0, idx.to(device_));
  torch::Tensor images = images_.index_select(0, idx).to(device_);
  if (grad) return encoder_->forward(images);
  torch::NoGradGuard no_grad;
  return encoder_->forward(images);
}

AgentStep ActorCriticTrainer::Inputs(bool grad) {
  const int64_t e = envs_->size(), k = config_.views;
  std::vector<int64_t> states;
  states.reserve(size_t(e * (k + 1)));
  std::vector<float> prev(size_t(e * 7), 0.f);
  std::vector<int64_t> heads(static_cast<size_t>(e));
  for (int64_t i = 0; i < e; ++i) {
    const EnvObservation& o = envs_->observation(int(i));
    const int64_t g = offset_[size_t(o.scene)] + o.state;
    for (int64_t v = 0; v < k; ++v) states.push_back(node_views_[size_t(g * k + v)]);
    if (o.prev_action >= 0) prev[size_t(i * 7 + o.prev_action)] = 1;
    heads[size_t(i)] = head_[size_t(i)];
  }
  const int64_t labels = int64_t(benchmark::SemanticCategories().size());
  std::vector<float> one_hot(size_t(label_goals_ ? e * labels : 0), 0.f);
  for (int64_t i = 0; i < e; ++i) {
    const EnvObservation& o = envs_->observation(int(i));
    if (label_goals_)
      one_hot[size_t(i * labels + o.goal_label)] = 1;
    else
      states.push_back(offset_[size_t(o.scene)] + o.target);
  }
  torch::Tensor f = Features(states, grad);
  AgentStep in;
  in.views = f.narrow(0, 0, e * k).reshape({e, k, -1});
  in.target = label_goals_ ? torch::from_blob(one_hot.data(), {e, labels}).clone().to(device_) : f.narrow(0, e * k, e);
  in.prev = torch::from_blob(prev.data(), {e, 7}).clone().to(device_);
  in.head = torch::tensor(heads, torch::kLong);
  return in;
}

int ActorCriticTrainer::DrawHead(int scene, Rng& rng) const {
  if (!net_->scene_heads()) return 0;
  return Uniform01(rng) < 0.5 ? int(config_.scenes.size()) : scene;  // the shared head, or the scene's
}

void ActorCriticTrainer::Step(torch::optim::Optimizer& optimizer, torch::Tensor loss, const char* what) {
  const double value = loss.item<double>();
  MJNAV_CHECK(std::isfinite(value), PhaseName(progress_.phase)
                                        << " update " << progress_.update + 1 << ": the " << what << " loss is not finite ("
                                        << value << "); training stopped, " << folder_.checkpoint().string()
                                        << " keeps the last good chunk");
  optimizer.zero_grad();
  loss.backward();
  // Each rank's loss is its own environments' mean: the average of the ranks' gradients is
  // the gradient of the mean over all of them (the same on every rank, so clipping agrees).
  if (dp_->world() > 1)
    dp_->SumGradients(optimizer.param_groups().front().params(),
                      std::string(PhaseName(progress_.phase)) + " update " + std::to_string(progress_.update + 1),
                      1.0 / dp_->world());
  torch::nn::utils::clip_grad_norm_(optimizer.param_groups().front().params(), opt_.schedule.grad_clip);
  optimizer.step();
}

std::vector<torch::Tensor> ActorCriticTrainer::PhaseParameters(int phase) {
  if (phase == kModelPhase) return net_->environment_model_parameters();
  std::vector<torch::Tensor> params = net_->policy_parameters();
  if (opt_.joint)
    for (auto& t : encoder_->parameters()) params.push_back(t);
  return params;
}

void ActorCriticTrainer::RunPhase(int phase, int64_t total, Progress& p, torch::optim::Optimizer& optimizer,
                                  bool resumed) {
  const ActorCriticSchedule& s = opt_.schedule;
  if (resumed) LoadOptimizer(optimizer, p);
  for (auto& group : optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(phase == kActorCriticPhase ? s.ac_lr : s.lr);
  ProgressBar bar(PhaseName(phase), total, "updates", leader());
  phase_seconds_ = 0;
  phase_updates_ = 0;
  bar.Update(p.update);
  while (p.update < total) {
    const int64_t chunk = p.update / s.chunk, end = std::min(total, (chunk + 1) * s.chunk);
    // Rank r > 0 runs its environments on streams of its own; rank 0's are one process's.
    const uint64_t stream = (uint64_t(phase) << 40) + uint64_t(chunk) + (uint64_t(dp_->rank()) << 56);
    Rng rng = ChildRng(opt_.seed, stream);
    torch::manual_seed(opt_.seed * 7919 + stream);
    envs_->Restart(rng);
    envs_->TakeFinished();
    memory_ = torch::zeros({envs_->size(), net_->memory_size()}, torch::TensorOptions().device(device_));
    for (int i = 0; i < envs_->size(); ++i) head_[size_t(i)] = DrawHead(envs_->observation(i).scene, rng);
    std::fill(return_.begin(), return_.end(), 0.0);
    finished_returns_.clear();
    net_->train();
    if (opt_.joint) encoder_->train();
    std::vector<benchmark::EpisodeResult> chunk_episodes;
    UpdateTerms window, chunk_terms;
    int64_t in_window = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (int64_t u = p.update; u < end; ++u) {
      progress_ = p;
      progress_.update = u;
      UpdateTerms t = phase == kModelPhase ? ModelUpdate(optimizer, rng)
                                           : PolicyUpdate(optimizer, phase == kCloningPhase, rng);
      window.Add(t);
      chunk_terms.Add(t);
      ++in_window;
      if ((u + 1) % log_every_ == 0 || u + 1 == end) {
        std::vector<benchmark::EpisodeResult> episodes = envs_->TakeFinished();
        benchmark::Scores sc = benchmark::Score(episodes);
        double ret = 0;
        for (double r : finished_returns_) ret += r;
        const size_t n = finished_returns_.size();
        char row[320];
        const double w = double(in_window);
        std::snprintf(row, sizeof row, "%d,%lld,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%zu,%s,%s,%s\n", phase,
                      static_cast<long long>(u + 1), window.loss / w, window.policy / w, window.value / w,
                      window.entropy / w, window.ce / w, window.aux / w, window.accuracy / w, episodes.size(),
                      episodes.empty() ? "" : std::to_string(sc.success_rate).c_str(),
                      episodes.empty() ? "" : std::to_string(sc.spl_metric).c_str(),
                      n == 0 ? "" : std::to_string(ret / double(n)).c_str());
        if (leader()) folder_.log().Append(row);
        for (auto& ep : episodes) chunk_episodes.push_back(std::move(ep));
        finished_returns_.clear();
        char note[128];
        if (phase == kModelPhase)
          std::snprintf(note, sizeof note, "model loss %.4f", window.loss / w);
        else if (phase == kCloningPhase)
          std::snprintf(note, sizeof note, "ce %.3f acc %.2f", window.ce / w, window.accuracy / w);
        else
          std::snprintf(note, sizeof note, "loss %.3f ce %.3f acc %.2f episodes %zu SR %.2f", window.loss / w,
                        window.ce / w, window.accuracy / w, episodes.size(), sc.success_rate);
        bar.SetNote(note);
        window = {};
        in_window = 0;
      }
      bar.Update(u + 1);
    }
    p.update = end;
    // The rate of the updates themselves; writing the checkpoints below is not in it.
    const double seconds = SecondsSince(t0), n = double(end - chunk * s.chunk), rate = n / seconds;
    phase_seconds_ += seconds;
    phase_updates_ += int64_t(n);
    benchmark::Scores sc = benchmark::Score(chunk_episodes);
    double episodes = double(chunk_episodes.size());
    if (dp_->world() > 1) {  // the chunk's scores over every rank's environments, so all ranks decide alike
      torch::Tensor sums = torch::tensor({sc.success_rate * episodes, sc.spl_metric * episodes, episodes}, torch::kDouble);
      dp_->Sum(sums, std::string(PhaseName(phase)) + " update " + std::to_string(end) + " scores");
      episodes = sums[2].item<double>();
      sc.success_rate = episodes > 0 ? sums[0].item<double>() / episodes : 0.0;
      sc.spl_metric = episodes > 0 ? sums[1].item<double>() / episodes : 0.0;
    }
    if (phase != kModelPhase) {
      p.last_success = sc.success_rate;
      p.last_spl = sc.spl_metric;
    }
    // best.pt: the actor-critic chunk with the highest training success rate.
    if (phase == kActorCriticPhase && episodes > 0 && sc.success_rate > p.best_success) {
      p.best_success = sc.success_rate;
      SaveCheckpoint(folder_.best(), nullptr, p, phase);
    }
    SaveCheckpoint(folder_.checkpoint(), &optimizer, p, phase);
    if (!leader()) continue;
    if (phase == kModelPhase)
      std::printf("%s: %lld/%lld updates, loss %.4f, %.1f updates/s\n", PhaseName(phase), static_cast<long long>(end),
                  static_cast<long long>(total), chunk_terms.loss / n, rate);
    else if (phase == kCloningPhase)  // the episodes are the expert's: their success says nothing
      std::printf("%s: %lld/%lld updates, cross-entropy %.4f, action accuracy %.3f, %.1f updates/s\n", PhaseName(phase),
                  static_cast<long long>(end), static_cast<long long>(total), chunk_terms.ce / n,
                  chunk_terms.accuracy / n, rate);
    else
      std::printf("%s: %lld/%lld updates, %zu episodes, training SR %.3f SPL %.3f, %.1f updates/s\n", PhaseName(phase),
                  static_cast<long long>(end), static_cast<long long>(total), size_t(episodes), sc.success_rate,
                  sc.spl_metric, rate);
    std::fflush(stdout);
  }
  bar.Finish();
  // The actor-critic phase stays open: --resume with more --updates continues it.
  if (phase < kActorCriticPhase) {
    p.phase = phase + 1;
    p.update = 0;
    SaveCheckpoint(folder_.checkpoint(), &optimizer, p, phase);
  }
}

void ActorCriticTrainer::StartRunFolder(bool resumed, const Progress& p) {
  if (opt_.resume && resumed)
    std::printf("resuming %s after update %lld\n", PhaseName(p.phase), static_cast<long long>(p.update));
  folder_.Start(opt_.resume, resumed, p.phase, p.update);
}

ActorCriticReport ActorCriticTrainer::Run() {
  opt_.Validate();
  LoadEncoder();
  LoadData();
  torch::manual_seed(opt_.seed + 1);
  net_ = MakeActorCriticNet(config_);
  net_->to(device_);
  head_.assign(size_t(envs_->size()), 0);
  return_.assign(size_t(envs_->size()), 0.0);
  log_every_ = std::max<int64_t>(1, opt_.schedule.chunk / 10);
  // The data and the checkpoint are checked before the run folder is touched.
  Progress p;
  bool resumed = false;
  if (opt_.resume) resumed = LoadCheckpoint(p);
  // The ranks meet and check each other (the same options and checkpoint) before anything is written.
  Json group_config = opt_.ToJson();
  group_config["resume_from"] = {{"phase", p.phase}, {"update", p.update}};
  dp_ = std::make_unique<DataParallel>(opt_.ranks, group_config, std::chrono::seconds(opt_.dist_timeout_s));
  std::vector<const torch::nn::Module*> modules = {net_.get()};
  if (!images_are_features_) modules.push_back(encoder_.get());
  dp_->BroadcastModules(modules, "the initial weights from rank 0");
  if (leader()) StartRunFolder(resumed, p);
  if (images_are_features_) {  // the features are the images
    features_ = images_.flatten(1).to(device_);
    images_ = torch::Tensor();
  } else if (!opt_.joint) {  // the shared frozen features, once
    encoder_->eval();
    features_ = EncodeAll(encoder_, images_, device_);
    images_ = torch::Tensor();
  }
  if (leader())
    std::printf("training %s (%s, K=%d) on %zu scenes, %s schedule, %d environments x %d steps per update%s\n",
                config_.AgentName().c_str(), modality_.c_str(), config_.views, scenes_.size(),
                opt_.schedule.name.c_str(), opt_.schedule.envs, opt_.schedule.unroll,
                dp_->world() > 1 ? (" on each of " + std::to_string(dp_->world()) + " ranks").c_str() : "");
  std::fflush(stdout);
  const ActorCriticSchedule& s = opt_.schedule;
  const int64_t lengths[3] = {net_->environment_model_parameters().empty() ? 0 : s.model_updates, s.bc_updates,
                              s.updates};
  // One optimiser for the environment model, one for the policy through behaviour cloning and
  // actor-critic (a fresh Adam's first steps move every weight by about the learning rate,
  // which undid cloning).
  std::unique_ptr<torch::optim::Adam> model_optimizer, policy_optimizer;
  for (int phase = kModelPhase; phase <= kActorCriticPhase; ++phase) {
    if (p.phase > phase) continue;
    if (lengths[phase] == 0 && phase < kActorCriticPhase) {  // nothing to do in it (no environment model, no cloning)
      p.phase = phase + 1;
      p.update = 0;
      continue;
    }
    auto& optimizer = phase == kModelPhase ? model_optimizer : policy_optimizer;
    if (!optimizer)
      optimizer = std::make_unique<torch::optim::Adam>(PhaseParameters(phase), torch::optim::AdamOptions(s.lr));
    RunPhase(phase, lengths[phase], p, *optimizer, resumed);
    resumed = false;
  }
  ActorCriticReport r;
  r.updates = s.updates;
  r.last_phase = PhaseName(kActorCriticPhase);
  r.best_success = std::max(0.0, p.best_success);
  r.last_success = p.last_success;
  r.last_spl = p.last_spl;
  r.updates_per_second = phase_seconds_ > 0 ? double(phase_updates_) / phase_seconds_ : 0.0;
  return r;
}

}  // namespace actor_critic

ActorCriticReport TrainActorCritic(const ActorCriticOptions& options) {
  ActorCriticOptions o = options;
  benchmark::Split split = benchmark::ReadTrainingSplit(o.split_file);
  o.Validate();  // before the trainer sets torch's thread count from it
  return actor_critic::ActorCriticTrainer(o, std::move(split)).Run();
}

}  // namespace mjnav::agent
