// A rank's join record as another rank reads it (ReadJoinRecord): accepted records have a world
// size in range and a configuration object, and write back to a record that reads the same.

#include "core/ranks.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mjnav::fuzz::ReadOrRefuse([&] {
    const mjnav::JoinRecord r = mjnav::ReadJoinRecord(mjnav::fuzz::Text(data, size), "rank 1's join record");
    mjnav::fuzz::Require(r.world >= 1 && r.world <= 1000000, "the world size is in range");
    const mjnav::JoinRecord again = mjnav::ReadJoinRecord(mjnav::JoinRecordText(r), "written");
    mjnav::fuzz::Require(again.world == r.world && again.software_version == r.software_version &&
                             again.config == r.config,
                         "a record reads back as written");
  });
  return 0;
}
