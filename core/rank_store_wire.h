#pragma once
// The rank store's wire format (core/rank_store.h), shared by its server and its client: frames,
// fields, operations and the checks both sides make. Internal to core/.

#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/fd_io.h"
#include "core/text_sinks.h"

namespace mjnav::rank_store {

using Clock = std::chrono::steady_clock;
using Bytes = std::vector<uint8_t>;

// Requests and their answers: a frame is a 4-byte big-endian length and that many bytes, the
// first of which is the operation (requests) or the status (answers: 0 done, 1 refused, with
// the reason); then fields, each a 4-byte length and its bytes.
enum Op : uint8_t { kHello = 1, kSet, kGet, kAdd, kCheck, kDelete, kNumKeys, kWait };
inline constexpr uint8_t kDone = 0, kRefused = 1;
inline constexpr size_t kMaxSecretBytes = 1024;
inline constexpr size_t kMaxFieldsPerRequest = 1024;  // keys of one check or wait

inline std::string Frame(uint8_t head, const std::vector<Bytes>& fields) {
  std::string body(1, char(head));
  for (const Bytes& f : fields) {
    AppendU32(body, uint32_t(f.size()));
    body.append(f.begin(), f.end());
  }
  std::string out;
  AppendU32(out, uint32_t(body.size()));
  return out + body;
}

inline Bytes ToBytes(const std::string& s) { return {s.begin(), s.end()}; }
inline std::string ToString(const Bytes& b) { return {b.begin(), b.end()}; }

inline Bytes Int64Bytes(int64_t v) {
  Bytes out(8);
  for (int k = 0; k < 8; ++k) out[size_t(k)] = uint8_t(uint64_t(v) >> (56 - 8 * k));
  return out;
}
inline int64_t BytesInt64(const Bytes& b) {
  uint64_t v = 0;
  for (uint8_t c : b) v = v << 8 | c;
  return int64_t(v);
}

/// The fields of a frame's body after its first byte; false when they do not add up.
inline bool ParseFields(const uint8_t* p, size_t n, std::vector<Bytes>& fields) {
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

inline bool SameSecret(const std::string& a, const std::string& b) {
  // Constant time in the secret's content: no timing tells how much of a guess was right.
  unsigned diff = unsigned(a.size() != b.size());
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i)
    diff |= unsigned(uint8_t(i < a.size() ? a[i] : 0) ^ uint8_t(i < b.size() ? b[i] : 0));
  return diff == 0;
}

inline void SetNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

inline std::string AddressText(const sockaddr* a, socklen_t len) {
  char host[NI_MAXHOST] = "?";
  ::getnameinfo(a, len, host, sizeof host, nullptr, 0, NI_NUMERICHOST);
  return host;
}

}  // namespace mjnav::rank_store
