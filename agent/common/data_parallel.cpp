#include "agent/common/data_parallel.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"

#ifdef MJNAV_HAVE_GLOO
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>

#include "agent/common/rank_store_c10d.h"
#include "core/rank_store.h"
#include "core/ranks.h"
#endif

namespace mjnav::agent {

namespace {

/// Gradients are summed in flat buffers of at most this many elements (16 MB of floats).
constexpr int64_t kBucketElements = int64_t(4) << 20;

std::string Where(const RankInfo& r) {
  return "rank " + std::to_string(r.rank) + " of " + std::to_string(r.world);
}

}  // namespace

#ifdef MJNAV_HAVE_GLOO

bool HaveGloo() { return true; }

struct DataParallel::Group {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> gloo;
};

namespace {

std::vector<uint8_t> Bytes(const std::string& s) { return {s.begin(), s.end()}; }

/// Runs one collective to its end; a rank that died or hung becomes one clear error.
void Finish(const c10::intrusive_ptr<c10d::Work>& work, const RankInfo& r, const std::string& where) {
  try {
    work->wait();
  } catch (const std::exception& e) {
    std::string why = e.what();
    why = why.substr(0, why.find('\n'));
    MJNAV_FAIL(Where(r) << ": lost contact with the other ranks during " << where << " (" << why
                        << "): a rank died or hung; stopping. The run folder keeps the last finished epoch: "
                        << "start every rank again with --resume");
  }
}

}  // namespace

DataParallel::DataParallel(const RankInfo& ranks, const Json& config, std::chrono::seconds timeout)
    : ranks_(ranks), timeout_(timeout) {
  if (!ranks_.Distributed()) return;
  group_ = std::make_unique<Group>();
  const std::string endpoint = ranks_.master_addr + ":" + std::to_string(ranks_.master_port);
  // Our store, not c10d's TCPStore: served on MASTER_ADDR's interface only, the shared secret
  // before anything else, bounded records and a deadline on every wait (core/rank_store.h).
  const auto secret = RankSecretSource(RankSecretEnvironment(), ranks_.rank == 0);
  std::unique_ptr<RankStoreServer> server;
  if (ranks_.rank == 0) {
    try {
      server = std::make_unique<RankStoreServer>(ranks_.master_addr, ranks_.master_port, secret());
    } catch (const Error& e) {
      MJNAV_FAIL(Where(ranks_) << ": " << e.what() << "; is the port in use? Choose another with MASTER_PORT");
    }
  }
  std::unique_ptr<RankStoreClient> client;
  try {
    client = std::make_unique<RankStoreClient>(ranks_.master_addr, ranks_.master_port, secret, timeout_);
  } catch (const Error& e) {
    const std::string why = e.what();
    if (why.find("secret") != std::string::npos) MJNAV_FAIL(Where(ranks_) << ": " << why);
    MJNAV_FAIL(Where(ranks_) << ": no rank 0 answered at MASTER_ADDR:MASTER_PORT = " << endpoint << " within "
                             << timeout_.count() << " s (" << why << "); start rank 0 there, or fix MASTER_ADDR");
  }
  group_->store = c10::make_intrusive<RankStoreC10d>(std::move(server), std::move(client));
  // Every rank says what it runs; each checks the others against itself before any collective.
  const JoinRecord mine{ranks_.world, MJNAV_VERSION, config.dump()};
  group_->store->set("mjnav/join/" + std::to_string(ranks_.rank), Bytes(JoinRecordText(mine)));
  for (int r = 0; r < ranks_.world; ++r) {
    const std::string key = "mjnav/join/" + std::to_string(r);
    try {
      group_->store->wait({key}, timeout_);
    } catch (const std::exception&) {
      if (r == 0)
        MJNAV_FAIL(Where(ranks_) << ": rank 0 did not answer at MASTER_ADDR:MASTER_PORT = " << endpoint << " within "
                                 << timeout_.count() << " s; start rank 0 there, or fix MASTER_ADDR");
      MJNAV_FAIL(Where(ranks_) << ": rank " << r << " did not join within " << timeout_.count() << " s at "
                               << endpoint << " (every rank must be started, with the same WORLD_SIZE)");
    }
    const std::vector<uint8_t> raw = group_->store->get(key);
    // A peer's record is read like a file: bounded, typed and named.
    const JoinRecord theirs = ReadJoinRecord(std::string(raw.begin(), raw.end()),
                                             Where(ranks_) + ": rank " + std::to_string(r) + "'s join record");
    MJNAV_CHECK(theirs.world == ranks_.world,
                Where(ranks_) << ": rank " << r << " was started with a world size of " << theirs.world
                              << ", this rank with " << ranks_.world << " (WORLD_SIZE or SLURM_NTASKS must agree)");
    MJNAV_CHECK(theirs.software_version == std::string(MJNAV_VERSION),
                Where(ranks_) << ": rank " << r << " runs mjnav " << theirs.software_version << ", this rank "
                              << MJNAV_VERSION);
    const Json their_config = ParseJson(theirs.config, "rank " + std::to_string(r) + "'s configuration");
    const std::string diff = FirstMemberDifference(config, their_config);
    MJNAV_CHECK(diff.empty() && config == their_config,
                Where(ranks_) << ": rank " << r << " trains another configuration ("
                              << (diff.empty() ? "options differ" : diff) << "); start every rank with the same flags");
  }
  auto gloo_options = c10d::ProcessGroupGloo::Options::create(timeout_);
  gloo_options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
  try {
    group_->gloo = c10::make_intrusive<c10d::ProcessGroupGloo>(
        c10::make_intrusive<c10d::PrefixStore>("gloo", group_->store), ranks_.rank, ranks_.world, gloo_options);
  } catch (const std::exception& e) {
    std::string why = e.what();
    MJNAV_FAIL(Where(ranks_) << ": the ranks met at " << endpoint << " but could not connect to each other ("
                             << why.substr(0, why.find('\n')) << ")");
  }
  std::fprintf(stderr, "%s: joined the group at %s (%s)\n", Where(ranks_).c_str(), endpoint.c_str(),
               ranks_.source.c_str());
}

void DataParallel::Broadcast(const std::vector<torch::Tensor>& tensors, const std::string& where) {
  if (!group_) return;
  torch::NoGradGuard no_grad;
  for (const torch::Tensor& t : tensors) {
    std::vector<torch::Tensor> one = {t.is_contiguous() && t.device().is_cpu() ? t : t.contiguous().cpu()};
    Finish(group_->gloo->broadcast(one), ranks_, where);
    if (!one[0].is_same(t)) t.copy_(one[0]);
  }
}

void DataParallel::SumGradients(const std::vector<torch::Tensor>& params, const std::string& where, double scale) {
  if (!group_) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : params)
    if (p.grad().defined()) grads.push_back(p.grad());
  for (size_t begin = 0; begin < grads.size();) {
    size_t end = begin;
    int64_t elements = 0;
    while (end < grads.size() && (end == begin || elements + grads[end].numel() <= kBucketElements))
      elements += grads[end++].numel();
    std::vector<torch::Tensor> flat;
    for (size_t k = begin; k < end; ++k) flat.push_back(grads[k].reshape({-1}).to(torch::kCPU, torch::kFloat));
    std::vector<torch::Tensor> bucket = {torch::cat(flat)};
    Finish(group_->gloo->allreduce(bucket), ranks_, where);
    if (scale != 1.0) bucket[0].mul_(scale);
    int64_t offset = 0;
    for (size_t k = begin; k < end; ++k) {
      const int64_t n = grads[k].numel();
      grads[k].copy_(bucket[0].narrow(0, offset, n).view(grads[k].sizes()));
      offset += n;
    }
    begin = end;
  }
}

