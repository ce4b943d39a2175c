#pragma once
// A study file (`mjnav study STUDY.json`): the paper's experiments as one description. Where the
// scenes come from (generated, scene folders or a dataset folder), how they are rendered, the
// splits (the main one and the smaller ones of the data-efficiency table), the agents (each with
// its flags, seeds and the splits it trains on) and the suites they are scored on. Plain structs
// read from JSON; every error names the file and the field ("paper.json: agents[3].agent: ...").

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "agent/agent_registry.h"
#include "core/json_io.h"

namespace mjnav::study {

struct SceneSource {
  /// `scenes generate` flags without the dashes ({"count": 20, "rooms": "3:5"}): generated.
  Json generate;
  /// Existing scene folders (rendered by the study) or a folder of datasets (used as they are).
  std::vector<std::string> folders;
  std::string datasets;
};

struct SplitSpec {
  std::string name;
  int train = 0;
  int test = 0;
  int targets_per_scene = 15;
  /// A split derived from another: its first `train` training scenes (and their targets) and
  /// the same test scenes, for the data-efficiency table. Empty: `mjnav split make`.
  std::string from;
};

struct AgentSpec {
  std::string name;    ///< the study's name for it ("neonav-nogen"), used by suites and encoder
  std::string agent;   ///< mjnav train --agent
  bool baseline = false;     ///< its registry row's: one of the paper's baselines
  bool label_goals = false;  ///< its registry row's: a category label as the goal
  std::vector<uint64_t> seeds = {0};
  std::vector<std::string> splits;  ///< the splits it trains on (default: the first)
  /// The agent of the study whose run (same seed, same split) gives its frozen encoder.
  std::string encoder;
  /// The NeoNav agent of the study whose finished run (same seed, same split) gives every weight
  /// this one starts from (mjnav train --start-from): a goal checker added to the same NeoNav.
  std::string start_from;
  /// More `mjnav train` flags: {"--schedule": "cpu", "--no-gen": true, "--views": 1}.
  Json flags = Json::object();
};

struct SuiteSpec {
  std::string suite;                ///< cross-scene, cross-target, reversed or semantic
  std::vector<std::string> stop = {"on", "off"};
  std::vector<std::string> splits;  ///< one bench per split (default: the first)
  std::vector<std::string> agents;  ///< names of the study's agents, or random / oracle
  Json flags = Json::object();      ///< more `mjnav bench` flags: {"--tasks-per-group": 200}
};

struct StudySpec {
  std::string name;
  std::string description;
  uint64_t seed = 0;  ///< scenes, splits and tasks; the agents' seeds are their own
  SceneSource scenes;
  Json render = Json::object();  ///< `mjnav render` flags: {"--size": 64}
  std::vector<SplitSpec> splits;
  std::vector<AgentSpec> agents;
  std::vector<SuiteSpec> suites;

  const SplitSpec& Split(const std::string& name) const;
  const AgentSpec& Agent(const std::string& name) const;
};

/// Reads and checks a study file: unknown fields, unknown agents, suites naming agents or
/// splits that do not exist, splits larger than the scenes, an encoder agent that is not
/// trained on the same splits with the same seeds: each refused naming the field.
/// `registry`: the agents `mjnav train --agent` takes (agent::Agents(), given by the caller so
/// that this library links no torch); each agent's goal kind and whether it is a baseline come
/// from its row.
StudySpec ReadStudy(const std::filesystem::path& file, const std::vector<agent::AgentEntry>& registry);
StudySpec ParseStudy(const Json& j, const std::string& file, const std::vector<agent::AgentEntry>& registry);

/// How many scenes the source gives (generate's count, the folders, the dataset files).
int SceneCount(const SceneSource& source);

}  // namespace mjnav::study
