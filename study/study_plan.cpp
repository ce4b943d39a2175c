#include "study/study_plan.h"

#include <algorithm>
#include <cctype>
#include <tuple>

#include "core/error.h"
#include "core/hash.h"
#include "dataset/dataset_folder.h"
#include "dataset/native_format.h"
#include "scenes/scene_folder.h"

namespace mjnav::study {

namespace fs = std::filesystem;

std::vector<std::string> FlagArgs(const Json& flags) {
  std::vector<std::string> args;
  for (const auto& item : flags.items()) {  // nlohmann's objects iterate in key order
    const Json& v = item.value();
    if (v.is_boolean()) {
      if (v.get<bool>()) args.push_back(item.key());
      continue;
    }
    args.push_back(item.key());
    args.push_back(v.is_string() ? v.get<std::string>() : v.dump());
  }
  return args;
}

namespace {

/// A name for folders: letters, digits, '-' and '_' kept, the rest '-'.
std::string Slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '-';
  return out;
}

class Planner {
 public:
  Planner(const StudySpec& spec, std::string base) : spec_(spec), base_(std::move(base)) {}

  Plan Make() {
    PlanScenes();
    for (const auto& sp : spec_.splits) PlanSplit(sp);
    for (const auto& a : spec_.agents)
      for (const auto& sp : a.splits)
        for (uint64_t seed : a.seeds) PlanTrain(a, sp, seed);
    for (const auto& u : spec_.suites)
      for (const auto& sp : u.splits)
        for (const auto& stop : u.stop) PlanBench(u, sp, stop);
    return std::move(plan_);
  }

 private:
  /// Adds a job: its key from its kind, arguments, extra inputs and the software version; its
  /// folder from the kind, name and key; "{DIR}" in the arguments becomes that folder.
  int Add(Job job, const std::string& name, const std::string& inputs = "") {
    ContentHash h;
    h.Add(std::string("mjnav ") + MJNAV_VERSION + "\n" + job.kind + "\n" + inputs + "\n");
    for (const auto& a : job.args) h.Add(a + "\n");
    h.Add(job.subset_of + "\n" + std::to_string(job.subset_train));
    job.key = h.Hex();
    job.dir = "jobs/" + job.kind + "-" + Slug(name) + "-" + job.key.substr(0, 10);
    for (auto& a : job.args)
      for (size_t p; (p = a.find("{DIR}")) != std::string::npos;) a.replace(p, 5, job.dir);
    plan_.jobs.push_back(job);
    return int(plan_.jobs.size()) - 1;
  }

  std::string Absolute(const std::string& path) const {
    fs::path p(path);
    return (p.is_absolute() ? p : fs::path(base_) / p).lexically_normal().string();
  }

  void PlanScenes() {
    const SceneSource& src = spec_.scenes;
    if (!src.datasets.empty()) {
      plan_.data_dir = Absolute(src.datasets);
      std::string fingerprint;
      for (const auto& [name, file] : dataset::ListDatasetFiles(plan_.data_dir))
        fingerprint += name + " " + dataset::DatasetReader(file).meta().scene_hash + "\n";
      MJNAV_CHECK(!fingerprint.empty(), "scenes.datasets: " << plan_.data_dir << " holds no dataset files");
      data_fingerprint_ = fingerprint;
      return;
    }
    Job render;
    render.kind = "render";
    render.label = "render the scenes";
    render.resumable = true;
    render.args = {"render"};
    std::string inputs;
    if (!src.generate.is_null()) {
      Job gen;
      gen.kind = "generate";
      gen.label = "generate " + std::to_string(SceneCount(src)) + " scenes";
      gen.resumable = true;
      gen.args = {"scenes", "generate", "--out", "{DIR}/scenes"};
      Json flags = src.generate;
      if (!flags.contains("--seed")) flags["--seed"] = spec_.seed;
      for (const auto& a : FlagArgs(flags)) gen.args.push_back(a);
      const int g = Add(gen, "scenes");
      plan_.scenes_dir = plan_.jobs[size_t(g)].dir + "/scenes";
      render.deps = {g};
      render.args.push_back("@scenes:" + plan_.scenes_dir);
    } else {
      for (const auto& f : src.folders) {
        const std::string dir = Absolute(f);
        MJNAV_CHECK(fs::exists(fs::path(dir) / scenes::kSceneJson), "scenes.folders: " << dir << ": no scene.json (not a scene folder)");
        render.args.push_back(dir);
        inputs += dir + " " + scenes::SceneFolderHash(dir) + "\n";
      }
      plan_.scenes_dir = fs::path(Absolute(src.folders.front())).parent_path().string();
    }
    render.args.push_back("--out");
    render.args.push_back("{DIR}/data");
    for (const auto& a : FlagArgs(spec_.render)) render.args.push_back(a);
    render_ = Add(render, "data", inputs);
    plan_.data_dir = plan_.jobs[size_t(render_)].dir + "/data";
  }

