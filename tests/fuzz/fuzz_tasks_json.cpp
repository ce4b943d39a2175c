// tasks.json (benchmark::ReadTasksFile) against the corpus fixtures' datasets: every accepted
// task names a loaded scene and states in range.

#include <memory>
#include <vector>

#include "benchmark/tasks_file.h"
#include "dataset/native_format.h"
#include "fuzz_support.h"

namespace {

struct Scenes {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<mjnav::dataset::Dataset>> data;
  std::vector<const mjnav::dataset::Dataset*> pointers;
  std::filesystem::path file;
};

const Scenes& FixtureScenes() {
  static const Scenes scenes = [] {
    Scenes s;
    for (const auto& entry : std::filesystem::directory_iterator(mjnav::fuzz::FixturesDir() / "data")) {
      if (entry.path().extension() != ".h5") continue;
      s.data.push_back(std::make_unique<mjnav::dataset::Dataset>(mjnav::dataset::ReadDataset(entry.path(), false)));
    }
    std::sort(s.data.begin(), s.data.end(), [](const auto& a, const auto& b) { return a->scene < b->scene; });
    for (const auto& d : s.data) {
      s.names.push_back(d->scene);
      s.pointers.push_back(d.get());
    }
    s.file = mjnav::fuzz::ScratchDir("tasks") / "tasks.json";
    return s;
  }();
  return scenes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Scenes& scenes = FixtureScenes();
  mjnav::fuzz::WriteBytes(scenes.file, data, size);
  mjnav::fuzz::ReadOrRefuse([&] {
    mjnav::benchmark::TasksFileSuite(scenes.file.string());
    for (const auto& t : mjnav::benchmark::ReadTasksFile(scenes.file.string(), scenes.names, scenes.pointers)) {
      mjnav::fuzz::Require(t.scene >= 0 && size_t(t.scene) < scenes.pointers.size(), "a task's scene is loaded");
      const int states = scenes.pointers[size_t(t.scene)]->num_states();
      mjnav::fuzz::Require(t.start >= 0 && t.start < states && t.target >= 0 && t.target < states,
                           "a task's states are in range");
    }
  });
  return 0;
}
