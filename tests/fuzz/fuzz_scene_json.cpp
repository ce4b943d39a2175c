// scene.json (scenes::SceneSpec::FromJson): an accepted spec is written and read back the same.

#include "fuzz_support.h"
#include "scenes/scene_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using mjnav::scenes::SceneSpec;
  mjnav::fuzz::ReadOrRefuse([&] {
    const SceneSpec spec = SceneSpec::FromJson(mjnav::ParseJson(mjnav::fuzz::Text(data, size), "scene.json"),
                                               "scene.json");
    spec.Bounds();
    const std::string written = spec.ToJson().dump();
    const SceneSpec again = SceneSpec::FromJson(mjnav::ParseJson(written, "written.json"), "written.json");
    mjnav::fuzz::Require(again.ToJson().dump() == written, "scene.json reads back as written");
  });
  return 0;
}
