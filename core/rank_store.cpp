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
#include "core/text_sinks.h"

namespace mjnav {

namespace {

using Clock = std::chrono::steady_clock;
using Bytes = std::vector<uint8_t>;

// Requests and their answers: a frame is a 4-byte big-endian length and that many bytes, the
// first of which is the operation (requests) or the status (answers: 0 done, 1 refused, with
// the reason); then fields, each a 4-byte length and its bytes.
enum Op : uint8_t { kHello = 1, kSet, kGet, kAdd, kCheck, kDelete, kNumKeys, kWait };
constexpr uint8_t kDone = 0, kRefused = 1;
constexpr size_t kMaxSecretBytes = 1024;
constexpr size_t kMaxFieldsPerRequest = 1024;  // keys of one check or wait

std::string Frame(uint8_t head, const std::vector<Bytes>& fields) {
  std::string body(1, char(head));
  for (const Bytes& f : fields) {
    AppendU32(body, uint32_t(f.size()));
    body.append(f.begin(), f.end());
  }
  std::string out;
  AppendU32(out, uint32_t(body.size()));
  return out + body;
}

Bytes ToBytes(const std::string& s) { return {s.begin(), s.end()}; }
std::string ToString(const Bytes& b) { return {b.begin(), b.end()}; }

Bytes Int64Bytes(int64_t v) {
  Bytes out(8);
  for (int k = 0; k < 8; ++k) out[size_t(k)] = uint8_t(uint64_t(v) >> (56 - 8 * k));
  return out;
}
int64_t BytesInt64(const Bytes& b) {
  uint64_t v = 0;
  for (uint8_t c : b) v = v << 8 | c;
  return int64_t(v);
}

/// The fields of a frame's body after its first byte; false when they do not add up.
bool ParseFields(const uint8_t* p, size_t n, std::vector<Bytes>& fields) {
  size_t at = 0;
  while (at < n) {
    if (n - at < 4 || fields.size() >= kMaxFieldsPerRequest) return false;
    const uint32_t len = U32At(p + at);
    at += 4;
    if (len > n - at) return false;
    fields.emplace_back(p + at, p + at + len);
    at += len;
  }
  return true;
}

bool SameSecret(const std::string& a, const std::string& b) {
  // Constant time in the secret's content: no timing tells how much of a guess was right.
  unsigned diff = unsigned(a.size() != b.size());
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i)
    diff |= unsigned(uint8_t(i < a.size() ? a[i] : 0) ^ uint8_t(i < b.size() ? b[i] : 0));
  return diff == 0;
}

void SetNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

std::string AddressText(const sockaddr* a, socklen_t len) {
  char host[NI_MAXHOST] = "?";
  ::getnameinfo(a, len, host, sizeof host, nullptr, 0, NI_NUMERICHOST);
  return host;
}

}  // namespace

// ---------------------------------------------------------------- server

struct RankStoreServer::State {
  struct Connection {
    int fd = -1;
    bool authenticated = false;
    Clock::time_point since;
    std::string in, out;
    // A get or wait that waits for keys: answered when they are all set.
    uint8_t parked = 0;
    std::vector<std::string> keys;
    bool closing = false;
  };

  std::string secret;
  RankStoreLimits limits;
  std::string bound;
  int port = 0;
  int listen_fd = -1;
  int wake[2] = {-1, -1};
  std::atomic<bool> stop{false};
  std::thread thread;
  std::map<std::string, Bytes> data;
  size_t total_bytes = 0;
  std::list<Connection> connections;

  void Refuse(Connection& c, const std::string& why, bool close) {
    c.out += Frame(kRefused, {ToBytes(why)});
    c.closing = c.closing || close;
  }

  bool AllSet(const std::vector<std::string>& keys) const {
    return std::all_of(keys.begin(), keys.end(), [&](const std::string& k) { return data.count(k) > 0; });
  }

  void AnswerParked(Connection& c) {
    if (!c.parked || !AllSet(c.keys)) return;
    c.out += c.parked == kGet ? Frame(kDone, {data.at(c.keys[0])}) : Frame(kDone, {});
    c.parked = 0;
    c.keys.clear();
  }

