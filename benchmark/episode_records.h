#pragma once
// Finished episodes as JSON records that read back to the same EpisodeResult, bit for bit:
// how a bench shard hands its episodes to `mjnav bench merge` (docs/SCALING.md).

#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "core/json_io.h"

namespace mjnav::benchmark {

/// Everything of `e` but its task, which is named by its position in the suite.
Json EpisodeRecord(const EpisodeResult& e, size_t task_index);

/// Reads a record of EpisodeRecord back; the task comes from `tasks`, and every state and action
/// is checked against the task's scene (`scenes`), else the error names the field.
EpisodeResult ReadEpisodeRecord(const JsonField& record, const std::vector<Task>& tasks,
                                const std::vector<const dataset::Dataset*>& scenes, size_t* task_index);

}  // namespace mjnav::benchmark
