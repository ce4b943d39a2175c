#include "benchmark/split.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "dataset/dataset_folder.h"
#include "dataset/native_format.h"

namespace mjnav::benchmark {

namespace fs = std::filesystem;

Json Split::ToJson() const {
  Json j;
  j["format"] = "mjnav-split";
  j["seed"] = seed;
  j["train"] = train;
  j["test"] = test;
  j["scene_hash"] = scene_hash;
  Json t = Json::object();
  for (const auto& [scene, views] : targets) {
    Json list = Json::array();
    for (const auto& v : views)
      list.push_back({{"state", v.state}, {"object", v.object}, {"category", v.category}, {"name", v.name}});
    t[scene] = list;
  }
  j["targets"] = t;
  return j;
}

Split Split::FromJson(const Json& j, const std::string& file) {
  JsonField root(j, file);
  root.AllowOnly({"format", "seed", "train", "test", "scene_hash", "targets"});
  if (root["format"].String() != "mjnav-split") root["format"].Fail("expected \"mjnav-split\"");
  Split s;
  s.seed = root["seed"].UInt64();
  for (size_t i = 0; i < root["train"].Size(); ++i) s.train.push_back(root["train"][i].String());
  for (size_t i = 0; i < root["test"].Size(); ++i) s.test.push_back(root["test"][i].String());
  if (s.train.empty() && s.test.empty()) root["train"].Fail("no training and no test scenes");
  std::set<std::string> seen;
  for (const auto& scene : s.train)
    if (!seen.insert(scene).second) root["train"].Fail("scene '" + scene + "' listed twice");
  for (const auto& scene : s.test)
    if (!seen.insert(scene).second) root["test"].Fail("scene '" + scene + "' is also listed before");
  JsonField hashes = root["scene_hash"];
  for (const auto& scene : seen) s.scene_hash[scene] = hashes[scene].String();
  JsonField targets = root["targets"];
  for (const auto& scene : s.train) {
    JsonField list = targets[scene];
    for (size_t i = 0; i < list.Size(); ++i) {
      JsonField t = list[i];
      t.AllowOnly({"state", "object", "category", "name"});
      TargetView v;
      v.state = t["state"].Int(0, INT32_MAX);
      v.object = t["object"].Int(0, INT32_MAX);
      v.category = t["category"].String();
      v.name = t["name"].String();
      s.targets[scene].push_back(v);
    }
  }
  return s;
}

Split ReadSplit(const fs::path& file) { return Split::FromJson(ReadJsonFile(file), file.string()); }

Split ReadTrainingSplit(const fs::path& file) {
  Split split = ReadSplit(file);
  MJNAV_CHECK(!split.train.empty(), file.string() << ": no training scenes (a test-only split)");
  return split;
}

void WriteSplit(const fs::path& file, const Split& split) { WriteJsonFile(file, split.ToJson()); }

const std::vector<std::string>& TargetCategoryOrder() {
  static const std::vector<std::string> order = {
      "Table", "Exit", "Couch", "Refrigerator", "Sink", "Microwave", "TV", "Bed",
      "Chair", "Toilet", "Bathtub", "Cabinet", "Stove", "Desk", "Plant"};
  return order;
}

std::vector<TargetView> PickTargetViews(const dataset::Dataset& data, int count, Rng& rng) {
  std::map<int, std::string> category_of = data.ObjectCategories();
  // Candidates per category, per object, in file order (deterministic), then shuffled.
  std::map<std::string, std::map<int, std::vector<int>>> candidates;
  for (const auto& r : data.visibility)
    if (r.target_candidate && !category_of[r.object].empty())
      candidates[category_of[r.object]][r.object].push_back(r.state);
  std::vector<std::string> order;
  for (const auto& c : TargetCategoryOrder())
    if (candidates.count(c)) order.push_back(c);
  for (const auto& [c, unused] : candidates)
    if (std::find(order.begin(), order.end(), c) == order.end()) order.push_back(c);

  std::vector<TargetView> picked;
  std::set<int> used_states;
  std::map<std::string, std::set<int>> used_objects;
  bool progress = true;
  while (int(picked.size()) < count && progress) {
    progress = false;
    for (const auto& category : order) {
      if (int(picked.size()) >= count) break;
      auto& objects = candidates[category];
      // Objects of this category not used yet come first; then any.
      std::vector<int> fresh, any;
      for (const auto& [object, states] : objects) {
        bool free_state = std::any_of(states.begin(), states.end(), [&](int s) { return !used_states.count(s); });
        if (!free_state) continue;
        any.push_back(object);
        if (!used_objects[category].count(object)) fresh.push_back(object);
      }
      const std::vector<int>& pool = fresh.empty() ? any : fresh;
      if (pool.empty()) continue;
      int object = pool[UniformInt(rng, int(pool.size()))];
      std::vector<int> states;
      for (int s : objects[object])
        if (!used_states.count(s)) states.push_back(s);
      int state = states[UniformInt(rng, int(states.size()))];
      used_states.insert(state);
      used_objects[category].insert(object);
      picked.push_back({state, object, category, data.name[state]});
      progress = true;
    }
  }
  return picked;
}

Split MakeSplit(const fs::path& data_dir, const SplitParams& params) {
  MJNAV_CHECK(params.train >= 0, "--train: " << params.train << " is negative");
  MJNAV_CHECK(params.test >= 0, "--test: " << params.test << " is negative");
  MJNAV_CHECK(params.train + params.test >= 1, "--train 0 and --test 0: a split needs at least one scene");
  MJNAV_CHECK(params.targets_per_scene >= 1,
              "--targets-per-scene: " << params.targets_per_scene << " is not positive");
  auto files = dataset::ListDatasetFiles(data_dir);
  MJNAV_CHECK(int(files.size()) >= params.train + params.test,
              data_dir.string() << ": " << files.size() << " scenes, but --train " << params.train
                                << " and --test " << params.test << " ask for "
                                << params.train + params.test);
  std::vector<std::string> scenes;
  for (const auto& [scene, file] : files) scenes.push_back(scene);
  Rng rng = ChildRng(params.seed, 0);
  Shuffle(scenes, rng);
  Split split;
  split.seed = params.seed;
  split.train.assign(scenes.begin(), scenes.begin() + params.train);
  split.test.assign(scenes.begin() + params.train, scenes.begin() + params.train + params.test);
  std::sort(split.train.begin(), split.train.end());
  std::sort(split.test.begin(), split.test.end());
  for (const auto& scene : split.test)
    split.scene_hash[scene] = dataset::DatasetReader(files[scene]).meta().scene_hash;
  for (size_t k = 0; k < split.train.size(); ++k) {
    const std::string& scene = split.train[k];
    dataset::DatasetReader reader(files[scene]);
    split.scene_hash[scene] = reader.meta().scene_hash;
    Rng scene_rng = ChildRng(params.seed, 1 + k);
    auto views = PickTargetViews(reader.meta(), params.targets_per_scene, scene_rng);
    MJNAV_CHECK(!views.empty(), files[scene].string() << ": no target-view candidates ("
                                                      << (reader.meta().objects.empty()
                                                              ? "the scene has no objects: give an imported mesh "
                                                                "objects with scenes import --objects, a scan target "
                                                                "images with import-avd --targets"
                                                              : "render with semantic and depth")
                                                      << ")");
    split.targets[scene] = views;
  }
  return split;
}

namespace {

/// `scene` must be a file of `files` (checked by the caller) whose dataset `meta` has the
/// split's hash and holds every target state of the split.
void CheckScene(const Split& split, const std::string& split_file, const fs::path& data_dir,
                const std::string& scene, const dataset::Dataset& meta) {
  MJNAV_CHECK(meta.scene_hash == split.scene_hash.at(scene),
              split_file << ": scene '" << scene << "' has another hash in " << data_dir.string()
                         << " (the split was made for other data)");
  auto it = split.targets.find(scene);
  if (it == split.targets.end()) return;
  for (size_t i = 0; i < it->second.size(); ++i)
    MJNAV_CHECK(it->second[i].state < meta.num_states(),
                split_file << ": targets." << scene << "[" << i << "].state: " << it->second[i].state
                           << " is out of range (" << meta.num_states() << " states)");
}

void CheckPresent(const std::map<std::string, fs::path>& files, const std::string& split_file,
                  const fs::path& data_dir, const std::string& scene) {
  MJNAV_CHECK(files.count(scene), split_file << ": scene '" << scene << "' is not in " << data_dir.string());
}

}  // namespace

void CheckSplit(const Split& split, const std::string& split_file, const fs::path& data_dir) {
  auto files = dataset::ListDatasetFiles(data_dir);
  for (const auto* list : {&split.train, &split.test})
    for (const auto& scene : *list) {
      CheckPresent(files, split_file, data_dir, scene);
      CheckScene(split, split_file, data_dir, scene, dataset::DatasetReader(files[scene]).meta());
    }
}

std::vector<const dataset::Dataset*> SplitScenes::pointers() const {
  std::vector<const dataset::Dataset*> p;
  for (const auto& d : data) p.push_back(&d);
  return p;
}

SplitScenes LoadSplitScenes(const Split& split, const std::string& split_file, const fs::path& data_dir,
                            SplitPart part, bool with_views) {
  auto files = dataset::ListDatasetFiles(data_dir);
  const std::vector<std::string>& wanted = part == SplitPart::kTrain ? split.train : split.test;
  const std::vector<std::string>& other = part == SplitPart::kTrain ? split.test : split.train;
  // The checks of CheckSplit, reading each loaded scene's metadata only once.
  for (const auto& scene : other) {
    CheckPresent(files, split_file, data_dir, scene);
    CheckScene(split, split_file, data_dir, scene, dataset::DatasetReader(files[scene]).meta());
  }
  for (const auto& scene : wanted) CheckPresent(files, split_file, data_dir, scene);
  MJNAV_CHECK(!wanted.empty(), split_file << ": no " << (part == SplitPart::kTrain ? "training" : "test") << " scenes");
  SplitScenes t;
  for (const auto& scene : wanted) {
    t.names.push_back(scene);
    t.files.push_back(files[scene]);
    t.data.push_back(dataset::ReadDataset(files[scene], with_views));
    CheckScene(split, split_file, data_dir, scene, t.data.back());
  }
  return t;
}

SplitScenes LoadTestScenes(const Split& split, const std::string& split_file, const fs::path& data_dir) {
  return LoadSplitScenes(split, split_file, data_dir, SplitPart::kTest);
}

}  // namespace mjnav::benchmark
