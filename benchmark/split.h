#pragma once
// A split of a dataset folder into training and test scenes, with the target views of each
// training scene (paper section 4: 15 per scene, each showing a target object). split.json.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/rng.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

struct TargetView {
  int state = 0;
  int object = 0;
  std::string category;
  std::string name;  ///< the state's name in the dataset (AVD image name for scans)
};

struct Split {
  uint64_t seed = 0;
  std::vector<std::string> train;
  std::vector<std::string> test;
  std::map<std::string, std::vector<TargetView>> targets;  ///< per training scene
  std::map<std::string, std::string> scene_hash;           ///< per scene, of its dataset

  Json ToJson() const;
  /// Reads what ToJson wrote; errors name `file` and the field.
  static Split FromJson(const Json& j, const std::string& file);
};

Split ReadSplit(const std::filesystem::path& file);
/// ReadSplit for training: fails naming `file` when it has no training scenes (a test-only split).
Split ReadTrainingSplit(const std::filesystem::path& file);
void WriteSplit(const std::filesystem::path& file, const Split& split);

/// The paper's five target categories first, then the rest of the scenes' categories.
const std::vector<std::string>& TargetCategoryOrder();

/// Target views of one scene: `count` target-view candidates spread over the categories
/// (round robin in TargetCategoryOrder, a new object of the category before a repeated one,
/// never the same state twice), drawn with `rng`. Fewer when the scene has fewer candidates.
std::vector<TargetView> PickTargetViews(const dataset::Dataset& data, int count, Rng& rng);

struct SplitParams {
  int train = 6;
  int test = 2;
  int targets_per_scene = 15;
  uint64_t seed = 0;
};

/// Picks `train` + `test` scenes of the dataset folder at random (seeded) and the target
/// views of the training scenes.
Split MakeSplit(const std::filesystem::path& data_dir, const SplitParams& params);

/// Checks that every scene of the split is in `data_dir` with the same hash and that every
/// target state is in range; the errors name the split file and the scene.
void CheckSplit(const Split& split, const std::string& split_file,
                const std::filesystem::path& data_dir);

/// The metadata (and, when asked, the views) of a split's training or test scenes, in split order.
struct SplitScenes {
  std::vector<std::string> names;
  std::vector<std::filesystem::path> files;
  std::vector<dataset::Dataset> data;
  std::vector<const dataset::Dataset*> pointers() const;
};

enum class SplitPart { kTrain, kTest };

/// CheckSplit, then reads the scenes of `part` (with their views when `with_views`); fails naming
/// the split when it has none.
SplitScenes LoadSplitScenes(const Split& split, const std::string& split_file,
                            const std::filesystem::path& data_dir, SplitPart part, bool with_views = false);
SplitScenes LoadTestScenes(const Split& split, const std::string& split_file,
                           const std::filesystem::path& data_dir);

}  // namespace mjnav::benchmark
