#pragma once
// The jobs of a study, in an order where every job comes after the jobs it reads: generate the
// scenes, render them, make the splits, train every (agent, split, seed), bench every (suite,
// split, stop). Each job is an `mjnav` command line (paths relative to the study folder) keyed
// by a hash of its inputs: its kind, its arguments, the keys of the jobs it reads (their folders
// carry them) and the software version. The same key means the same bytes, so a finished job
// is reused by any study that plans it again.

#include <map>
#include <string>
#include <vector>

#include "study/study_spec.h"

namespace mjnav::study {

struct Job {
  std::string kind;   ///< generate, render, split, subset-split, train, bench
  std::string label;  ///< for people: "train neonav seed 1 on main"
  std::string key;    ///< 16 hex digits
  std::string dir;    ///< relative to the study folder: jobs/<kind>-<name>-<key>
  /// The mjnav arguments. "@scenes:DIR" stands for every scene folder under DIR (a generate
  /// job's output, listed when the job runs).
  std::vector<std::string> args;
  std::vector<int> deps;  ///< indices of the jobs it reads
  bool resumable = false; ///< an interrupted attempt continues with --resume
  /// subset-split: the split file it is made from and how many training scenes it keeps.
  std::string subset_of;
  int subset_train = 0;
};

/// A bench job's place in the tables.
struct BenchJob {
  int job = 0;
  std::string suite;
  std::string stop;
  std::string split;
  int train_scenes = 0;
  std::vector<std::string> agents;  ///< the study's names of its agents (random, oracle or AgentSpec::name), in its order
};

struct Plan {
  std::vector<Job> jobs;
  std::string scenes_dir;  ///< relative to the study folder, or absolute for given folders; "" for datasets
  std::string data_dir;
  std::vector<BenchJob> benches;
  /// Training jobs per agent name, for the page's training curves.
  std::map<std::string, std::vector<int>> trains;
};

/// Plans the study. `study_file_dir` resolves the relative paths of given scene folders and
/// datasets; those inputs are fingerprinted (scene and dataset hashes) into the keys.
Plan MakePlan(const StudySpec& spec, const std::string& study_file_dir);

/// `mjnav` flags from a flags object: {"--size": 64, "--no-gen": true} -> --no-gen --size 64
/// (false leaves the flag out), in key order.
std::vector<std::string> FlagArgs(const Json& flags);

}  // namespace mjnav::study