bool DataParallel::KeepInStep(const std::vector<torch::Tensor>& tensors, const std::string& where) {
  if (!group_) return true;
  torch::NoGradGuard no_grad;
  double fingerprint = 0;
  for (size_t k = 0; k < tensors.size(); ++k) {
    torch::Tensor x = tensors[k].detach().to(torch::kCPU, torch::kDouble);
    fingerprint += (x.sum().item<double>() + x.pow(2).sum().item<double>()) * double(k + 1);
  }
  std::vector<torch::Tensor> high = {torch::tensor({fingerprint}, torch::kDouble)};
  std::vector<torch::Tensor> low = {high[0].clone()};
  c10d::AllreduceOptions max, min;
  max.reduceOp = c10d::ReduceOp::MAX;
  min.reduceOp = c10d::ReduceOp::MIN;
  Finish(group_->gloo->allreduce(high, max), ranks_, where);
  Finish(group_->gloo->allreduce(low, min), ranks_, where);
  if (high[0].item<double>() == low[0].item<double>()) return true;
  if (leader())
    std::fprintf(stderr, "warning: at %s the ranks' weights differ (fingerprints %.17g to %.17g; CPUs that round "
                 "differently?): every rank takes rank 0's\n", where.c_str(), low[0].item<double>(),
                 high[0].item<double>());
  Broadcast(tensors, where);
  return false;
}

void DataParallel::Sum(torch::Tensor& values, const std::string& where) {
  if (!group_) return;
  std::vector<torch::Tensor> one = {values};
  Finish(group_->gloo->allreduce(one), ranks_, where);
}

#else  // no Gloo in this LibTorch

bool HaveGloo() { return false; }

struct DataParallel::Group {};

DataParallel::DataParallel(const RankInfo& ranks, const Json&, std::chrono::seconds timeout)
    : ranks_(ranks), timeout_(timeout) {
  MJNAV_CHECK(!ranks_.Distributed(),
              Where(ranks_) << " (" << ranks_.source << "): this mjnav was built without c10d's Gloo backend, so it "
                            << "trains on one rank only; install libgloo-dev and rebuild (docs/SCALING.md)");
}

void DataParallel::Broadcast(const std::vector<torch::Tensor>&, const std::string&) {}
void DataParallel::SumGradients(const std::vector<torch::Tensor>&, const std::string&, double) {}
bool DataParallel::KeepInStep(const std::vector<torch::Tensor>&, const std::string&) { return true; }
void DataParallel::Sum(torch::Tensor&, const std::string&) {}

#endif

DataParallel::~DataParallel() = default;

void DataParallel::BroadcastModules(const std::vector<const torch::nn::Module*>& modules, const std::string& where) {
  if (!ranks_.Distributed()) return;
  std::vector<torch::Tensor> state;
  for (const torch::nn::Module* module : modules) {
    for (const auto& t : module->parameters()) state.push_back(t);
    for (const auto& t : module->buffers()) state.push_back(t);
  }
  Broadcast(state, where);
}

void CheckResumedWorldSize(const Json& saved, const RankInfo& ranks, const std::string& file) {
  const int world = saved.value("world_size", 1);
  MJNAV_CHECK(world == ranks.world, file << ": option world_size: " << ranks.world << " here, " << world
                                         << " in the checkpoint (--resume continues the same run: start as many "
                                         << "ranks as it had)");
}

std::pair<int64_t, int64_t> DataParallel::Rows(int64_t rows) const {
  return {rows * ranks_.rank / ranks_.world, rows * (ranks_.rank + 1) / ranks_.world};
}

}  // namespace mjnav::agent
