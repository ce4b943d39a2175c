#include "core/isolated_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>
#include <thread>

#include "core/error.h"
#include "core/sanitizers.h"

namespace mjnav {

namespace {
constexpr int kOutOfMemoryStatus = 99;
}

std::string RunIsolated(const std::function<int()>& work, double seconds, size_t memory_bytes) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  MJNAV_CHECK(pid >= 0, "fork failed: " << std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // it dies with this process, even by kill -9
    // What the work prints is not wanted (under AddressSanitizer a library's crash would print
    // a report here); its end is what the parent reports.
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
    if (memory_bytes > 0 && !kUnderAddressSanitizer) {
      const rlimit cap = {rlim_t(memory_bytes), rlim_t(memory_bytes)};
      ::setrlimit(RLIMIT_AS, &cap);
    }
    int status = 1;
    try {
      status = work();
    } catch (const std::bad_alloc&) {
      status = kOutOfMemoryStatus;
    } catch (...) {
      status = 1;
    }
    std::fflush(nullptr);
    ::_exit(status);  // no destructors or atexit handlers of the parent's state
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int raw = 0;
  for (auto wait = std::chrono::milliseconds(1);; wait = std::min(wait * 2, std::chrono::milliseconds(50))) {
    const pid_t done = ::waitpid(pid, &raw, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return std::string("could not be waited for: ") + std::strerror(errno);
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &raw, 0);
      char text[64];
      std::snprintf(text, sizeof text, "did not finish within %g s", seconds);
      return text;
    }
    std::this_thread::sleep_for(wait);
  }
  if (WIFSIGNALED(raw)) {
    const int sig = WTERMSIG(raw);
    const char* name = sigabbrev_np(sig);
    return std::string("crashed (signal ") + (name ? std::string("SIG") + name : std::to_string(sig)) + ")";
  }
  const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 1;
  if (status == 0) return "";
  if (status == kOutOfMemoryStatus) return "ran out of memory";
  return "failed (exit status " + std::to_string(status) + ")";
}

}  // namespace mjnav
