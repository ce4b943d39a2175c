#pragma once
// tasks.json: the episodes of a suite by scene name, state index and state name, with each
// scene's dataset hash, so anyone can run the same episodes (mjnav bench --tasks).

#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "core/json_io.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

Json TasksJson(const std::vector<Task>& tasks, const std::vector<std::string>& scene_names,
               const std::vector<const dataset::Dataset*>& scenes, const std::string& suite);

/// The suite a tasks.json was made for (cross-scene when it does not say).
std::string TasksFileSuite(const std::string& file);

/// Reads `file`; every scene must be one of `scene_names` with the same dataset hash and every
/// state in range, else the error names the file and the field.
std::vector<Task> ReadTasksFile(const std::string& file, const std::vector<std::string>& scene_names,
                                const std::vector<const dataset::Dataset*>& scenes);

}  // namespace mjnav::benchmark
