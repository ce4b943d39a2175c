#pragma once
// The key-value store the ranks of a data-parallel training meet at (what c10d's TCPStore does
// for torch.distributed, which listens on every interface and lets any peer in). Rank 0 serves
// it on MASTER_ADDR's interface only (loopback when that is loopback); every connection must
// first prove the run's shared secret, and until it has, it may send one small message and
// nothing else; every record has a bounded size, the store a bounded total, and every receive
// a deadline, so a peer that sends half a record or nothing at all cannot hold a rank past its
// timeout or make it allocate what the peer announces. No torch here: agent/ adapts it to
// c10d::Store for Gloo (docs/SCALING.md).

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace mjnav {

/// Limits of the store, each named in its error.
struct RankStoreLimits {
  size_t max_key_bytes = 1024;
  size_t max_value_bytes = size_t(16) << 20;  ///< one value (Gloo's addresses are bytes, the join record 1 MiB)
  size_t max_total_bytes = size_t(256) << 20;  ///< every key and value together
  size_t max_keys = 100000;
  size_t max_connections = 4096;
  /// A connection that has not proved the secret within this long is closed.
  std::chrono::milliseconds hello_timeout{5000};
};

/// Shortest shared secret accepted, bytes.
constexpr size_t kMinRankSecretBytes = 16;

/// Rank 0's server: a thread that serves the store until destroyed.
class RankStoreServer {
 public:
  /// Binds `address` (a host name or IP address, resolved; its interface only) at `port` and
  /// starts serving. Fails naming the address and the reason (port in use, no such host).
  RankStoreServer(const std::string& address, int port, std::string secret, RankStoreLimits limits = {});
  ~RankStoreServer();
  RankStoreServer(const RankStoreServer&) = delete;
  RankStoreServer& operator=(const RankStoreServer&) = delete;

  /// The address actually bound, for messages and tests ("127.0.0.1").
  const std::string& bound_address() const;
  int port() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// One rank's connection to the store; requests from several threads are served in turn.
class RankStoreClient {
 public:
  /// Connects to `address`:`port` and proves `secret`, retrying until `timeout` has passed (rank
  /// 0 may start later; `secret_source`, when given, is called again before each retry, so a
  /// secret file rank 0 rewrites is read anew). Fails naming the address when none answers or
  /// the secret is refused.
  RankStoreClient(const std::string& address, int port, const std::function<std::string()>& secret_source,
                  std::chrono::milliseconds timeout, RankStoreLimits limits = {});
  ~RankStoreClient();
  RankStoreClient(const RankStoreClient&) = delete;
  RankStoreClient& operator=(const RankStoreClient&) = delete;

  void Set(const std::string& key, const std::vector<uint8_t>& value);
  /// Waits up to the timeout for `key` to be set, then returns its value.
  std::vector<uint8_t> Get(const std::string& key);
  /// Adds `delta` to the integer at `key` (0 when unset) and returns the sum.
  int64_t Add(const std::string& key, int64_t delta);
  bool Check(const std::vector<std::string>& keys);
  bool Delete(const std::string& key);
  int64_t NumKeys();
  /// Waits until every key is set; fails after `timeout` naming the keys still missing.
  void Wait(const std::vector<std::string>& keys, std::chrono::milliseconds timeout);

  std::chrono::milliseconds timeout() const { return timeout_; }
  void set_timeout(std::chrono::milliseconds timeout) { timeout_ = timeout; }

 private:
  std::vector<uint8_t> Request(uint8_t op, const std::vector<std::vector<uint8_t>>& fields,
                               std::chrono::milliseconds timeout);

  int fd_ = -1;
  std::string where_;
  std::chrono::milliseconds timeout_;
  RankStoreLimits limits_;
  std::mutex mutex_;
};

}  // namespace mjnav
