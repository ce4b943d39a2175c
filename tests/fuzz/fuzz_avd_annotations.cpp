// AVD annotations.json (dataset::ImportAvd) in a copy of the corpus fixtures' AVD scan (its
// image_structs.mat and instance map, without images): an accepted scan is a valid dataset.

#include "dataset/avd_format.h"
#include "fuzz_support.h"

namespace {

const std::filesystem::path& Scan() {
  static const std::filesystem::path scan = [] {
    const std::filesystem::path fixture = mjnav::fuzz::FixturesDir() / "avd";
    std::filesystem::path from = fixture;
    for (const auto& entry : std::filesystem::directory_iterator(fixture))
      if (entry.is_directory() && std::filesystem::exists(entry.path() / "annotations.json")) from = entry.path();
    const std::filesystem::path dir = mjnav::fuzz::ScratchDir("avd") / from.filename();
    std::filesystem::create_directories(dir);
    for (const auto& entry : std::filesystem::directory_iterator(from))
      if (entry.is_regular_file()) std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
    return dir;
  }();
  return scan;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& scan = Scan();
  mjnav::fuzz::WriteBytes(scan / "annotations.json", data, size);
  mjnav::fuzz::ReadOrRefuse([&] {
    const mjnav::dataset::Dataset d = mjnav::dataset::ImportAvd(scan, {});
    d.Validate("imported scan");
  });
  return 0;
}
