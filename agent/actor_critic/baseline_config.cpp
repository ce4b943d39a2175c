#include "agent/actor_critic/baseline_config.h"

#include <cmath>

#include "agent/agent_registry.h"
#include "core/error.h"

namespace mjnav::agent {

namespace {

/// The registry row of an actor-critic agent, or nullptr.
const AgentEntry* ActorCriticRow(const std::string& agent) {
  const AgentEntry* row = FindAgent(agent);
  return row && row->actor_critic ? row : nullptr;
}

}  // namespace

BaselineConfig BaselineConfig::Preset(const std::string& agent, const std::string& preset) {
  const AgentEntry* row = ActorCriticRow(agent);
  MJNAV_CHECK(row, "--agent: unknown actor-critic agent '" << agent << "'");
  MJNAV_CHECK(preset == "cpu" || preset == "paper", "--preset: unknown preset '" << preset << "' (expected cpu or paper)");
  BaselineConfig c;
  c.agent = agent;
  c.preset = preset;
  if (preset == "paper") {
    // Zhu et al.: siamese FC 512, fusion 512, scene FC 512, LSTM 256; I2A: rollout GRU 256.
    c.embed = 512;
    c.fusion = 512;
    c.head = 512;
    c.lstm = 256;
    c.rollout_depth = 5;
    c.rollout_hidden = 256;
    c.model_hidden = 512;
  }
  if (row->preset_widths) row->preset_widths(c);
  return c;
}

void BaselineConfig::Validate() const {
  MJNAV_CHECK(ActorCriticRow(agent), "agent: unknown agent '" << agent << "'");
  MJNAV_CHECK(preset == "cpu" || preset == "paper", "preset: '" << preset << "' (expected cpu or paper)");
  MJNAV_CHECK(views >= 1 && views <= 12, "views: " << views << " is out of range [1, 12]");
  MJNAV_CHECK(in_channels == 2 || in_channels == 3 || in_channels == 5 || (TakesImages() && in_channels == 6),
              "in_channels: " << in_channels << " (expected 2 depth, 3 rgb, 5 rgbd or TD-Semantic's 6 masks)");
  MJNAV_CHECK(history >= 1 && history <= 16, "history: " << history << " is out of range [1, 16]");
  MJNAV_CHECK(rollout_depth >= 1 && rollout_depth <= 32, "rollout_depth: " << rollout_depth << " is out of range [1, 32]");
  constexpr int kMaxWidth = 16384;
  for (int w : {embed, fusion, head, lstm, rollout_hidden, model_hidden})
    MJNAV_CHECK(w >= 1 && w <= kMaxWidth, "a layer width is not in [1, " << kMaxWidth << "]: " << w);
  // TD-Semantic's input is an image of in_channels x side x side, at most 1024 pixels a side.
  const int max_feature = TakesImages() ? 6 * 1024 * 1024 : kMaxWidth;
  MJNAV_CHECK(feature >= 1 && feature <= max_feature, "feature: " << feature << " is not in [1, " << max_feature << "]");
  MJNAV_CHECK(std::isfinite(distill_weight) && distill_weight >= 0, "distill_weight: " << distill_weight << " is not a weight");
  MJNAV_CHECK(scenes.size() <= 100000, "scenes: " << scenes.size() << " scene heads");
}

Json BaselineConfig::ToJson() const {
  return {{"agent", agent}, {"preset", preset}, {"views", views}, {"feature", feature},
          {"in_channels", in_channels}, {"history", history}, {"embed", embed}, {"fusion", fusion},
          {"head", head}, {"lstm", lstm}, {"rollout_depth", rollout_depth},
          {"rollout_hidden", rollout_hidden}, {"model_hidden", model_hidden},
          {"distill_weight", distill_weight}, {"scenes", scenes}};
}

BaselineConfig BaselineConfig::FromJson(const JsonField& f) {
  f.AllowOnly({"agent", "preset", "views", "feature", "in_channels", "history", "embed", "fusion", "head", "lstm",
               "rollout_depth", "rollout_hidden", "model_hidden", "distill_weight", "scenes"});
  BaselineConfig c;
  c.agent = f["agent"].String();
  c.preset = f["preset"].String();
  c.views = f["views"].Int();
  c.feature = f["feature"].Int();
  c.in_channels = f["in_channels"].Int();
  c.history = f["history"].Int();
  c.embed = f["embed"].Int();
  c.fusion = f["fusion"].Int();
  c.head = f["head"].Int();
  c.lstm = f["lstm"].Int();
  c.rollout_depth = f["rollout_depth"].Int();
  c.rollout_hidden = f["rollout_hidden"].Int();
  c.model_hidden = f["model_hidden"].Int();
  c.distill_weight = f["distill_weight"].Number();
  c.scenes.clear();
  for (size_t i = 0; i < f["scenes"].Size(); ++i) c.scenes.push_back(f["scenes"][i].String());
  try {
    c.Validate();
  } catch (const Error& e) {
    f.Fail(e.what());
  }
  return c;
}

std::string BaselineConfig::AgentName() const {
  const AgentEntry* row = ActorCriticRow(agent);
  MJNAV_CHECK(row, "agent: unknown agent '" << agent << "'");
  std::string name = row->display + " (";
  if (TakesImages() && in_channels == 6) name += "masks, ";
  if (TakesImages() && in_channels == 2) name += "depth, ";
  if (views == 1) name += "K=1, ";
  if (in_channels == 3) name += "RGB, ";
  if (in_channels == 5) name += "RGB-D, ";
  return name + preset + ")";
}

bool BaselineConfig::TakesImages() const {
  const AgentEntry* row = ActorCriticRow(agent);
  return row && row->takes_images;
}

std::string BaselineConfig::FirstDifference(const BaselineConfig& other) const {
  return FirstMemberDifference(ToJson(), other.ToJson());
}

}  // namespace mjnav::agent
