// mjnav train: NeoNav's two training stages on rendered datasets (agent/train.h).

#include <cstdio>
#include <memory>

#include "agent/train.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/error.h"

namespace mjnav::cli {
namespace {

struct TrainFlags {
  agent::TrainOptions options;
  std::string agent = "neonav";
  std::string preset = "cpu";
  int views = 0;
  bool no_gen = false;
  std::string prior = "mop";
  bool pixel_decoder = false;
};

void RunTrain(TrainFlags f) {
  MJNAV_CHECK(f.agent == "neonav", "--agent: '" << f.agent << "' (this version trains neonav)");
  agent::TrainOptions& o = f.options;
  o.model = agent::ModelConfig::Preset(f.preset);
  o.model.views = f.views;
  o.model.in_channels = agent::ChannelsOf(o.modality);
  o.model.generate = !f.no_gen;
  o.model.prior = f.prior;
  o.model.pixel_decoder = f.pixel_decoder;
  agent::TrainReport r = agent::Train(o);
  std::printf("done: %lld samples; stage 1 %d epochs (validation accuracy %.3f), stage 2 %d epochs "
              "(loss %.4f, action accuracy %.3f); run in %s\n",
              static_cast<long long>(r.samples), r.stage1_epochs, r.stage1_validation_accuracy,
              r.stage2_epochs, r.final_loss, r.train_accuracy, o.out_dir.c_str());
}

}  // namespace

void SetupTrainCommand(CLI::App& app) {
  auto f = std::make_shared<TrainFlags>();
  agent::TrainOptions& o = f->options;
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Train NeoNav on rendered datasets: stage 1 (encoder + action classifier, cross-entropy)\n"
      "until a validation accuracy, then stage 2 (the whole model; encoder frozen on cached\n"
      "features unless --joint). Checkpoints after every epoch; --resume continues");
  cmd->add_option("--data", o.data_dir, "folder of dataset files (mjnav render)")->required();
  cmd->add_option("--split", o.split_file, "split.json (mjnav split make)")->required();
  cmd->add_option("--agent", f->agent, "agent to train")->capture_default_str();
  cmd->add_option("--preset", f->preset, "cpu (compact encoder, narrow layers) or paper (ResNet-50, paper widths)")
      ->check(CLI::IsMember({"cpu", "paper"}))
      ->capture_default_str();
  cmd->add_option("--modality", o.modality, "depth (+ validity mask), rgb or rgbd")
      ->check(CLI::IsMember({"depth", "rgb", "rgbd"}))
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
  cmd->add_flag("--joint", o.joint, "stage 2 end to end (fine-tune the encoder; slow on CPU)");
  cmd->add_option("--stop-label", o.stop_label,
                  "where stop is the label: goal-region (every state within 1 m and 90 deg of the target view, "
                  "where stopping succeeds) or target (the target view only, the paper's)")
      ->check(CLI::IsMember({"goal-region", "target"}))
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
  cmd->add_option("--epochs1", o.stage1_epochs, "stage 1 epoch limit")->check(CLI::Range(0, 100000))->capture_default_str();
  cmd->add_option("--epochs2", o.stage2_epochs, "stage 2 epochs")->check(CLI::Range(0, 100000))->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed of sampling, initialisation and batch order")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--threads", o.threads,
                  "torch threads; recorded in the run: the same seed and thread count give the same weights")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--device", o.device, "cpu or cuda (a CUDA build of LibTorch via Torch_DIR)")
      ->check(CLI::IsMember({"cpu", "cuda"}))
      ->capture_default_str();
  cmd->add_option("--out", o.out_dir, "run folder: checkpoint.pt, run.json, log.csv")->required();
  cmd->add_flag("--resume", o.resume, "continue from the run folder's last checkpoint (same options)");
  cmd->callback([f] { RunTrain(*f); });
}

}  // namespace mjnav::cli