  void Handle(Connection& c, uint8_t op, std::vector<Bytes>& fields) {
    if (!c.authenticated) {
      if (op != kHello || fields.size() != 1 || !SameSecret(ToString(fields[0]), secret))
        return Refuse(c, "the secret is not this run's (MJNAV_DIST_SECRET or the run folder's .ranks.secret)", true);
      c.authenticated = true;
      c.out += Frame(kDone, {});
      return;
    }
    for (const Bytes& f : fields)
      if (f.size() > limits.max_key_bytes && !(op == kSet && &f == &fields.back()))
        return Refuse(c, "a key of " + std::to_string(f.size()) + " bytes, more than " +
                             std::to_string(limits.max_key_bytes), true);
    const auto key = [&](size_t k) { return ToString(fields[k]); };
    switch (op) {
      case kSet: {
        if (fields.size() != 2) return Refuse(c, "set takes a key and a value", true);
        const std::string k = key(0);
        const size_t old = data.count(k) ? k.size() + data[k].size() : 0;
        const size_t now = k.size() + fields[1].size();
        if ((!data.count(k) && data.size() >= limits.max_keys) || total_bytes - old + now > limits.max_total_bytes)
          return Refuse(c, "the store is full (" + std::to_string(limits.max_keys) + " keys, " +
                               std::to_string(limits.max_total_bytes >> 20) + " MiB)", true);
        total_bytes = total_bytes - old + now;
        data[k] = std::move(fields[1]);
        c.out += Frame(kDone, {});
        for (Connection& other : connections) AnswerParked(other);
        return;
      }
      case kGet:
      case kWait:
        if (fields.empty() || (op == kGet && fields.size() != 1)) return Refuse(c, "get takes one key", true);
        c.parked = op;
        for (size_t k = 0; k < fields.size(); ++k) c.keys.push_back(key(k));
        return AnswerParked(c);
      case kAdd: {
        if (fields.size() != 2 || fields[1].size() != 8) return Refuse(c, "add takes a key and 8 bytes", true);
        const std::string k = key(0);
        auto it = data.find(k);
        if (it == data.end() && (data.size() >= limits.max_keys || total_bytes + k.size() + 8 > limits.max_total_bytes))
          return Refuse(c, "the store is full", true);
        int64_t value = 0;
        if (it != data.end()) {
          const std::string text = ToString(it->second);
          char* end = nullptr;
          value = std::strtoll(text.c_str(), &end, 10);
          if (text.empty() || *end != '\0') return Refuse(c, "add: the value at the key is not a number", false);
          total_bytes -= k.size() + it->second.size();
        }
        value += BytesInt64(fields[1]);
        data[k] = ToBytes(std::to_string(value));  // as TCPStore keeps it: decimal text
        total_bytes += k.size() + data[k].size();
        c.out += Frame(kDone, {Int64Bytes(value)});
        for (Connection& other : connections) AnswerParked(other);
        return;
      }
      case kCheck: {
        std::vector<std::string> keys;
        for (size_t k = 0; k < fields.size(); ++k) keys.push_back(key(k));
        c.out += Frame(kDone, {Bytes(1, uint8_t(AllSet(keys)))});
        return;
      }
      case kDelete: {
        if (fields.size() != 1) return Refuse(c, "delete takes one key", true);
        auto it = data.find(key(0));
        const bool found = it != data.end();
        if (found) {
          total_bytes -= it->first.size() + it->second.size();
          data.erase(it);
        }
        c.out += Frame(kDone, {Bytes(1, uint8_t(found))});
        return;
      }
      case kNumKeys:
        c.out += Frame(kDone, {Int64Bytes(int64_t(data.size()))});
        return;
      default:
        return Refuse(c, "unknown request " + std::to_string(op), true);
    }
  }

  /// The largest frame a connection may send: small until it has proved the secret.
  size_t FrameLimit(const Connection& c) const {
    return c.authenticated ? 4 + 1 + 8 + limits.max_key_bytes + limits.max_value_bytes : 4 + 1 + 4 + kMaxSecretBytes;
  }

