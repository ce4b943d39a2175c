#pragma once
// A baseline run's training curves (the paper's supplement figure): success rate and SPL of
// the training episodes over the actor-critic updates, read from the run's log.csv.

#include <filesystem>
#include <vector>

#include "results/curves.h"

namespace mjnav::results {

/// Success rate and SPL (%) at each actor-critic update the log scored (rows of phase 2 with
/// episodes); fails naming the file and line on a missing column or a malformed number.
std::vector<Curve> ActorCriticTrainingCurves(const std::filesystem::path& log_csv);

/// NeoNav's training: the action accuracy (%) on the training batches, averaged per epoch, of
/// stage 1 and of stage 2 (x: epochs, stage 2 numbered after stage 1's); from its log.csv.
std::vector<Curve> NeoNavTrainingCurves(const std::filesystem::path& log_csv);

/// Writes `svg` (atomically) from `log_csv`; nothing when the log holds no actor-critic rows yet.
void WriteTrainingCurves(const std::filesystem::path& log_csv, const std::filesystem::path& svg,
                         const std::string& agent);
/// The same for a NeoNav run (NeoNavTrainingCurves); nothing when the log has no epoch yet.
void WriteNeoNavTrainingCurves(const std::filesystem::path& log_csv, const std::filesystem::path& svg,
                               const std::string& agent);

}  // namespace mjnav::results
