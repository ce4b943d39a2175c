#include "agent/torchscript_wire.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mjnav::agent::wire {

namespace {

using Clock = std::chrono::steady_clock;

void PutI32(std::string& out, int32_t v) {
  for (int shift : {24, 16, 8, 0}) out += char((uint32_t(v) >> shift) & 0xff);
}
int32_t GetI32(const char* p) {
  const auto* u = reinterpret_cast<const uint8_t*>(p);
  return int32_t(uint32_t(u[0]) << 24 | uint32_t(u[1]) << 16 | uint32_t(u[2]) << 8 | u[3]);
}

bool ReadAll(int fd, char* out, size_t n, const Clock::time_point* deadline, std::string& why) {
  for (size_t at = 0; at < n;) {
    int wait = -1;
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return why = "timed out", false;
      wait = int(std::min<long long>(left, 1 << 30));
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, wait);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return why = "timed out", false;
    const ssize_t got = ::read(fd, out + at, n - at);
    if (got == 0) return why = "closed", false;
    if (got < 0 && errno != EINTR) return why = std::strerror(errno), false;
    if (got > 0) at += size_t(got);
  }
  return true;
}

}  // namespace

bool WriteFrame(int fd, uint8_t status, const std::string& body) {
  std::string frame;
  PutI32(frame, int32_t(body.size() + 1));
  frame += char(status);
  frame += body;
  for (size_t at = 0; at < frame.size();) {
    const ssize_t n = ::write(fd, frame.data() + at, frame.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += size_t(n);
  }
  return true;
}

bool ReadFrame(int fd, size_t max_bytes, const Clock::time_point* deadline, uint8_t& status, std::string& body,
               std::string& why) {
  char head[4];
  if (!ReadAll(fd, head, 4, deadline, why)) return false;
  const uint32_t len = uint32_t(GetI32(head));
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
