// AVD annotations.json (dataset::ImportAvd) in a copy of the corpus fixtures' AVD scan as AVD
// ships it (its image_structs.mat, cameras.txt and present_instance_names.txt, the root's
// instance_id_map.txt beside it; without images and without mjnav's own mjnav_scan.json, so the
// fuzzer reaches the reading of real scans): an accepted scan is a valid dataset.

#include "dataset/avd_format.h"
#include "fuzz_support.h"

namespace {

const std::filesystem::path& Scan() {
  static const std::filesystem::path scan = [] {
    const std::filesystem::path fixture = mjnav::fuzz::FixturesDir() / "avd";
    std::filesystem::path from = fixture;
    for (const auto& entry : std::filesystem::directory_iterator(fixture))
      if (entry.is_directory() && std::filesystem::exists(entry.path() / "annotations.json")) from = entry.path();
    const std::filesystem::path root = mjnav::fuzz::ScratchDir("avd"), dir = root / from.filename();
    std::filesystem::create_directories(dir);
    for (const auto& entry : std::filesystem::directory_iterator(from))
      if (entry.is_regular_file() && entry.path().filename() != "mjnav_scan.json")
        std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
    if (std::filesystem::exists(fixture / "instance_id_map.txt"))
      std::filesystem::copy_file(fixture / "instance_id_map.txt", root / "instance_id_map.txt",
                                 std::filesystem::copy_options::overwrite_existing);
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