  /// Reads what arrived, never more than one frame's limit ahead of what is handled.
  void Read(Connection& c) {
    char buffer[65536];
    while (!c.closing && c.in.size() < FrameLimit(c) + 4) {
      const ssize_t n = ::recv(c.fd, buffer, std::min(sizeof buffer, FrameLimit(c) + 4 - c.in.size()), 0);
      if (n > 0) {
        c.in.append(buffer, size_t(n));
        continue;
      }
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        c.closing = true;  // the peer is gone: nothing to answer
        c.out.clear();
      }
      break;
    }
  }

  /// Handles one whole request at a time: the next waits until the answer is sent and nothing
  /// is parked, so no peer makes the server hold more than one answer for it.
  void Process(Connection& c) {
    while (!c.closing && c.out.empty() && !c.parked && c.in.size() >= 4) {
      const uint32_t len = U32At(reinterpret_cast<const uint8_t*>(c.in.data()));
      if (len == 0 || len > FrameLimit(c)) {
        Refuse(c, "a record of " + std::to_string(len) + " bytes, more than the " + std::to_string(FrameLimit(c)) +
                      " allowed" + (c.authenticated ? "" : " before the secret"), true);
        return;
      }
      if (c.in.size() < 4 + size_t(len)) return;  // the rest has not arrived yet
      std::vector<Bytes> fields;
      const auto* body = reinterpret_cast<const uint8_t*>(c.in.data()) + 4;
      if (!ParseFields(body + 1, len - 1, fields)) {
        Refuse(c, "a malformed record", true);
        return;
      }
      const uint8_t op = body[0];
      c.in.erase(0, 4 + size_t(len));
      Handle(c, op, fields);
    }
  }

  void Send(Connection& c) {
    while (!c.out.empty()) {
      const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
        c.closing = true;
        c.out.clear();
        return;
      }
      c.out.erase(0, size_t(n));
    }
  }

  void Serve() {
    while (!stop) {
      std::vector<pollfd> fds = {{listen_fd, POLLIN, 0}, {wake[0], POLLIN, 0}};
      for (const Connection& c : connections) {
        const bool more = c.in.size() < FrameLimit(c) + 4;  // else wait until the request is handled
        fds.push_back({c.fd, short((more ? POLLIN : 0) | (c.out.empty() ? 0 : POLLOUT)), 0});
      }
      ::poll(fds.data(), fds.size(), 100);
      if (stop) break;
      if (fds[0].revents & POLLIN) {
        const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd >= 0 && connections.size() >= limits.max_connections) {
          ::close(fd);
        } else if (fd >= 0) {
          int one = 1;
          ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
          connections.push_back({fd, false, Clock::now(), {}, {}, 0, {}, false});
        }
      }
      size_t k = 2;
      for (Connection& c : connections) {
        const short ev = k < fds.size() ? fds[k].revents : 0;  // a connection accepted now has none yet
        ++k;
        if (ev & (POLLIN | POLLHUP | POLLERR)) Read(c);
        if (!c.authenticated && Clock::now() - c.since > limits.hello_timeout) c.closing = true, c.out.clear();
        Process(c);
        Send(c);
      }
      for (Connection& c : connections) Send(c);  // answers a set released for connections before it
      for (auto it = connections.begin(); it != connections.end();) {
        if (it->closing && it->out.empty()) {
          ::close(it->fd);
          it = connections.erase(it);
        } else {
          ++it;
        }
      }
    }
    for (Connection& c : connections) ::close(c.fd);
  }
};

RankStoreServer::RankStoreServer(const std::string& address, int port, std::string secret, RankStoreLimits limits)
    : state_(std::make_unique<State>()) {
  MJNAV_CHECK(secret.size() >= kMinRankSecretBytes && secret.size() <= kMaxSecretBytes,
              "the ranks' shared secret has " << secret.size() << " bytes; it needs " << kMinRankSecretBytes << " to "
                                              << kMaxSecretBytes);
  state_->secret = std::move(secret);
  state_->limits = limits;
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int error = ::getaddrinfo(address.c_str(), std::to_string(port).c_str(), &hints, &found);
  MJNAV_CHECK(error == 0 && found, "MASTER_ADDR " << PrintableText(address) << ": cannot be resolved ("
                                                  << ::gai_strerror(error) << ")");
  std::unique_ptr<addrinfo, void (*)(addrinfo*)> owner(found, ::freeaddrinfo);
  std::string why = "no address";
  for (const addrinfo* a = found; a; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    // Only the interface of MASTER_ADDR: 127.0.0.1 is reachable from this machine alone.
    if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 && ::listen(fd, 128) == 0) {
      state_->listen_fd = fd;
      state_->bound = AddressText(a->ai_addr, a->ai_addrlen);
      break;
    }
    why = std::strerror(errno);
    ::close(fd);
  }
  MJNAV_CHECK(state_->listen_fd >= 0, "cannot serve the ranks' store at " << PrintableText(address) << ":" << port
                                                                          << " (" << why << ")");
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  ::getsockname(state_->listen_fd, reinterpret_cast<sockaddr*>(&bound), &len);
  state_->port = ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                                   : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  SetNonBlocking(state_->listen_fd);
  MJNAV_CHECK(::pipe2(state_->wake, O_CLOEXEC) == 0, "cannot start the ranks' store: " << std::strerror(errno));
  state_->thread = std::thread([s = state_.get()] { s->Serve(); });
}

RankStoreServer::~RankStoreServer() {
  state_->stop = true;
  if (::write(state_->wake[1], "x", 1) < 0) {
  }  // the poll's 100 ms ends it anyway
  state_->thread.join();
  ::close(state_->listen_fd);
  ::close(state_->wake[0]);
  ::close(state_->wake[1]);
}

const std::string& RankStoreServer::bound_address() const { return state_->bound; }
int RankStoreServer::port() const { return state_->port; }

// ---------------------------------------------------------------- client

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
