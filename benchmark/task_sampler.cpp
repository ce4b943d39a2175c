#include "benchmark/task_sampler.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "benchmark/scene_graph.h"
#include "core/error.h"

namespace mjnav::benchmark {

const std::vector<std::string>& CrossSceneCategories() {
  static const std::vector<std::string> c = {"Table", "Exit", "Couch", "Refrigerator", "Sink"};
  return c;
}

const std::vector<std::string>& SuiteNames() {
  static const std::vector<std::string> s = {"cross-scene", "cross-target", "reversed", "semantic", "trained"};
  return s;
}

SplitPart ScenesOfSuite(const std::string& suite) {
  return suite == "cross-target" || suite == "trained" ? SplitPart::kTrain : SplitPart::kTest;
}

const std::vector<std::string>& SemanticCategories() {
  static const std::vector<std::string> c = {"Couch", "Table", "Refrigerator", "Microwave", "TV"};
  return c;
}

std::string SemanticCategoryList() {
  std::string names;
  for (const auto& c : SemanticCategories()) names += (names.empty() ? "" : ", ") + c;
  return names;
}

const std::vector<std::pair<int, int>>& CrossTargetBins() {
  static const std::vector<std::pair<int, int>> bins = {{2, 3}, {4, 5}, {6, 7}, {11, 13}, {14, 16}};
  return bins;
}

std::string BinName(const std::pair<int, int>& bin) {
  return "[" + std::to_string(bin.first) + "," + std::to_string(bin.second) + "]";
}

double DistanceRatio(const dataset::Dataset& d, const std::vector<double>& geodesic, int start, int target) {
  double euclid = (d.node_position[d.node[start]] - d.node_position[d.node[target]]).norm();
  if (euclid <= 1e-9 || !std::isfinite(geodesic[d.node[start]])) return 0;
  return geodesic[d.node[start]] / euclid;
}

std::vector<Task> SampleTasks(const std::vector<const dataset::Dataset*>& scenes, const std::vector<Goal>& goals,
                              int count, const std::string& group, const SamplerParams& params, Rng& rng) {
  MJNAV_CHECK(!goals.empty(), group << ": no goals to sample tasks for");
  // Starts per goal (with the goal view nearest each), split into easy and hard by their ratio.
  struct Pools {
    std::vector<std::pair<int, int>> easy, hard;  // (start, target)
  };
  std::vector<Pools> pools(goals.size());
  std::map<std::tuple<int, std::vector<int>, int>, size_t> seen;
  size_t easy_total = 0, hard_total = 0;
  for (size_t k = 0; k < goals.size(); ++k) {
    const Goal& goal = goals[k];
    auto key = std::make_tuple(goal.scene, goal.views, goal.label);
    if (seen.count(key)) {
      pools[k] = pools[seen[key]];
      continue;
    }
    seen[key] = k;
    MJNAV_CHECK(!goal.views.empty(), group << ": a goal without views");
    const dataset::Dataset& d = *scenes[size_t(goal.scene)];
    std::vector<int> nearest;
    std::vector<int> steps = ActionsToAny(d, goal.views, &nearest);
    const int outside = goal.label >= 0 ? params.semantic_steps : 0;
    std::map<int, std::vector<double>> geodesic;  // per target view
    Pools& p = pools[k];
    for (int s = 0; s < d.num_states(); ++s) {
      if (steps[s] <= outside) continue;
      const int target = nearest[s];
      if (goal.label < 0 && params.region.Contains(d, s, target)) continue;
      auto it = geodesic.find(target);
      if (it == geodesic.end()) it = geodesic.emplace(target, GeodesicTo(d, d.node[target])).first;
      double r = DistanceRatio(d, it->second, s, target);
      if (r <= 0) continue;
      (r <= params.easy_ratio ? p.easy : p.hard).push_back({s, target});
    }
    easy_total += p.easy.size();
    hard_total += p.hard.size();
  }
  const int easy_quota = int(std::lround(params.easy_share * count));
  const int hard_quota = count - easy_quota;
  MJNAV_CHECK((easy_quota == 0 || easy_total > 0) && (hard_quota == 0 || hard_total > 0),
              group << ": found " << easy_total << " start states with a geodesic/euclidean ratio in [1, "
                    << params.easy_ratio << "] and " << hard_total << " above it over " << goals.size()
                    << " goals; the suite needs both kinds (" << easy_quota << " and " << hard_quota << " tasks)");
  std::vector<Task> tasks;
  int easy = 0, hard = 0;
  const int max_draws = 1000 * count + 1000;
  for (int draw = 0; draw < max_draws && int(tasks.size()) < count; ++draw) {
    const size_t g = size_t(UniformInt(rng, int(goals.size())));
    const Pools& p = pools[g];
    const size_t n = p.easy.size() + p.hard.size();
    if (n == 0) continue;
    size_t k = size_t(UniformInt(rng, int(n)));
    const bool is_easy = k < p.easy.size();
    if (is_easy ? easy >= easy_quota : hard >= hard_quota) continue;  // rejected: quota full
    auto [start, target] = is_easy ? p.easy[k] : p.hard[k - p.easy.size()];
    (is_easy ? easy : hard)++;
    tasks.push_back({goals[g].scene, start, target, group, goals[g].label});
  }
  MJNAV_CHECK(int(tasks.size()) == count, group << ": drew only " << tasks.size() << " of " << count
                                                << " tasks (" << easy << " easy, " << hard << " hard)");
  return tasks;
}

std::vector<Task> CrossSceneSuite(const std::vector<const dataset::Dataset*>& scenes, const SamplerParams& params) {
  std::vector<Task> all;
  for (size_t c = 0; c < CrossSceneCategories().size(); ++c) {
    const std::string& category = CrossSceneCategories()[c];
    std::vector<Goal> goals;
    for (size_t k = 0; k < scenes.size(); ++k)
      for (int view : dataset::CategoryViews(*scenes[k], category)) goals.push_back({int(k), {view}, -1});
    MJNAV_CHECK(!goals.empty(), "cross-scene: category " << category << ": no target-view candidates in the "
                                                         << scenes.size() << " test scenes");
    Rng rng = ChildRng(params.seed, 7000 + c);
    auto tasks = SampleTasks(scenes, goals, params.tasks_per_group, category, params, rng);
    all.insert(all.end(), tasks.begin(), tasks.end());
  }
  return all;
}

std::vector<Task> ReversedSuite(const std::vector<const dataset::Dataset*>& scenes, const SamplerParams& params) {
  std::vector<Task> tasks = CrossSceneSuite(scenes, params);
  for (Task& t : tasks) std::swap(t.start, t.target);
  return tasks;
}

std::vector<Task> CrossTargetSuite(const std::vector<const dataset::Dataset*>& scenes,
                                   const std::vector<std::vector<int>>& trained, const SamplerParams& params) {
  MJNAV_CHECK(scenes.size() == trained.size(), "cross-target: " << scenes.size() << " training scenes but "
                                                                << trained.size() << " lists of trained targets");
  const auto& bins = CrossTargetBins();
  std::vector<std::vector<std::pair<int, int>>> novel(bins.size());  // (scene, view) per bin
  int min_found = -1, max_found = -1;
  size_t candidates = 0;
  for (size_t k = 0; k < scenes.size(); ++k) {
    const dataset::Dataset& d = *scenes[k];
    std::set<int> views, trained_set(trained[k].begin(), trained[k].end());
    for (const auto& r : d.visibility)
      if (r.target_candidate && !trained_set.count(r.state)) views.insert(r.state);
    candidates += views.size();
    const std::vector<int> from_trained = ActionsFromAny(d, trained[k]);
    for (int v : views) {
      const int n = from_trained[v];
      if (n < 0) continue;
      min_found = min_found < 0 ? n : std::min(min_found, n);
      max_found = std::max(max_found, n);
      for (size_t b = 0; b < bins.size(); ++b)
        if (n >= bins[b].first && n <= bins[b].second) novel[b].push_back({int(k), v});
    }
  }
  const int per_bin = std::max(1, params.novel_targets / int(bins.size()));
  std::vector<Task> all;
  for (size_t b = 0; b < bins.size(); ++b) {
    MJNAV_CHECK(!novel[b].empty(), "cross-target: bin " << BinName(bins[b]) << ": no novel target view lies "
                                                        << bins[b].first << " to " << bins[b].second
                                                        << " actions from a trained target (" << candidates
                                                        << " novel candidates in " << scenes.size()
                                                        << " training scenes, "
                                                        << (min_found < 0 ? std::string("none reachable")
                                                                          : "at " + std::to_string(min_found) + " to " +
                                                                                std::to_string(max_found) + " actions")
                                                        << ")");
    Rng rng = ChildRng(params.seed, 8000 + b);
    std::vector<std::pair<int, int>> pool = novel[b];
    std::vector<Goal> goals;
    for (int i = 0; i < per_bin && !pool.empty(); ++i) {
      size_t pick = size_t(UniformInt(rng, int(pool.size())));
      goals.push_back({pool[pick].first, {pool[pick].second}, -1});
      pool.erase(pool.begin() + long(pick));
    }
    auto tasks = SampleTasks(scenes, goals, params.tasks_per_group, BinName(bins[b]), params, rng);
    all.insert(all.end(), tasks.begin(), tasks.end());
  }
  return all;
}

std::vector<Task> TrainedTargetSuite(const std::vector<const dataset::Dataset*>& scenes,
                                     const std::vector<std::vector<int>>& trained,
                                     const std::vector<std::vector<std::string>>& categories,
                                     const SamplerParams& params) {
  MJNAV_CHECK(scenes.size() == trained.size() && trained.size() == categories.size(),
              "trained: " << scenes.size() << " training scenes, " << trained.size() << " lists of trained targets, "
                          << categories.size() << " of their categories");
  std::map<std::string, std::vector<Goal>> by_category;
  for (size_t k = 0; k < scenes.size(); ++k) {
    MJNAV_CHECK(trained[k].size() == categories[k].size(),
                "trained: " << scenes[k]->scene << ": " << trained[k].size() << " trained targets, "
                            << categories[k].size() << " categories");
    for (size_t i = 0; i < trained[k].size(); ++i)
      by_category[categories[k][i].empty() ? "other" : categories[k][i]].push_back({int(k), {trained[k][i]}, -1});
  }
  MJNAV_CHECK(!by_category.empty(), "trained: the split has no trained targets in its " << scenes.size()
                                                                                          << " training scenes");
  std::vector<Task> all;
  uint64_t c = 0;
  for (const auto& [category, goals] : by_category) {
    Rng rng = ChildRng(params.seed, 10000 + c++);
    auto tasks = SampleTasks(scenes, goals, params.tasks_per_group, category, params, rng);
    all.insert(all.end(), tasks.begin(), tasks.end());
  }
  return all;
}

std::vector<Task> SemanticSuite(const std::vector<const dataset::Dataset*>& scenes, const SamplerParams& params) {
  std::vector<Task> all;
  for (size_t c = 0; c < SemanticCategories().size(); ++c) {
    const std::string& category = SemanticCategories()[c];
    std::vector<Goal> goals;
    for (size_t k = 0; k < scenes.size(); ++k) {
      std::vector<int> views = dataset::CategoryViews(*scenes[k], category);
      if (!views.empty()) goals.push_back({int(k), views, int(c)});
    }
    MJNAV_CHECK(!goals.empty(), "semantic: category " << category << ": no target-view candidates in the "
                                                      << scenes.size() << " test scenes");
    Rng rng = ChildRng(params.seed, 9000 + c);
    SamplerParams uniform = params;
    uniform.easy_share = 0;  // starts uniform over the states outside the region (as TD-Semantic)
    auto tasks = SampleTasks(scenes, goals, params.tasks_per_group, category, uniform, rng);
    all.insert(all.end(), tasks.begin(), tasks.end());
  }
  return all;
}

std::vector<Task> MakeSuite(const std::string& suite, const Split& split, const SplitScenes& scenes,
                            const SamplerParams& params) {
  if (suite == "reversed") return ReversedSuite(scenes.pointers(), params);
  if (suite == "semantic") return SemanticSuite(scenes.pointers(), params);
  if (suite == "cross-target" || suite == "trained") {
    std::vector<std::vector<int>> trained;
    std::vector<std::vector<std::string>> categories;
    for (const auto& name : scenes.names) {
      trained.emplace_back();
      categories.emplace_back();
      auto it = split.targets.find(name);
      if (it != split.targets.end())
        for (const auto& t : it->second) trained.back().push_back(t.state), categories.back().push_back(t.category);
    }
    if (suite == "trained") return TrainedTargetSuite(scenes.pointers(), trained, categories, params);
    return CrossTargetSuite(scenes.pointers(), trained, params);
  }
  return CrossSceneSuite(scenes.pointers(), params);
}

}  // namespace mjnav::benchmark
