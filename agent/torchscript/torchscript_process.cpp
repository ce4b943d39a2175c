// A TorchScript agent in its own process (`mjnav torchscript-serve`): bench's side. The module is
// the user's code; a crash, a call that never returns or an allocation without bound ends that
// process, and bench stops with one line naming the module and the limit. No torch here.

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "agent/torchscript/torchscript_policy.h"
#include "agent/torchscript/torchscript_wire.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/text_sinks.h"

namespace mjnav::agent {

namespace {

using Clock = std::chrono::steady_clock;

class TorchScriptProcess : public benchmark::Policy {
 public:
  TorchScriptProcess(const std::filesystem::path& module, const std::vector<std::filesystem::path>& datasets,
                     const std::string& device, const TorchScriptLimits& limits)
      : file_(module.string()), limits_(limits) {
    MJNAV_CHECK(!limits.executable.empty(), file_ << ": no mjnav executable to run the agent in");
    MJNAV_CHECK(std::filesystem::is_regular_file(module), file_ << ": no such file (a TorchScript module, torch.jit.save)");
    int queries[2], answers[2];
    MJNAV_CHECK(::pipe2(queries, O_CLOEXEC) == 0 && ::pipe2(answers, O_CLOEXEC) == 0,
                file_ << ": cannot start the agent's process: " << std::strerror(errno));
    char memory[32];
    std::snprintf(memory, sizeof memory, "%g", limits.memory_gb);
    std::vector<std::string> args = {limits.executable, "torchscript-serve", "--device", device, "--memory-gb", memory,
                                     file_};
    for (const auto& d : datasets) args.push_back(d.string());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    pid_ = ::fork();
    MJNAV_CHECK(pid_ >= 0, file_ << ": cannot start the agent's process: " << std::strerror(errno));
    if (pid_ == 0) {
      // Only what is safe between fork and exec: its queries on 3, its answers on 4, and the
      // module's prints on stderr, never on bench's stdout.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a module looping forever dies with bench, even by kill -9
      const int q = ::fcntl(queries[0], F_DUPFD, 10), a = ::fcntl(answers[1], F_DUPFD, 10);
      if (q < 0 || a < 0 || ::dup2(q, wire::kQueryFd) < 0 || ::dup2(a, wire::kAnswerFd) < 0) ::_exit(127);
      ::close(q);
      ::close(a);
      ::dup2(STDERR_FILENO, STDOUT_FILENO);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(queries[0]);
    ::close(answers[1]);
    to_ = queries[1];
    from_ = answers[0];
    // Loading (the module and the datasets' views) has at least 10 minutes; every call after it
    // the call limit.
    const Json ready = Json::parse(Receive("loading it", 1 << 16, std::max(600.0, limits.call_seconds)), nullptr, false);
    MJNAV_CHECK(ready.is_object() && ready.contains("name") && ready.at("name").is_string() &&
                    ready.contains("stochastic") && ready.at("stochastic").is_boolean() && ready.contains("goal") &&
                    ready.at("goal").is_string() && ready.contains("contract") && ready.at("contract").is_string(),
                file_ << ": the agent's process answered something other than its attributes");
    name_ = ready.at("name").get<std::string>();
    stochastic_ = ready.at("stochastic").get<bool>();
    goal_ = ready.at("goal").get<std::string>();
    // What it runs under, where a module that sets nothing would otherwise run on defaults
    // nobody sees (the README's "Bring your own agent" has the contract).
    std::printf("%s: run as %s\n", PrintableText(file_).c_str(),
                PrintableText(ready.at("contract").get<std::string>().substr(0, 4000)).c_str());
    std::fflush(stdout);
    // One decision before any episode runs, so that a module breaking the contract (or the
    // limits) fails here, before bench writes anything.
    if (!datasets.empty()) {
      benchmark::PolicyQuery probe;
      probe.goal_label = goal_ == "label" ? 0 : -1;
      Act({probe});
    }
  }

  ~TorchScriptProcess() override { Stop(); }

  std::string name() const override { return name_; }
  bool stochastic() const override { return stochastic_; }
  bool semantic_goals() const override { return goal_ == "label"; }
  bool view_goals() const override { return goal_ == "view"; }

  std::vector<benchmark::ActionProbabilities> Act(const std::vector<benchmark::PolicyQuery>& queries) override {
    std::vector<benchmark::ActionProbabilities> out;
    if (queries.empty()) return out;
    MJNAV_CHECK(pid_ > 0, file_ << ": the agent's process has ended");
    if (!wire::WriteFrame(to_, wire::kDone, wire::EncodeQueries(queries))) Died("a call");
    const std::string body =
        Receive("a call", queries.size() * sizeof(benchmark::ActionProbabilities), limits_.call_seconds);
    MJNAV_CHECK(wire::DecodeAnswers(body, queries.size(), out), file_ << ": the agent's process answered "
                                                                      << body.size() << " bytes for "
                                                                      << queries.size() << " queries");
    for (const auto& p : out)
      for (float v : p) MJNAV_CHECK(std::isfinite(v) && v >= 0 && v <= 1, file_ << ": the agent's process answered a probability of " << v);
    return out;
  }

 private:
  /// The next answer, within the time limit; an error it reports, a timeout or its death fail.
  std::string Receive(const std::string& what, size_t max_bytes, double seconds) {
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    uint8_t status = 0;
    std::string body, why;
    if (!wire::ReadFrame(from_, std::max(max_bytes, wire::kMaxErrorBytes), &deadline, status, body, why)) {
      if (why == "timed out") {
        Stop();
        MJNAV_FAIL(file_ << ": " << what << " did not end within " << seconds
                         << " s (--agent-timeout); the module was stopped");
      }
      Died(what);
    }
    if (status != wire::kDone) {
      Stop();
      MJNAV_FAIL(PrintableText(body.substr(0, wire::kMaxErrorBytes)));
    }
    return body;
  }

  [[noreturn]] void Died(const std::string& what) {
    int raw = 0;
    const pid_t pid = pid_;
    ::close(to_);
    ::close(from_);
    to_ = from_ = -1;
    pid_ = -1;
    ::waitpid(pid, &raw, 0);
    const std::string how = WIFSIGNALED(raw) ? std::string("was killed by signal ") + std::to_string(WTERMSIG(raw))
                                             : "exited with status " + std::to_string(WEXITSTATUS(raw));
    MJNAV_FAIL(file_ << ": the agent's process " << how << " during " << what << " (a crash of the module, or "
                     << limits_.memory_gb << " GB of memory, --agent-memory-gb, not enough)");
  }

  void Stop() {
    if (to_ >= 0) ::close(to_);
    if (from_ >= 0) ::close(from_);
    to_ = from_ = -1;
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
  }

  std::string file_;
  TorchScriptLimits limits_;
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  std::string name_, goal_;
  bool stochastic_ = false;
};

}  // namespace

std::unique_ptr<benchmark::Policy> LoadTorchScriptPolicy(const std::filesystem::path& module_file,
                                                         const std::vector<std::filesystem::path>& dataset_files,
                                                         const std::string& device, const TorchScriptLimits& limits) {
  return std::make_unique<TorchScriptProcess>(module_file, dataset_files, device, limits);
}

}  // namespace mjnav::agent
