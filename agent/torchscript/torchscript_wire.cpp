#include "agent/torchscript/torchscript_wire.h"

#include <cstring>

#include "core/fd_io.h"

namespace mjnav::agent::wire {

namespace {

using Clock = std::chrono::steady_clock;

void PutI32(std::string& out, int32_t v) { AppendU32(out, uint32_t(v)); }
int32_t GetI32(const char* p) { return int32_t(U32At(p)); }

/// ReadExactly (core/fd_io) with the words ReadFrame's callers test for.
bool ReadAll(int fd, char* out, size_t n, const Clock::time_point* deadline, std::string& why) {
  const FdEnd end = ReadExactly(fd, out, n, deadline, why);
  if (end == FdEnd::kTimedOut) why = "timed out";
  if (end == FdEnd::kClosed) why = "closed";
  return end == FdEnd::kDone;
}

}  // namespace

bool WriteFrame(int fd, uint8_t status, const std::string& body) {
  std::string frame;
  AppendU32(frame, uint32_t(body.size() + 1));
  frame += char(status);
  frame += body;
  std::string why;
  return WriteAll(fd, frame, nullptr, why) == FdEnd::kDone;
}

bool ReadFrame(int fd, size_t max_bytes, const Clock::time_point* deadline, uint8_t& status, std::string& body,
               std::string& why) {
  char head[4];
  if (!ReadAll(fd, head, 4, deadline, why)) return false;
  const uint32_t len = U32At(head);
  if (len == 0 || len > max_bytes + 1) return why = "a frame of " + std::to_string(len) + " bytes", false;
  std::string frame(len, '\0');
  if (!ReadAll(fd, frame.data(), len, deadline, why)) return false;
  status = uint8_t(frame[0]);
  body = frame.substr(1);
  return true;
}

std::string EncodeQueries(const std::vector<benchmark::PolicyQuery>& queries) {
  std::string out;
  for (const auto& q : queries)
    for (int v : {q.scene, q.state, q.target, q.prev_action, q.goal_label, q.episode, q.step}) PutI32(out, v);
  return out;
}

bool DecodeQueries(const std::string& body, std::vector<benchmark::PolicyQuery>& queries) {
  constexpr size_t kBytes = 7 * 4;
  if (body.size() % kBytes) return false;
  queries.clear();
  for (size_t at = 0; at < body.size(); at += kBytes) {
    const char* p = body.data() + at;
    benchmark::PolicyQuery q;
    q.scene = GetI32(p);
    q.state = GetI32(p + 4);
    q.target = GetI32(p + 8);
    q.prev_action = GetI32(p + 12);
    q.goal_label = GetI32(p + 16);
    q.episode = GetI32(p + 20);
    q.step = GetI32(p + 24);
    queries.push_back(q);
  }
  return true;
}

std::string EncodeAnswers(const std::vector<benchmark::ActionProbabilities>& answers) {
  std::string out(answers.size() * sizeof(benchmark::ActionProbabilities), '\0');
  if (!answers.empty()) std::memcpy(out.data(), answers.data(), out.size());
  return out;
}

bool DecodeAnswers(const std::string& body, size_t count, std::vector<benchmark::ActionProbabilities>& answers) {
  if (body.size() != count * sizeof(benchmark::ActionProbabilities)) return false;
  answers.resize(count);
  if (count) std::memcpy(answers.data(), body.data(), body.size());
  return true;
}

}  // namespace mjnav::agent::wire
