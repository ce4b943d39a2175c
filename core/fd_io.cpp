#include "core/fd_io.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace mjnav {

namespace {

using Clock = std::chrono::steady_clock;

/// Waits until `fd` is ready for `events`; false when the deadline passed first.
bool Ready(int fd, short events, const Clock::time_point* deadline) {
  while (true) {
    int wait = -1;
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return false;
      wait = int(std::min<long long>(left, 1 << 30));
    }
    pollfd p{fd, events, 0};
    const int ready = ::poll(&p, 1, wait);
    if (ready > 0) return true;
    if (ready == 0) return false;
    if (errno != EINTR) return true;  // the read or write says what is wrong
  }
}

}  // namespace

FdEnd ReadExactly(int fd, void* out, size_t n, const Clock::time_point* deadline, std::string& why) {
  auto* bytes = static_cast<char*>(out);
  for (size_t at = 0; at < n;) {
    if (!Ready(fd, POLLIN, deadline)) return FdEnd::kTimedOut;
    const ssize_t got = ::read(fd, bytes + at, n - at);
    if (got == 0) return FdEnd::kClosed;
    if (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      why = std::strerror(errno);
      return FdEnd::kFailed;
    }
    if (got > 0) at += size_t(got);
  }
  return FdEnd::kDone;
}

FdEnd WriteAll(int fd, const std::string& bytes, const Clock::time_point* deadline, std::string& why) {
  bool socket = true;
  for (size_t at = 0; at < bytes.size();) {
    if (!Ready(fd, POLLOUT, deadline)) return FdEnd::kTimedOut;
    ssize_t n = socket ? ::send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL) : -1;
    if (socket && n < 0 && errno == ENOTSOCK) socket = false;
    if (!socket) n = ::write(fd, bytes.data() + at, bytes.size() - at);
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      why = std::strerror(errno);
      return FdEnd::kFailed;
    }
    if (n > 0) at += size_t(n);
  }
  return FdEnd::kDone;
}

void AppendU32(std::string& out, uint32_t value) {
  for (int shift : {24, 16, 8, 0}) out += char((value >> shift) & 0xff);
}

uint32_t U32At(const void* bytes) {
  const auto* p = static_cast<const uint8_t*>(bytes);
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

}  // namespace mjnav
