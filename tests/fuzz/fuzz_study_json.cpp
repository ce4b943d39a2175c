// Study files (study::ParseStudy): an accepted study names its study, splits and agents plainly
// (they become folder names, Slurm job names and table rows) and reads back the same.

#include "core/text_sinks.h"
#include "fuzz_support.h"
#include "study/study_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::vector<mjnav::agent::AgentEntry> kAgents = [] {
    std::vector<mjnav::agent::AgentEntry> rows;
    for (const char* name : {"neonav", "neonav-semantic", "td-a3c", "td-a3c-u", "gated-lstm-a3c", "i2a", "td-semantic"}) {
      rows.emplace_back();
      rows.back().name = name;
      rows.back().baseline = name[0] == 't' || name[0] == 'g' || name[0] == 'i';
      if (std::string(name).find("semantic") != std::string::npos) rows.back().goal = mjnav::agent::GoalKind::kLabel;
    }
    return rows;
  }();
  mjnav::fuzz::ReadOrRefuse([&] {
    const mjnav::Json j = mjnav::ParseJson(mjnav::fuzz::Text(data, size), "study.json");
    const auto spec = mjnav::study::ParseStudy(j, "study.json", kAgents);
    mjnav::fuzz::Require(mjnav::IsPlainName(spec.name), "the study's name is plain");
    for (const auto& s : spec.splits) mjnav::fuzz::Require(mjnav::IsPlainName(s.name), "split names are plain");
    for (const auto& a : spec.agents) mjnav::fuzz::Require(mjnav::IsPlainName(a.name), "agent names are plain");
    const auto again = mjnav::study::ParseStudy(j, "study.json", kAgents);
    mjnav::fuzz::Require(again.name == spec.name && again.agents.size() == spec.agents.size(), "it reads the same twice");
  });
  return 0;
}
