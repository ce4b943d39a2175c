#pragma once
// What bench and a TorchScript agent's process (agent/torchscript/torchscript_policy.h) say to each other
// over two pipes: frames of a 4-byte length, a status byte (0 done, 1 an error, whose text
// follows) and the body: the queries one way, the action probabilities the other. No torch.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "benchmark/policy.h"

namespace mjnav::agent::wire {

constexpr uint8_t kDone = 0, kFailed = 1;
/// The agent process's descriptors: queries in, answers out (its stdout is the module's prints).
constexpr int kQueryFd = 3, kAnswerFd = 4;
/// Longest error text relayed.
constexpr size_t kMaxErrorBytes = 4000;

/// Writes one frame; false when the other end is gone.
bool WriteFrame(int fd, uint8_t status, const std::string& body);

/// Reads one frame of at most `max_bytes` before `deadline` (none: wait as long as it takes);
/// false with `why` ("timed out", "closed", "a frame of N bytes") otherwise.
bool ReadFrame(int fd, size_t max_bytes, const std::chrono::steady_clock::time_point* deadline, uint8_t& status,
               std::string& body, std::string& why);

std::string EncodeQueries(const std::vector<benchmark::PolicyQuery>& queries);
/// False when `body` is not a whole number of queries.
bool DecodeQueries(const std::string& body, std::vector<benchmark::PolicyQuery>& queries);

std::string EncodeAnswers(const std::vector<benchmark::ActionProbabilities>& answers);
/// False unless `body` holds exactly `count` answers.
bool DecodeAnswers(const std::string& body, size_t count, std::vector<benchmark::ActionProbabilities>& answers);

}  // namespace mjnav::agent::wire
