#pragma once
// core/rank_store as the c10d::Store that ProcessGroupGloo meets its peers through, instead of
// c10d's TCPStore (which listens on every interface and lets any peer in). Included by
// agent/data_parallel.cpp only: it holds torch's distributed headers.

#include <memory>

#include <torch/csrc/distributed/c10d/Store.hpp>

#include "core/rank_store.h"

namespace mjnav::agent {

class RankStoreC10d : public c10d::Store {
 public:
  /// Rank 0 serves the store (`server`, kept alive here) and every rank, rank 0 too, talks to
  /// it through `client`.
  RankStoreC10d(std::unique_ptr<RankStoreServer> server, std::unique_ptr<RankStoreClient> client);

  void set(const std::string& key, const std::vector<uint8_t>& value) override;
  std::vector<uint8_t> get(const std::string& key) override;
  int64_t add(const std::string& key, int64_t value) override;
  bool deleteKey(const std::string& key) override;
  bool check(const std::vector<std::string>& keys) override;
  int64_t getNumKeys() override;
  void wait(const std::vector<std::string>& keys) override;
  void wait(const std::vector<std::string>& keys, const std::chrono::milliseconds& timeout) override;
  void setTimeout(const std::chrono::milliseconds& timeout) override;

 private:
  std::unique_ptr<RankStoreServer> server_;
  std::unique_ptr<RankStoreClient> client_;
};

}  // namespace mjnav::agent
