#pragma once
// Data-parallel training over c10d's ProcessGroupGloo (docs/SCALING.md). LibTorch has no C++
// DDP module, so this is the part of it mjnav needs: ranks meet through a TCPStore at rank 0,
// check that they train the same configuration, start from rank 0's weights, and sum their
// gradients (flattened into buckets) after every backward pass. Every rank forms the whole
// batch from the shared seed and takes its own rows of it, with its losses scaled by its share,
// so the summed gradient is the whole batch's: N ranks train as one with the same --batch.
// c10d stays in the .cpp: a LibTorch without Gloo builds, and refuses more than one rank.

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "core/json_io.h"
#include "core/ranks.h"

namespace mjnav::agent {

class DataParallel {
 public:
  /// One rank of one (no communication) when `ranks` is not distributed; else joins the group.
  /// `config` (the run's options) must be the same on every rank; `timeout` bounds joining and
  /// every collective, so an unreachable rank 0 or a hung rank ends in an error, not a hang.
  DataParallel(const RankInfo& ranks, const Json& config, std::chrono::seconds timeout);
  ~DataParallel();
  DataParallel(const DataParallel&) = delete;
  DataParallel& operator=(const DataParallel&) = delete;

  int rank() const { return ranks_.rank; }
  int world() const { return ranks_.world; }
  /// Rank 0 writes the run folder: checkpoints, logs, progress.
  bool leader() const { return ranks_.rank == 0; }
  const RankInfo& ranks() const { return ranks_; }

  /// This rank's rows [first, second) of a batch of `rows`: contiguous, sizes differing by at most one.
  std::pair<int64_t, int64_t> Rows(int64_t rows) const;

  /// Rank 0's values into `tensors` on every rank, in place (initial weights, buffers).
  void Broadcast(const std::vector<torch::Tensor>& tensors, const std::string& where);
  /// Rank 0's parameters and buffers of `modules` on every rank (the start of a training).
  void BroadcastModules(const std::vector<const torch::nn::Module*>& modules, const std::string& where);
  /// Each defined gradient of `params` summed over the ranks, times `scale`, in place
  /// (1 / world() averages them).
  void SumGradients(const std::vector<torch::Tensor>& params, const std::string& where, double scale = 1.0);
  /// Whether every rank holds the same `tensors` (a fingerprint's minimum and maximum over the
  /// ranks agree). Ranks on different CPUs may round differently; where they drift, rank 0's
  /// values are broadcast and a warning says so. Called by every rank before rank 0 saves.
  bool KeepInStep(const std::vector<torch::Tensor>& tensors, const std::string& where);
  /// `values` (a small CPU double tensor) summed over the ranks, in place.
  void Sum(torch::Tensor& values, const std::string& where);

 private:
  struct Group;
  RankInfo ranks_;
  std::chrono::seconds timeout_;
  std::unique_ptr<Group> group_;
};

/// A checkpoint's options (`saved`, read from `file`) must have been trained on as many ranks as
/// `ranks` has: the summation order depends on them, as on the thread count.
void CheckResumedWorldSize(const Json& saved, const RankInfo& ranks, const std::string& file);

/// Whether this LibTorch was built with c10d's Gloo backend (it decides whether WORLD_SIZE > 1 can run).
bool HaveGloo();

}  // namespace mjnav::agent
