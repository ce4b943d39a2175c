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
#include "core/text_sinks.h"

namespace mjnav {

using namespace rank_store;

// The server; the client is in rank_store_client.cpp.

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

}  // namespace mjnav
