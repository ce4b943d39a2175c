#pragma once
// Task suites (DESIGN.md section 6): start states drawn so that a set share of the tasks is
// easy (geodesic / euclidean distance ratio in [1, 1.1]), by rejection with quotas, seeded.

#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "benchmark/split.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

struct SamplerParams {
  int tasks_per_group = 1000;
  double easy_share = 0.15;   ///< share of tasks with ratio in [1, easy_ratio]
  double easy_ratio = 1.1;
  int novel_targets = 40;     ///< cross-target: novel target views over all bins
  int semantic_steps = 5;     ///< semantic goals: starts lie further than this many actions
  GoalRegion region;          ///< view goals: starts lie outside it
  uint64_t seed = 0;
};

/// A goal to sample starts for: one target view, or (label >= 0) the views of a category.
struct Goal {
  int scene = 0;
  std::vector<int> views;
  int label = -1;  ///< index into SemanticCategories(); -1 for a view goal
};

/// Geodesic (m) over euclidean (m) distance from `start` to `target`'s position; 0 when they
/// share a node (no ratio).
double DistanceRatio(const dataset::Dataset& d, const std::vector<double>& geodesic_to_target, int start, int target);

/// `count` tasks towards goals drawn uniformly from `goals` and starts drawn uniformly from
/// the states outside the goal region that reach the goal from another node (for a semantic
/// goal: from further than `semantic_steps` actions), accepted while their kind (easy or not)
/// still has room in its quota. A task's target is the goal view nearest its start. Fails when a kind has no
/// candidate at all, saying how many of each kind it found.
std::vector<Task> SampleTasks(const std::vector<const dataset::Dataset*>& scenes, const std::vector<Goal>& goals,
                              int count, const std::string& group, const SamplerParams& params, Rng& rng);

/// The cross-scene suite: target-view candidates of the test scenes grouped by the paper's
/// five categories; `scene` indices refer to `split.test`, in order.
std::vector<Task> CrossSceneSuite(const std::vector<const dataset::Dataset*>& test_scenes,
                                  const SamplerParams& params);

/// Path reversal (paper section 4): the cross-scene tasks with start and target swapped, so
/// the agent must find its way back to where a task began.
std::vector<Task> ReversedSuite(const std::vector<const dataset::Dataset*>& test_scenes,
                                const SamplerParams& params);

/// The cross-target suite (paper section 4): novel target views of the training scenes (target-
/// view candidates that are not trained targets), binned by the fewest actions from the nearest
/// trained target of their scene; `params.novel_targets` of them spread evenly over the bins,
/// drawn at random. `trained[k]` are the trained target states of `train_scenes[k]`. Fails
/// naming a bin without novel targets and the distances it found.
std::vector<Task> CrossTargetSuite(const std::vector<const dataset::Dataset*>& train_scenes,
                                   const std::vector<std::vector<int>>& trained, const SamplerParams& params);

/// The trained-target suite, the memorisation case: does an agent reach the very target views
/// it was trained on? Goals are `trained[k]`, the trained target states of `train_scenes[k]`,
/// grouped by `categories[k][i]`, the category of trained[k][i] (sorted; "other" when empty);
/// starts drawn as for cross-scene. Not one of the paper's suites (docs/PROTOCOL.md).
std::vector<Task> TrainedTargetSuite(const std::vector<const dataset::Dataset*>& train_scenes,
                                     const std::vector<std::vector<int>>& trained,
                                     const std::vector<std::vector<std::string>>& categories,
                                     const SamplerParams& params);

/// Semantic-label goals (paper section 4): for each of SemanticCategories(), tasks in the test
/// scenes whose goal is any view of an object of that category; starts drawn uniformly from
/// the states further than `semantic_steps` actions from every view (no easy-share quota: the
/// nearest of several views is rarely straight ahead).
std::vector<Task> SemanticSuite(const std::vector<const dataset::Dataset*>& test_scenes, const SamplerParams& params);

/// The suites: cross-scene, cross-target, reversed, semantic, trained.
const std::vector<std::string>& SuiteNames();

/// The split's scenes a suite runs on: the training scenes for cross-target and trained, else the
/// test ones.
SplitPart ScenesOfSuite(const std::string& suite);

/// The paper's cross-scene categories.
const std::vector<std::string>& CrossSceneCategories();

/// The semantic-goal labels (DESIGN.md section 6), in one-hot order.
const std::vector<std::string>& SemanticCategories();
/// "Couch, Table, Refrigerator, Microwave, TV", for messages.
std::string SemanticCategoryList();

/// The cross-target bins, in actions from the nearest trained target: [2,3] ... [14,16].
const std::vector<std::pair<int, int>>& CrossTargetBins();
std::string BinName(const std::pair<int, int>& bin);

/// The tasks of `suite` (SuiteNames()) on the scenes of `split` it takes (ScenesOfSuite):
/// cross-target's start from the split's trained targets of each scene, trained's are them.
std::vector<Task> MakeSuite(const std::string& suite, const Split& split, const SplitScenes& scenes,
                            const SamplerParams& params);

}  // namespace mjnav::benchmark
