// mjnav train: NeoNav's two training stages (agent/neonav/train.h) or an actor-critic baseline's
// phases (agent/actor_critic/actor_critic_train.h) on rendered datasets.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "agent/actor_critic/actor_critic_train.h"
#include "agent/actor_critic/baseline_config.h"
#include "agent/agent_registry.h"
#include "agent/neonav/neonav_schedule.h"
#include "agent/neonav/train.h"
#include "benchmark/task_sampler.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/ranks.h"
#include "results/training_curves.h"

namespace mjnav::cli {
namespace {

struct TrainFlags {
  agent::TrainOptions options;
  std::string agent = "neonav";
  std::string preset = "cpu";
  std::string schedule = "paper";
  int views = 0;
  bool no_gen = false;
  std::string prior = "mop";
  bool pixel_decoder = false;
  bool goal_checker = false;
  std::string act = "argmax";
  bool force = false;
  // The actor-critic baselines'.
  std::string encoder;
  int64_t model_updates = -1, bc_updates = -1, updates = -1, chunk = -1;
  int envs = 0, unroll = 0;
  double lr = 0, ac_lr = 0;
};

/// Whether the user gave `flag` (the schedule fills in the others).
bool Given(const CLI::App* cmd, const char* flag) { return cmd->count(flag) > 0; }

void RunActorCritic(const TrainFlags& f, const CLI::App* cmd) {
  for (const char* flag : {"--no-gen", "--prior", "--pixel-decoder", "--optimizer", "--lr1", "--lr2", "--batch",
                           "--stage1-accuracy", "--epochs1", "--epochs2", "--stop-weight", "--stage1-samples"})
    MJNAV_CHECK(!Given(cmd, flag), flag << ": a flag of --agent neonav, not of " << f.agent);
  agent::ActorCriticOptions o;
  const agent::TrainOptions& t = f.options;
  o.data_dir = t.data_dir;
  o.split_file = t.split_file;
  o.out_dir = t.out_dir;
  o.encoder_run = f.encoder;
  o.joint = t.joint;
  if (Given(cmd, "--modality")) o.modality = t.modality;
  o.agent = agent::BaselineConfig::Preset(f.agent, f.preset);
  MJNAV_CHECK(!o.encoder_run.empty() || o.joint || o.agent.TakesImages(),
              "--encoder: give a NeoNav run of this split (mjnav train --agent neonav): its encoder gives every "
              "baseline the same frozen view features; or --joint to train an encoder with the agent");
  o.agent.views = f.views;
  o.schedule = agent::ActorCriticSchedule::For(f.agent, f.schedule);
  MJNAV_CHECK(t.stop_label != "facing", "--stop-label facing: a label of NeoNav's samples, not of " << f.agent);
  o.schedule.reward.stop_in_goal_region = t.stop_label == "goal-region";
  if (Given(cmd, "--model-updates")) o.schedule.model_updates = f.model_updates;
  if (Given(cmd, "--bc-updates")) o.schedule.bc_updates = f.bc_updates;
  if (Given(cmd, "--updates")) o.schedule.updates = f.updates;
  if (Given(cmd, "--chunk")) o.schedule.chunk = f.chunk;
  if (Given(cmd, "--envs")) o.schedule.envs = f.envs;
  if (Given(cmd, "--unroll")) o.schedule.unroll = f.unroll;
  if (Given(cmd, "--lr")) o.schedule.lr = f.lr;
  if (Given(cmd, "--ac-lr")) o.schedule.ac_lr = f.ac_lr;
  o.seed = t.seed;
  o.threads = t.threads;
  o.device = t.device;
  o.resume = t.resume;
  o.ranks = ResolveRanks(RankEnvironment());
  o.dist_timeout_s = t.dist_timeout_s;
  agent::ActorCriticReport r = agent::TrainActorCritic(o);
  if (o.ranks.rank != 0) return;  // rank 0 writes the run folder and reports
  const std::filesystem::path run = o.out_dir;
  results::WriteTrainingCurves(run / "log.csv", run / "training_curves.svg", o.agent.AgentName());
  std::printf("done: %lld %s updates; training success rate %.3f (best %.3f, in best.pt), SPL %.3f; "
              "run in %s (training_curves.svg)\n",
              static_cast<long long>(r.updates), r.last_phase.c_str(), r.last_success, r.best_success, r.last_spl,
              o.out_dir.c_str());
}

void RunTrain(TrainFlags f, const CLI::App* cmd) {
  // A trained run is not started again over by mistake (rank 0 checks: the others may find its
  // first files already written).
  if (!f.options.resume && ResolveRanks(RankEnvironment()).rank == 0)
    for (const char* name : {"checkpoint.pt", "best.pt", "run.json", "log.csv"})
      RefuseToReplace(std::filesystem::path(f.options.out_dir) / name, "--out", f.force, "--resume to continue that run");
  for (const char* flag : {"--goal-checker", "--start-from", "--act"})
    MJNAV_CHECK(f.agent == "neonav" || !Given(cmd, flag), flag << ": a flag of --agent neonav, not of --agent " << f.agent);
  for (const char* flag : {"--checker-steps", "--checker-precision"})
    MJNAV_CHECK(f.goal_checker || !Given(cmd, flag), flag << ": give --goal-checker too");
  const agent::AgentEntry& row = agent::AgentNamed(f.agent);
  if (row.actor_critic) return RunActorCritic(f, cmd);
  for (const char* flag : {"--model-updates", "--bc-updates", "--updates", "--chunk", "--envs", "--unroll", "--lr",
                           "--ac-lr"})
    MJNAV_CHECK(!Given(cmd, flag), flag << ": a flag of the actor-critic baselines, not of --agent " << f.agent);
  agent::TrainOptions& o = f.options;
  o.encoder_run = f.encoder;
  const agent::NeoNavSchedule schedule = agent::NeoNavSchedule::For(f.schedule);  // flags given win
  if (!Given(cmd, "--optimizer")) o.optimizer = schedule.optimizer;
  if (!Given(cmd, "--lr1")) o.stage1_lr = schedule.stage1_lr;
  if (!Given(cmd, "--lr2")) o.stage2_lr = schedule.stage2_lr;
  if (!Given(cmd, "--epochs1")) o.stage1_epochs = schedule.stage1_epochs;
  if (!Given(cmd, "--epochs2")) o.stage2_epochs = schedule.stage2_epochs;
  o.model = agent::ModelConfig::Preset(f.preset);
  if (row.goal == agent::GoalKind::kLabel) {
    o.model.goal = "label";
    o.model.labels = int(benchmark::SemanticCategories().size());
  }
  o.model.views = f.views;
  o.model.in_channels = agent::ChannelsOf(o.modality);
  o.model.generate = !f.no_gen;
  o.model.prior = f.prior;
  o.model.pixel_decoder = f.pixel_decoder;
  if (f.goal_checker) o.model.goal_checker = 128;
  o.model.act = f.act;
  o.ranks = ResolveRanks(RankEnvironment());
  agent::TrainReport r = agent::Train(o);
  if (o.ranks.rank != 0) return;  // rank 0 writes the run folder and reports
  const std::filesystem::path run = o.out_dir;
  results::WriteNeoNavTrainingCurves(run / "log.csv", run / "training_curves.svg", o.model.AgentName());
  char stage2[96];
  if (r.stage2_epochs_here > 0)
    std::snprintf(stage2, sizeof stage2, "loss %.4f, action accuracy %.3f", r.final_loss, r.train_accuracy);
  else
    std::snprintf(stage2, sizeof stage2, "none trained by this call");
  std::printf("done: %lld samples; stage 1 %d epochs (validation accuracy %.3f), stage 2 %d epochs (%s); run in %s "
              "(training_curves.svg)\n",
              static_cast<long long>(r.samples), r.stage1_epochs, r.stage1_validation_accuracy, r.stage2_epochs, stage2,
              o.out_dir.c_str());
  if (r.goal_checker)
    std::printf("goal checker: stops at probability %.3f or more (precision %.3f, recall %.3f, AUC %.3f on %s)\n",
                r.checker_threshold, r.checker_precision, r.checker_recall, r.checker_auc, r.checker_calibration.c_str());
}

}  // namespace

void SetupTrainCommand(CLI::App& app) {
  auto f = std::make_shared<TrainFlags>();
  agent::TrainOptions& o = f->options;
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Train an agent on rendered datasets. NeoNav: stage 1 (encoder + action classifier,\n"
      "cross-entropy) until a validation accuracy, then stage 2 (the whole model; encoder frozen\n"
      "on cached features unless --joint). The actor-critic baselines (td-a3c, td-a3c-u,\n"
      "gated-lstm-a3c, i2a): I2A's environment model, behaviour cloning, then advantage\n"
      "actor-critic with the paper's shaped reward, on the frozen features of a NeoNav run's\n"
      "encoder (--encoder). Checkpoints as it goes; --resume continues");
  cmd->add_option("--data", o.data_dir, "folder of dataset files (mjnav render)")->required();
  cmd->add_option("--split", o.split_file, "split.json (mjnav split make)")->required();
  cmd->add_option("--agent", f->agent, agent::AgentNamesHelp())
      ->check(CLI::IsMember(agent::AgentNames()))
      ->capture_default_str();
  cmd->add_option("--schedule", f->schedule,
                  "paper (the published recipe: long) or cpu (short, for the demo split in minutes); flags given "
                  "override it")
      ->check(CLI::IsMember({"paper", "cpu"}))
      ->capture_default_str();
  cmd->add_option("--encoder", f->encoder,
                  "baselines: the NeoNav run whose (frozen) encoder gives every agent of the split the same view "
                  "features; with --joint it is the starting point (none: from scratch). NeoNav: start from that "
                  "run's stage 1 (encoder and action classifier) and skip its own (ablations share one encoder)");
  cmd->add_option("--start-from", f->options.start_run,
                  "NeoNav: a finished NeoNav run whose every weight (stages 1 and 2) this run starts from, to add a "
                  "goal checker or --act sample without training the rest again (the model configs must agree "
                  "otherwise); stage 2 goes on only past that run's epochs");
  cmd->add_option("--model-updates", f->model_updates, "I2A: environment-model updates (default: the schedule's)")
      ->check(CLI::Range(int64_t(0), agent::kMaxUpdates));
  cmd->add_option("--bc-updates", f->bc_updates, "baselines: behaviour-cloning updates (td-semantic: value regression on the expert's episodes; default: the schedule's)")
      ->check(CLI::Range(int64_t(0), agent::kMaxUpdates));
  cmd->add_option("--updates", f->updates, "baselines: actor-critic updates, at least 1 (td-semantic: value regression on its own episodes; default: the schedule's)")
      ->check(CLI::Range(int64_t(1), agent::kMaxUpdates));
  cmd->add_option("--chunk", f->chunk, "baselines: updates between checkpoints (default: the schedule's)")
      ->check(CLI::Range(int64_t(1), agent::kMaxUpdates));
  cmd->add_option("--envs", f->envs, "baselines: episodes per update (paper 6)")->check(CLI::Range(1, 4096));
  cmd->add_option("--unroll", f->unroll, "baselines: steps per episode per update, the BPTT length (paper 10)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--lr", f->lr, "baselines: Adam's rate for the environment model and behaviour cloning (paper 1e-4)")
      ->check(FinitePositive());
  cmd->add_option("--ac-lr", f->ac_lr, "baselines: Adam's rate for the actor-critic updates (paper 1e-4)")
      ->check(FinitePositive());
  cmd->add_option("--preset", f->preset, "cpu (compact encoder, narrow layers) or paper (ResNet-50, paper widths)")
      ->check(CLI::IsMember({"cpu", "paper"}))
      ->capture_default_str();
  cmd->add_option("--modality", o.modality,
                  "depth (+ validity mask), rgb or rgbd; td-semantic also semantic (its default: a mask per goal "
                  "category and one of every other object, from the rendered segmentation)")
      ->check(CLI::IsMember({"depth", "rgb", "rgbd", "semantic"}))
      ->capture_default_str();
  cmd->add_option("--views", f->views, "K views at the current node (1 = FrontView ablation; 0 = the data's K)")
      ->check(CLI::Range(0, 12))
      ->capture_default_str();
  cmd->add_flag("--no-gen", f->no_gen, "NoGen ablation: no sampling of z, no KL term");
  cmd->add_option("--prior", f->prior, "mop (mixture of posteriors p(z|x,a)) or standard (NoMoP: N(0, I))")
      ->check(CLI::IsMember({"mop", "standard"}))
      ->capture_default_str();
  cmd->add_flag("--pixel-decoder", f->pixel_decoder,
                "the paper's full generator: also decode z to a 64x64 image with a pixel loss");
  cmd->add_flag("--goal-checker", f->goal_checker,
                "NeoNav: train a goal checker after stage 2 (Enhanced-NeoNav's; docs/PROTOCOL.md): a binary head that "
                "compares the current views with the target view, trained on balanced pairs of every view of the "
                "training houses as a target; it decides stop, the classifier's stop is masked. Agent name NeoNav+GC");
  cmd->add_option("--checker-steps", o.checker_steps, "goal checker: training steps of 256 pairs")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--checker-precision", o.checker_precision,
                  "goal checker: its threshold gives the most recall at this precision on natural (state, target) "
                  "pairs of held-out training houses (0 = the best F1)")
      ->check(FiniteRange(0.0, 0.999))
      ->capture_default_str();
  cmd->add_option("--act", f->act,
                  "NeoNav: how it acts in the benchmark: argmax (the most probable action, the paper's) or sample "
                  "(drawn from the classifier's probabilities); part of the run, named in its tables")
      ->check(CLI::IsMember({"argmax", "sample"}))
      ->capture_default_str();
  cmd->add_flag("--joint", o.joint, "NeoNav: stage 2 end to end (fine-tune the encoder; slow on CPU); baselines: "
                                   "train the encoder with the agent");
  cmd->add_option("--stop-label", o.stop_label,
                  "where stop is the label: goal-region (every state of the bench's goal region: within 1 m and a heading less "
                  "than 90 deg from the target view's, "
                  "where stopping succeeds), facing (the goal-region states with the target view's heading; "
                  "elsewhere in the region the rotation towards it) or target (the target view only, the paper's)")
      ->check(CLI::IsMember({"goal-region", "facing", "target"}))
      ->capture_default_str();
  cmd->add_option("--stop-weight", o.stop_weight,
                  "NeoNav: weight of the stop-labelled samples in the cross-entropy (1 = unweighted; stop is a few "
                  "% of the samples)")
      ->check(FiniteRange(1e-3, 1000.0))
      ->capture_default_str();
  cmd->add_option("--optimizer", o.optimizer, "sgd (the paper's, momentum 0.9) or adam")
      ->check(CLI::IsMember({"sgd", "adam"}))
      ->capture_default_str();
  cmd->add_option("--lr1", o.stage1_lr, "stage 1 learning rate")->check(FinitePositive())->capture_default_str();
  cmd->add_option("--lr2", o.stage2_lr, "stage 2 learning rate")->check(FinitePositive())->capture_default_str();
  cmd->add_option("--batch", o.batch, "batch size")->check(CLI::Range(1, 65536))->capture_default_str();
  cmd->add_option("--stage1-accuracy", o.stage1_accuracy, "validation action accuracy that ends stage 1")
      ->check(FiniteRange(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--stage1-samples", o.stage1_samples,
                  "stage 1 samples per epoch, a fresh seeded draw each epoch (0 = all)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--epochs1", o.stage1_epochs, "stage 1 epoch limit")->check(CLI::Range(0, 100000))->capture_default_str();
  cmd->add_option("--epochs2", o.stage2_epochs, "stage 2 epochs")->check(CLI::Range(0, 100000))->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed of sampling, initialisation and batch order")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--threads", o.threads,
                  "torch threads; recorded in the run: the same seed and thread count give the same weights")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--dist-timeout", o.dist_timeout_s,
                  "data-parallel training (started with RANK/WORLD_SIZE/MASTER_ADDR/MASTER_PORT, or under srun "
                  "with SLURM_PROCID/SLURM_NTASKS): seconds the ranks wait for each other to join and at every step "
                  "before stopping with an error (docs/SCALING.md)")
      ->check(CLI::Range(1, 86400))
      ->capture_default_str();
  cmd->add_option("--device", o.device, "cpu or cuda (a CUDA build of LibTorch via Torch_DIR)")
      ->check(CLI::IsMember({"cpu", "cuda"}))
      ->capture_default_str();
  cmd->add_option("--out", o.out_dir, "run folder: checkpoint.pt, run.json, log.csv")->required();
  cmd->add_flag("--resume", o.resume, "continue from the run folder's last checkpoint (same options)");
  AddForceFlag(*cmd, f->force, "a run in --out (start it again from scratch)");
  cmd->callback([f, cmd] { RunTrain(*f, cmd); });
}

}  // namespace mjnav::cli
