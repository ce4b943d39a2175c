// split.json (benchmark::Split::FromJson): an accepted split reads back as written.

#include "benchmark/split.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using mjnav::benchmark::Split;
  mjnav::fuzz::ReadOrRefuse([&] {
    const Split split = Split::FromJson(mjnav::ParseJson(mjnav::fuzz::Text(data, size), "split.json"), "split.json");
    const std::string written = split.ToJson().dump();
    const Split again = Split::FromJson(mjnav::ParseJson(written, "written.json"), "written.json");
    mjnav::fuzz::Require(again.ToJson().dump() == written, "split.json reads back as written");
  });
  return 0;
}
