#include "agent/neonav/model_config.h"

#include <cmath>

#include "core/error.h"

namespace mjnav::agent {

ModelConfig ModelConfig::Preset(const std::string& name) {
  ModelConfig c;
  if (name == "cpu") return c;
  MJNAV_CHECK(name == "paper", "--preset: unknown preset '" << name << "' (expected cpu or paper)");
  c.preset = "paper";
  c.encoder = "resnet50";
  c.feature = 2048;
  c.view_fc = 1024;
  c.q_layers = {5120, 4096, 2048, 1024};
  c.latent = 400;
  c.prior_fc = 1024;
  c.gen_hidden = 1024;
  c.action_fc = 1024;
  c.classifier_layers = {2048, 1024, 512};
  return c;
}

void ModelConfig::Validate() const {
  MJNAV_CHECK(encoder == "resnet50" || encoder == "compact",
              "encoder: '" << encoder << "' (expected resnet50 or compact)");
  MJNAV_CHECK(views >= 1 && views <= 12, "views: " << views << " is out of range [1, 12]");
  MJNAV_CHECK(in_channels == 2 || in_channels == 3 || in_channels == 5,
              "in_channels: " << in_channels << " (expected 2 depth, 3 rgb or 5 rgbd)");
  MJNAV_CHECK(image_size >= 16 && image_size <= 512, "image_size: " << image_size << " is out of range");
  MJNAV_CHECK(!pixel_decoder || image_size == 64, "pixel_decoder: needs image_size 64");
  // The paper's widest layer has 5120 units; 16384 leaves room and keeps a layer under 1 GiB.
  constexpr int kMaxWidth = 16384;
  auto check_width = [](int w) {
    MJNAV_CHECK(w >= 1 && w <= kMaxWidth, "a layer width is not in [1, " << kMaxWidth << "]: " << w);
  };
  for (int w : {feature, view_fc, latent, prior_fc, gen_hidden, action_fc}) check_width(w);
  MJNAV_CHECK(!q_layers.empty() && !classifier_layers.empty(), "q_layers and classifier_layers need a layer");
  MJNAV_CHECK(q_layers.size() <= 16 && classifier_layers.size() <= 16,
              "q_layers and classifier_layers have at most 16 layers");
  for (int w : q_layers) check_width(w);
  for (int w : classifier_layers) check_width(w);
  MJNAV_CHECK(prior == "mop" || prior == "standard", "prior: '" << prior << "' (expected mop or standard)");
  MJNAV_CHECK(goal == "view" || goal == "label", "goal: '" << goal << "' (expected view or label)");
  MJNAV_CHECK(labels >= 1 && labels <= 1000, "labels: " << labels << " is out of range [1, 1000]");
  MJNAV_CHECK(goal_checker >= 0 && goal_checker <= kMaxWidth, "goal_checker: " << goal_checker << " is not in [0, " << kMaxWidth << "]");
  MJNAV_CHECK(goal_checker == 0 || goal == "view", "goal_checker: compares views with a target view; label goals have none");
  MJNAV_CHECK(act == "argmax" || act == "sample", "act: '" << act << "' (expected argmax or sample)");
  for (double w : {alpha, beta, gamma})
    MJNAV_CHECK(std::isfinite(w) && w >= 0, "loss weights must be finite and not negative: " << w);
}

Json ModelConfig::ToJson() const {
  Json j = {{"preset", preset}, {"encoder", encoder}, {"views", views}, {"in_channels", in_channels},
          {"image_size", image_size}, {"feature", feature}, {"view_fc", view_fc},
          {"q_layers", q_layers}, {"latent", latent}, {"prior_fc", prior_fc},
          {"gen_hidden", gen_hidden}, {"action_fc", action_fc},
          {"classifier_layers", classifier_layers}, {"generate", generate}, {"prior", prior},
          {"pixel_decoder", pixel_decoder}, {"goal", goal}, {"labels", labels}, {"alpha", alpha}, {"beta", beta},
          {"gamma", gamma}};
  // Configs from before these read back the same.
  if (goal_checker > 0) j["goal_checker"] = goal_checker;
  if (act != "argmax") j["act"] = act;
  return j;
}

ModelConfig ModelConfig::FromJson(const JsonField& f) {
  f.AllowOnly({"preset", "encoder", "views", "in_channels", "image_size", "feature", "view_fc",
               "q_layers", "latent", "prior_fc", "gen_hidden", "action_fc", "classifier_layers",
               "generate", "prior", "pixel_decoder", "goal", "labels", "alpha", "beta", "gamma", "goal_checker", "act"});
  ModelConfig c;
  c.preset = f["preset"].String();
  c.encoder = f["encoder"].String();
  c.views = f["views"].Int();
  c.in_channels = f["in_channels"].Int();
  c.image_size = f["image_size"].Int();
  c.feature = f["feature"].Int();
  c.view_fc = f["view_fc"].Int();
  c.q_layers.clear();
  for (size_t i = 0; i < f["q_layers"].Size(); ++i) c.q_layers.push_back(f["q_layers"][i].Int());
  c.latent = f["latent"].Int();
  c.prior_fc = f["prior_fc"].Int();
  c.gen_hidden = f["gen_hidden"].Int();
  c.action_fc = f["action_fc"].Int();
  c.classifier_layers.clear();
  for (size_t i = 0; i < f["classifier_layers"].Size(); ++i)
    c.classifier_layers.push_back(f["classifier_layers"][i].Int());
  c.generate = f["generate"].Bool();
  c.prior = f["prior"].String();
  c.pixel_decoder = f["pixel_decoder"].Bool();
  // Checkpoints from before label goals have view goals.
  if (f.Has("goal")) c.goal = f["goal"].String();
  if (f.Has("labels")) c.labels = f["labels"].Int();
  if (f.Has("goal_checker")) c.goal_checker = f["goal_checker"].Int();
  if (f.Has("act")) c.act = f["act"].String();
  c.alpha = f["alpha"].Number();
  c.beta = f["beta"].Number();
  c.gamma = f["gamma"].Number();
  try {
    c.Validate();
  } catch (const Error& e) {
    f.Fail(e.what());
  }
  return c;
}

std::string ModelConfig::AgentName() const {
  std::string name = "NeoNav";
  if (views == 1) name += "-FrontView";
  if (!generate) name += "-NoGen";
  if (generate && prior == "standard") name += "-NoMoP";
  if (goal == "label") name += "-Semantic";
  if (goal_checker > 0) name += "+GC";
  name += " (";
  if (in_channels == 3) name += "RGB, ";
  if (in_channels == 5) name += "RGB-D, ";
  if (act == "sample") name += "sampled, ";
  return name + preset + ")";
}

std::string ModelConfig::FirstDifference(const ModelConfig& other) const {
  return FirstMemberDifference(ToJson(), other.ToJson());
}

}  // namespace mjnav::agent