  std::vector<int> DataDeps() const { return render_ >= 0 ? std::vector<int>{render_} : std::vector<int>{}; }

  void PlanSplit(const SplitSpec& sp) {
    Job j;
    j.label = "split " + sp.name;
    if (sp.from.empty()) {
      j.kind = "split";
      j.args = {"split", "make", plan_.data_dir, "--train", std::to_string(sp.train), "--test", std::to_string(sp.test),
                "--targets-per-scene", std::to_string(sp.targets_per_scene), "--seed", std::to_string(spec_.seed),
                "--out", "{DIR}/split.json"};
      j.deps = DataDeps();
    } else {
      j.kind = "subset-split";
      j.label += " (the first " + std::to_string(sp.train) + " training scenes of " + sp.from + ")";
      const int base = split_job_.at(sp.from);
      j.subset_of = plan_.jobs[size_t(base)].dir + "/split.json";
      j.subset_train = sp.train;
      j.deps = {base};
    }
    split_job_[sp.name] = Add(j, sp.name, data_fingerprint_);
  }

  std::string SplitFile(const std::string& split) const { return plan_.jobs[size_t(split_job_.at(split))].dir + "/split.json"; }

  void PlanTrain(const AgentSpec& a, const std::string& split, uint64_t seed) {
    Job j;
    j.kind = "train";
    j.label = "train " + a.name + " seed " + std::to_string(seed) + " on " + split;
    j.resumable = true;
    j.args = {"train", "--agent", a.agent, "--data", plan_.data_dir, "--split", SplitFile(split),
              "--seed", std::to_string(seed), "--out", "{DIR}/run"};
    j.deps = DataDeps();
    j.deps.push_back(split_job_.at(split));
    for (const auto& [flag, from] : {std::pair<const char*, std::string>{"--encoder", a.encoder}, {"--start-from", a.start_from}})
      if (!from.empty()) {
        const int e = train_job_.at({from, split, seed});
        j.args.push_back(flag);
        j.args.push_back(plan_.jobs[size_t(e)].dir + "/run");
        j.deps.push_back(e);
      }
    for (const auto& f : FlagArgs(a.flags)) j.args.push_back(f);
    const int id = Add(j, a.name + "-s" + std::to_string(seed) + "-" + split, data_fingerprint_);
    train_job_[{a.name, split, seed}] = id;
    plan_.trains[a.name].push_back(id);
  }

  void PlanBench(const SuiteSpec& u, const std::string& split, const std::string& stop) {
    Job j;
    j.kind = "bench";
    j.label = "bench " + u.suite + " stop " + stop + " on " + split;
    j.args = {"bench", "--data", plan_.data_dir, "--split", SplitFile(split), "--suite", u.suite, "--stop", stop,
              "--seed", std::to_string(spec_.seed), "--out", "{DIR}/bench"};
    if (!plan_.scenes_dir.empty()) {
      j.args.push_back("--scene-dir");
      j.args.push_back(plan_.scenes_dir);
    }
    j.deps = DataDeps();
    j.deps.push_back(split_job_.at(split));
    for (const auto& name : u.agents) {
      j.args.push_back("--agent");
      if (name == "random" || name == "oracle") {
        j.args.push_back(name);
        continue;
      }
      const AgentSpec& a = spec_.Agent(name);
      std::string runs;
      for (uint64_t seed : a.seeds) {
        const int t = train_job_.at({name, split, seed});
        runs += (runs.empty() ? "" : ",") + plan_.jobs[size_t(t)].dir + "/run";
        j.deps.push_back(t);
      }
      j.args.push_back(a.agent + ":" + runs);
    }
    for (const auto& f : FlagArgs(u.flags)) j.args.push_back(f);
    const int id = Add(j, u.suite + "-stop-" + stop + "-" + split, data_fingerprint_);
    plan_.benches.push_back({id, u.suite, stop, split, spec_.Split(split).train, u.agents});
  }

  const StudySpec& spec_;
  std::string base_;
  Plan plan_;
  int render_ = -1;
  std::string data_fingerprint_;  ///< given datasets: their names and scene hashes
  std::map<std::string, int> split_job_;
  std::map<std::tuple<std::string, std::string, uint64_t>, int> train_job_;
};

}  // namespace

Plan MakePlan(const StudySpec& spec, const std::string& study_file_dir) {
  if (!spec.scenes.datasets.empty()) {
    // Given datasets are counted only now: a split may not ask for more scenes than they hold.
    const int n = SceneCount(SceneSource{Json(), {}, fs::path(study_file_dir).append(spec.scenes.datasets).string()});
    for (const auto& sp : spec.splits)
      MJNAV_CHECK(!sp.from.empty() || sp.train + sp.test <= n,
                  "splits: '" << sp.name << "': " << sp.train << " training + " << sp.test << " test scenes, but "
                              << spec.scenes.datasets << " holds " << n << " datasets");
  }
  return Planner(spec, study_file_dir).Make();
}

}  // namespace mjnav::study
