#pragma once
// Whole records over a socket or a pipe, before a deadline: what the ranks' store
// (core/rank_store) and a TorchScript agent's pipes (agent/torchscript_wire) share. Lengths
// travel as 4-byte big-endian numbers.

#include <chrono>
#include <cstdint>
#include <string>

namespace mjnav {

/// How a read or a write ended.
enum class FdEnd { kDone, kTimedOut, kClosed, kFailed };

/// Reads exactly `n` bytes into `out` before `deadline` (nullptr: no deadline); on kFailed
/// `why` is the system's reason.
FdEnd ReadExactly(int fd, void* out, size_t n, const std::chrono::steady_clock::time_point* deadline,
                  std::string& why);

/// Writes all of `bytes` before `deadline` (nullptr: none); a socket whose peer is gone gives
/// kFailed, never SIGPIPE.
FdEnd WriteAll(int fd, const std::string& bytes, const std::chrono::steady_clock::time_point* deadline,
               std::string& why);

void AppendU32(std::string& out, uint32_t value);
uint32_t U32At(const void* bytes);

}  // namespace mjnav
