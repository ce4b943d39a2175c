// The rank store's client (core/rank_store.h).

#include "core/rank_store.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <functional>
#include <list>
#include <map>
#include <thread>

#include "core/error.h"
#include "core/fd_io.h"
#include "core/rank_store_wire.h"

namespace mjnav {

using namespace rank_store;

namespace {

/// Connects to one of `address`'s addresses before `deadline`; -1 when none answers.
int ConnectBefore(const std::string& address, int port, Clock::time_point deadline, std::string& why) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int error = ::getaddrinfo(address.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (error != 0 || !found) {
    why = ::gai_strerror(error);
    return -1;
  }
  std::unique_ptr<addrinfo, void (*)(addrinfo*)> owner(found, ::freeaddrinfo);
  for (const addrinfo* a = found; a; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    SetNonBlocking(fd);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      int err = ETIMEDOUT;
      socklen_t len = sizeof err;
      if (left > 0 && ::poll(&p, 1, int(left)) == 1) ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      rc = err == 0 ? 0 : -1;
      errno = err;
    }
    if (rc == 0) {
      int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      return fd;
    }
    why = std::strerror(errno);
    ::close(fd);
  }
  return -1;
}

/// Sends all of `bytes` or reads exactly `n` bytes before `deadline` (core/fd_io); false with
/// `why` saying what the rank is told otherwise.
bool SendAll(int fd, const std::string& bytes, Clock::time_point deadline, std::string& why) {
  const FdEnd end = WriteAll(fd, bytes, &deadline, why);
  if (end == FdEnd::kTimedOut) why = "timed out sending";
  if (end == FdEnd::kClosed) why = "the store closed the connection";
  return end == FdEnd::kDone;
}

bool Receive(int fd, uint8_t* out, size_t n, Clock::time_point deadline, std::string& why) {
  const FdEnd end = ReadExactly(fd, out, n, &deadline, why);
  if (end == FdEnd::kTimedOut) why = "no answer in time";
  if (end == FdEnd::kClosed) why = "the store closed the connection";
  return end == FdEnd::kDone;
}

}  // namespace

RankStoreClient::RankStoreClient(const std::string& address, int port,
                                 const std::function<std::string()>& secret_source, std::chrono::milliseconds timeout,
                                 RankStoreLimits limits)
    : where_(PrintableText(address) + ":" + std::to_string(port)), timeout_(timeout), limits_(limits) {
  const auto deadline = Clock::now() + timeout;
  std::string why = "no answer";
  bool refused = false;
  while (true) {
    std::string connect_why;
    fd_ = ConnectBefore(address, port, deadline, connect_why);
    if (fd_ < 0 && !refused) why = connect_why;  // once refused, that is what the rank is told
    if (fd_ >= 0) {
      const std::string secret = secret_source();
      std::string answer_why;
      if (secret.size() > kMaxSecretBytes) MJNAV_FAIL("the ranks' shared secret has more than " << kMaxSecretBytes << " bytes");
      if (SendAll(fd_, Frame(kHello, {ToBytes(secret)}), deadline, answer_why)) {
        uint8_t head[5];
        if (Receive(fd_, head, 5, deadline, answer_why)) {
          if (head[4] == kDone && U32At(head) == 1) return;
          refused = true;
        }
      }
      why = refused ? "it refused this rank's secret" : answer_why;  // refused stays refused
      ::close(fd_);
      fd_ = -1;
    }
    if (Clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(refused ? 200 : 100));
  }
  MJNAV_FAIL("the ranks' store at " << where_ << " (MASTER_ADDR:MASTER_PORT): " << why << " within "
                                    << timeout.count() / 1000 << " s"
                                    << (refused ? " (every rank needs the same MJNAV_DIST_SECRET, or the same ~/.config/mjnav/ranks.secret)"
                                                : "; is rank 0 started there?"));
}

RankStoreClient::~RankStoreClient() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<uint8_t> RankStoreClient::Request(uint8_t op, const std::vector<Bytes>& fields,
                                              std::chrono::milliseconds timeout) {
  std::lock_guard<std::mutex> lock(mutex_);
  MJNAV_CHECK(fd_ >= 0, "the ranks' store at " << where_ << ": the connection was lost earlier");
  const auto deadline = Clock::now() + timeout;
  std::string why;
  uint8_t head[5];
  if (SendAll(fd_, Frame(op, fields), deadline, why) && Receive(fd_, head, 4, deadline, why)) {
    const uint32_t len = U32At(head);
    if (len == 0 || len > 4 + 1 + 8 + limits_.max_value_bytes) {
      why = "an answer of " + std::to_string(len) + " bytes";
    } else {
      std::vector<uint8_t> body(len);
      if (Receive(fd_, body.data(), len, deadline, why)) {
        std::vector<Bytes> out;
        if (!ParseFields(body.data() + 1, len - 1, out)) {
          why = "a malformed answer";
        } else if (body[0] == kRefused) {
          MJNAV_FAIL("the ranks' store at " << where_ << " refused a request: "
                                            << PrintableText(out.empty() ? "" : ToString(out[0])));
        } else {
          return out.empty() ? Bytes() : out[0];
        }
      }
    }
  }
  // A request left half done would mix its answer with the next one's: the connection ends.
  ::close(fd_);
  fd_ = -1;
  MJNAV_FAIL("the ranks' store at " << where_ << ": " << why << " (within " << timeout.count() / 1000 << " s)");
}

void RankStoreClient::Set(const std::string& key, const Bytes& value) {
  MJNAV_CHECK(value.size() <= limits_.max_value_bytes, "the ranks' store: a value of " << value.size() << " bytes");
  Request(kSet, {ToBytes(key), value}, timeout_);
}

Bytes RankStoreClient::Get(const std::string& key) { return Request(kGet, {ToBytes(key)}, timeout_); }

int64_t RankStoreClient::Add(const std::string& key, int64_t delta) {
  return BytesInt64(Request(kAdd, {ToBytes(key), Int64Bytes(delta)}, timeout_));
}

bool RankStoreClient::Check(const std::vector<std::string>& keys) {
  std::vector<Bytes> fields;
  for (const auto& k : keys) fields.push_back(ToBytes(k));
  const Bytes answer = Request(kCheck, fields, timeout_);
  return !answer.empty() && answer[0] != 0;
}

bool RankStoreClient::Delete(const std::string& key) {
  const Bytes answer = Request(kDelete, {ToBytes(key)}, timeout_);
  return !answer.empty() && answer[0] != 0;
}

int64_t RankStoreClient::NumKeys() { return BytesInt64(Request(kNumKeys, {}, timeout_)); }

void RankStoreClient::Wait(const std::vector<std::string>& keys, std::chrono::milliseconds timeout) {
  std::vector<Bytes> fields;
  for (const auto& k : keys) fields.push_back(ToBytes(k));
  Request(kWait, fields, timeout);
}

}  // namespace mjnav
