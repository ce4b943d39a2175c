#include "study/study_spec.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "core/text_sinks.h"
#include "dataset/dataset_folder.h"

namespace mjnav::study {

namespace {

bool Contains(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

std::vector<std::string> Strings(const JsonField& f) {
  std::vector<std::string> out;
  for (size_t i = 0; i < f.Size(); ++i) out.push_back(f[i].String());
  return out;
}

/// A study, split or agent name: it becomes part of folder names, Slurm job names and table
/// rows, so only a plain name is taken (core/text_sinks.h).
std::string PlainName(const JsonField& f) {
  const std::string name = f.String();
  if (!IsPlainName(name)) f.Fail("'" + PrintableText(name.substr(0, 2 * kMaxPlainNameBytes)) + "' " + PlainNameRule());
  return name;
}

/// A flags object: every key a long flag ("--size"), every value a string, number or bool.
Json Flags(const JsonField& f) {
  if (!f.raw().is_object()) f.Fail("must be an object of flags, e.g. {\"--size\": 64}");
  for (const auto& item : f.raw().items()) {
    JsonField v = f[item.key()];
    if (item.key().rfind("--", 0) != 0 || item.key().size() < 3) v.Fail("a flag starts with -- (\"--size\")");
    // "--out=x" would pass the study's reserved list and set --out all the same.
    if (item.key().find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
      v.Fail("a flag is -- and lower-case letters, digits and dashes (\"--tasks-per-group\"); its value goes on the right");
    if (!(item.value().is_string() || item.value().is_number() || item.value().is_boolean()))
      v.Fail("must be a string, a number or true/false");
  }
  return f.raw();
}

/// Flags the study sets itself: a study file giving them would break its bookkeeping.
void RefuseFlags(const JsonField& f, std::initializer_list<const char*> reserved) {
  for (const char* r : reserved)
    if (f.raw().contains(r)) f[r].Fail("is set by the study (it names the data, split, seed and output)");
}

SceneSource ParseScenes(const JsonField& f) {
  f.AllowOnly({"generate", "folders", "datasets"});
  SceneSource s;
  const int given = int(f.Has("generate")) + int(f.Has("folders")) + int(f.Has("datasets"));
  if (given != 1) f.Fail("give exactly one of generate, folders or datasets");
  if (f.Has("generate")) {
    JsonField g = f["generate"];
    s.generate = Flags(g);
    RefuseFlags(g, {"--out", "--resume"});
    if (!g.Has("--count")) g.Fail("needs --count (how many scenes)");
    g["--count"].Int(1, 100000);
  }
  if (f.Has("folders")) {
    s.folders = Strings(f["folders"]);
    if (s.folders.empty()) f["folders"].Fail("is empty");
  }
  if (f.Has("datasets")) s.datasets = f["datasets"].String();
  return s;
}

}  // namespace

int SceneCount(const SceneSource& source) {
  if (!source.generate.is_null()) return source.generate.at("--count").get<int>();
  if (!source.folders.empty()) return int(source.folders.size());
  return int(dataset::ListDatasetFiles(source.datasets).size());
}

const SplitSpec& StudySpec::Split(const std::string& n) const {
  for (const auto& s : splits)
    if (s.name == n) return s;
  MJNAV_FAIL("study " << name << ": no split named '" << n << "'");
}

const AgentSpec& StudySpec::Agent(const std::string& n) const {
  for (const auto& a : agents)
    if (a.name == n) return a;
  MJNAV_FAIL("study " << name << ": no agent named '" << n << "'");
}

StudySpec ParseStudy(const Json& j, const std::string& file, const std::vector<agent::AgentEntry>& registry) {
  JsonField root(j, file);
  root.AllowOnly({"name", "description", "seed", "scenes", "render", "splits", "agents", "suites"});
  StudySpec s;
  s.name = PlainName(root["name"]);
  if (root.Has("description")) s.description = root["description"].String();
  if (root.Has("seed")) s.seed = root["seed"].UInt64();
  s.scenes = ParseScenes(root["scenes"]);
  if (root.Has("render")) {
    s.render = Flags(root["render"]);
    RefuseFlags(root["render"], {"--out", "--resume", "--shard"});
  }
  const int scenes = s.scenes.datasets.empty() ? SceneCount(s.scenes) : -1;  // datasets: counted when planned

  JsonField splits = root["splits"];
  if (splits.Size() == 0) splits.Fail("needs at least one split");
  std::set<std::string> names;
  for (size_t i = 0; i < splits.Size(); ++i) {
    JsonField f = splits[i];
    f.AllowOnly({"name", "train", "test", "targets_per_scene", "from"});
    SplitSpec sp;
    sp.name = PlainName(f["name"]);
    if (!names.insert(sp.name).second) f["name"].Fail("'" + sp.name + "' is the name of an earlier split");
    sp.train = f["train"].Int(1, 100000);
    if (f.Has("from")) {
      sp.from = f["from"].String();
      if (f.Has("test") || f.Has("targets_per_scene"))
        f.Fail("a split made from another keeps its test scenes and targets: give only name, from and train");
      auto base = std::find_if(s.splits.begin(), s.splits.end(), [&](const SplitSpec& b) { return b.name == sp.from; });
      if (base == s.splits.end()) f["from"].Fail("'" + sp.from + "' is not an earlier split");
      if (!base->from.empty()) f["from"].Fail("'" + sp.from + "' is itself made from another split");
      if (sp.train > base->train)
        f["train"].Fail(std::to_string(sp.train) + " training scenes, more than the " + std::to_string(base->train) +
                        " of split '" + sp.from + "'");
      sp.test = base->test;
      sp.targets_per_scene = base->targets_per_scene;
    } else {
      sp.test = f["test"].Int(1, 100000);
      if (f.Has("targets_per_scene")) sp.targets_per_scene = f["targets_per_scene"].Int(1, 100000);
      if (scenes >= 0 && sp.train + sp.test > scenes)
        f.Fail(std::to_string(sp.train) + " training + " + std::to_string(sp.test) + " test scenes, but the study has " +
               std::to_string(scenes) + " scenes");
    }
    s.splits.push_back(sp);
  }
  std::vector<std::string> split_names;
  for (const auto& sp : s.splits) split_names.push_back(sp.name);

  JsonField agents = root["agents"];
  for (size_t i = 0; i < agents.Size(); ++i) {
    JsonField f = agents[i];
    f.AllowOnly({"name", "agent", "seeds", "splits", "encoder", "start_from", "flags"});
    AgentSpec a;
    a.name = PlainName(f["name"]);
    if (a.name == "random" || a.name == "oracle" || !names.insert(a.name).second || a.name.empty())
      f["name"].Fail("'" + a.name + "' is empty, random, oracle or the name of a split or an earlier agent");
    a.agent = f["agent"].String();
    auto row = std::find_if(registry.begin(), registry.end(), [&](const agent::AgentEntry& e) { return e.name == a.agent; });
    if (row == registry.end()) {
      std::string known;
      for (const auto& e : registry) known += (known.empty() ? "" : ", ") + e.name;
      f["agent"].Fail("unknown agent '" + a.agent + "' (expected one of " + known + ")");
    }
    a.baseline = row->baseline;
    a.label_goals = row->goal == agent::GoalKind::kLabel;
    if (f.Has("seeds")) {
      a.seeds.clear();
      for (size_t k = 0; k < f["seeds"].Size(); ++k) a.seeds.push_back(f["seeds"][k].UInt64());
      if (a.seeds.empty()) f["seeds"].Fail("is empty");
      if (std::set<uint64_t>(a.seeds.begin(), a.seeds.end()).size() != a.seeds.size()) f["seeds"].Fail("has a seed twice");
    }
    a.splits = f.Has("splits") ? Strings(f["splits"]) : std::vector<std::string>{s.splits.front().name};
    for (size_t k = 0; k < a.splits.size(); ++k)
      if (!Contains(split_names, a.splits[k])) f["splits"][k].Fail("'" + a.splits[k] + "' is not a split of the study");
    if (f.Has("flags")) {
      a.flags = Flags(f["flags"]);
      RefuseFlags(f["flags"], {"--data", "--split", "--out", "--seed", "--resume", "--agent", "--encoder", "--start-from"});
    }
    // An earlier NeoNav agent of the same seeds and splits whose runs this one starts from.
    auto earlier_neonav = [&](const char* key, const std::string& what) {
      const std::string name = f[key].String();
      auto e = std::find_if(s.agents.begin(), s.agents.end(), [&](const AgentSpec& b) { return b.name == name; });
      if (e == s.agents.end()) f[key].Fail("'" + name + "' is not an earlier agent of the study");
      if (e->agent != "neonav") f[key].Fail("'" + name + "' is not a NeoNav agent (" + what + " comes from one)");
      for (uint64_t seed : a.seeds)
        if (std::find(e->seeds.begin(), e->seeds.end(), seed) == e->seeds.end())
          f[key].Fail("'" + name + "' has no run of seed " + std::to_string(seed));
      for (const auto& sp : a.splits)
        if (!Contains(e->splits, sp)) f[key].Fail("'" + name + "' is not trained on split '" + sp + "'");
      return name;
    };
    if (f.Has("encoder")) a.encoder = earlier_neonav("encoder", "the encoder");
    if (f.Has("start_from")) {
      if (a.agent != "neonav") f["start_from"].Fail("only a neonav agent starts from a NeoNav run's weights");
      if (!a.encoder.empty()) f["start_from"].Fail("give encoder or start_from, not both (start_from takes the encoder too)");
      a.start_from = earlier_neonav("start_from", "every weight");
    }
    s.agents.push_back(a);
  }

  JsonField suites = root["suites"];
  if (suites.Size() == 0) suites.Fail("needs at least one suite");
  for (size_t i = 0; i < suites.Size(); ++i) {
    JsonField f = suites[i];
    f.AllowOnly({"suite", "stop", "splits", "agents", "flags"});
    SuiteSpec u;
    u.suite = f["suite"].String();
    if (!Contains({"cross-scene", "cross-target", "reversed", "semantic"}, u.suite))
      f["suite"].Fail("unknown suite '" + u.suite + "' (expected cross-scene, cross-target, reversed or semantic)");
    if (f.Has("stop")) {
      u.stop = Strings(f["stop"]);
      if (u.stop.empty()) f["stop"].Fail("is empty");
      for (size_t k = 0; k < u.stop.size(); ++k)
        if (u.stop[k] != "on" && u.stop[k] != "off") f["stop"][k].Fail("'" + u.stop[k] + "' (expected on or off)");
    }
    u.splits = f.Has("splits") ? Strings(f["splits"]) : std::vector<std::string>{s.splits.front().name};
    for (size_t k = 0; k < u.splits.size(); ++k)
      if (!Contains(split_names, u.splits[k])) f["splits"][k].Fail("'" + u.splits[k] + "' is not a split of the study");
    u.agents = Strings(f["agents"]);
    if (u.agents.empty()) f["agents"].Fail("is empty");
    for (size_t k = 0; k < u.agents.size(); ++k) {
      const std::string& n = u.agents[k];
      if (n == "random" || n == "oracle") continue;
      auto a = std::find_if(s.agents.begin(), s.agents.end(), [&](const AgentSpec& b) { return b.name == n; });
      if (a == s.agents.end()) f["agents"][k].Fail("'" + n + "' is not an agent of the study (nor random or oracle)");
      const bool label_goals = a->label_goals;
      if (label_goals != (u.suite == "semantic"))
        f["agents"][k].Fail("'" + n + "' (" + a->agent + ") " +
                            (label_goals ? "takes category labels: only the semantic suite" : "takes target views: not the semantic suite"));
      for (const auto& sp : u.splits)
        if (!Contains(a->splits, sp)) f["agents"][k].Fail("'" + n + "' is not trained on split '" + sp + "'");
    }
    if (f.Has("flags")) {
      u.flags = Flags(f["flags"]);
      RefuseFlags(f["flags"], {"--data", "--split", "--out", "--seed", "--agent", "--suite", "--stop", "--scene-dir", "--tasks"});
    }
    s.suites.push_back(u);
  }
  return s;
}

StudySpec ReadStudy(const std::filesystem::path& file, const std::vector<agent::AgentEntry>& registry) {
  return ParseStudy(ReadJsonFile(file), file.string(), registry);
}

}  // namespace mjnav::study
