#include "study/job_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <map>
#include <thread>

#include "benchmark/split.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "core/shell_words.h"
#include "scenes/scene_folder.h"

namespace mjnav::study {

namespace fs = std::filesystem;

namespace {

constexpr const char* kJobJson = "job.json";
constexpr const char* kJobLog = "log.txt";
constexpr const char* kFailedJson = "failed.json";

std::string Duration(double s) {
  char text[32];
  const long t = long(s + 0.5);
  if (t >= 3600)
    std::snprintf(text, sizeof text, "%ldh %02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(text, sizeof text, "%ldm %02lds", t / 60, t % 60);
  else
    std::snprintf(text, sizeof text, "%lds", t);
  return text;
}

/// The job's arguments with "@scenes:DIR" replaced by DIR's scene folders, in name order.
std::vector<std::string> ExpandArgs(const fs::path& study_dir, const Job& job) {
  std::vector<std::string> out;
  for (const auto& a : job.args) {
    if (a.rfind("@scenes:", 0) != 0) {
      out.push_back(a);
      continue;
    }
    const std::string dir = a.substr(8);
    std::vector<std::string> scenes;
    for (const auto& e : fs::directory_iterator(study_dir / dir))
      if (fs::exists(e.path() / scenes::kSceneJson)) scenes.push_back(dir + "/" + e.path().filename().string());
    std::sort(scenes.begin(), scenes.end());
    MJNAV_CHECK(!scenes.empty(), job.label << ": " << (study_dir / dir).string() << " holds no scene folders");
    out.insert(out.end(), scenes.begin(), scenes.end());
  }
  return out;
}

/// subset-split: the first `subset_train` training scenes of a split, their targets, the same
/// test scenes.
void WriteSubsetSplit(const fs::path& study_dir, const Job& job) {
  benchmark::Split split = benchmark::ReadSplit(study_dir / job.subset_of);
  MJNAV_CHECK(int(split.train.size()) >= job.subset_train,
              job.subset_of << ": " << split.train.size() << " training scenes, the subset needs " << job.subset_train);
  for (size_t k = size_t(job.subset_train); k < split.train.size(); ++k) {
    split.targets.erase(split.train[k]);
    split.scene_hash.erase(split.train[k]);
  }
  split.train.resize(size_t(job.subset_train));
  benchmark::WriteSplit(study_dir / job.dir / "split.json", split);
}

/// A done job's job.json (with its key); null when the job is not done.
Json DoneRecord(const fs::path& study_dir, const Job& job) {
  const fs::path file = study_dir / job.dir / kJobJson;
  if (!fs::exists(file)) return nullptr;
  try {
    Json j = ReadJsonFile(file);
    // Read typed: a job.json whose key or wall time is of another type is not done.
    const JsonField record(j, file.string());
    if (record["key"].String() != job.key) return nullptr;
    if (record.Has("wall_s")) record["wall_s"].NonNegativeNumber();
    return j;
  } catch (const Error&) {
    return nullptr;  // unreadable: not done
  }
}

class Runner {
 public:
  Runner(const Plan& plan, const RunOptions& o) : plan_(plan), o_(o), start_(std::chrono::steady_clock::now()) {}

  RunSummary Run() {
    const size_t n = plan_.jobs.size();
    state_.assign(n, kWaiting);
    for (size_t i = 0; i < n; ++i) {
      const Json done = DoneRecord(o_.study_dir, plan_.jobs[i]);
      if (done.is_null()) {
        if (!Mine(i)) state_[i] = kElsewhere;
        continue;
      }
      state_[i] = kDone;
      ++summary_.reused;
      Record(plan_.jobs[i], done.value("wall_s", 0.0));  // a number if present: DoneRecord checked it
    }
    if (summary_.reused)
      std::printf("study: %d of %zu jobs were done before and are reused\n", summary_.reused, n);
    std::string failure;
    while (true) {
      if (failure.empty()) failure = LookElsewhere();
      while (failure.empty() && int(running_.size()) < o_.parallel) {
        const int next = NextReady();
        if (next < 0) break;
        Start(next);
      }
      const int awaited = failure.empty() ? Awaited() : -1;
      if (running_.empty()) {
        if (awaited < 0) break;
        AnnounceWait(awaited);
        std::this_thread::sleep_for(kPoll);
        continue;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, awaited >= 0 ? WNOHANG : 0);
      if (pid == 0) {
        std::this_thread::sleep_for(kPoll);
        continue;
      }
      if (pid < 0) {
        if (errno == EINTR) continue;
        MJNAV_FAIL("study: waitpid failed: " << std::strerror(errno));
      }
      auto it = running_.find(pid);
      if (it == running_.end()) continue;
      const int i = it->second.job;
      const double wall = SecondsSince(it->second.start);
      running_.erase(it);
      const Job& job = plan_.jobs[size_t(i)];
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        Finish(i, wall);
        continue;
      }
      state_[size_t(i)] = kFailed;
      const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                : "killed by signal " + std::to_string(WTERMSIG(status));
      WriteJsonFile(o_.study_dir / job.dir / kFailedJson,
                    {{"key", job.key}, {"label", job.label}, {"failure", how}, {"by", Who()}});
      if (failure.empty())
        failure = job.label + " failed (" + how + "); its output is in " + (o_.study_dir / job.dir / kJobLog).string() +
                  "; fix the cause and run the study again with --resume";
    }
    MJNAV_CHECK(failure.empty(), "study: " << failure);
    for (size_t i = 0; i < n; ++i)
      MJNAV_CHECK(state_[i] == kDone || !Mine(i),
                  "study: " << plan_.jobs[i].label << " was not run (a job it reads failed)");
    summary_.wall_s = SecondsSince(start_);
    return summary_;
  }

 private:
  enum State { kWaiting, kRunning, kDone, kFailed, kElsewhere };
  struct Child {
    int job = 0;
    std::chrono::steady_clock::time_point start;
  };
  static constexpr std::chrono::milliseconds kPoll{250};

  bool Mine(size_t i) const { return o_.mine.empty() || o_.mine[i]; }
  std::string Who() const { return o_.shard_name.empty() ? "the study" : o_.shard_name; }

  int NextReady() const {
    for (size_t i = 0; i < plan_.jobs.size(); ++i) {
      if (state_[i] != kWaiting) continue;
      const auto& deps = plan_.jobs[i].deps;
      if (std::all_of(deps.begin(), deps.end(), [&](int d) { return state_[size_t(d)] == kDone; })) return int(i);
    }
    return -1;
  }

  /// The jobs other processes run: a done one becomes done here; one that failed (failed.json
  /// written since this process started: an older one is an earlier attempt's) fails this one.
  std::string LookElsewhere() {
    for (size_t i = 0; i < plan_.jobs.size(); ++i) {
      if (state_[i] != kElsewhere) continue;
      const Job& job = plan_.jobs[i];
      const Json done = DoneRecord(o_.study_dir, job);
      if (!done.is_null()) {
        state_[i] = kDone;
        Record(job, done.value("wall_s", 0.0));
        continue;
      }
      const fs::path failed = o_.study_dir / job.dir / kFailedJson;
      std::error_code ec;
      const auto when = fs::last_write_time(failed, ec);
      if (ec || when < started_on_disk_) continue;
      Json j;
      try {
        j = ReadJsonFile(failed);
      } catch (const Error&) {
        continue;  // not readable yet
      }
      std::string by, failure;
      try {
        const JsonField record(j, failed.string());
        if (record["key"].String() != job.key) continue;
        by = record["by"].String();
        failure = record["failure"].String();
      } catch (const Error&) {
        continue;  // not a failure record of this job
      }
      return job.label + " failed in " + by + " (" + failure + "); its output is in " +
             (o_.study_dir / job.dir / kJobLog).string() + "; fix the cause and run the study again with --resume";
    }
    return "";
  }

  /// A job another process runs that this one waits for (one that a job of ours reads, or with
  /// wait_for_all any), or -1.
  int Awaited() const {
    for (size_t i = 0; i < plan_.jobs.size(); ++i) {
      if (o_.wait_for_all && state_[i] == kElsewhere) return int(i);
      if (state_[i] != kWaiting) continue;
      for (int d : plan_.jobs[i].deps)
        if (state_[size_t(d)] == kElsewhere) return d;
    }
    return -1;
  }

  void AnnounceWait(int job) {
    if (job == announced_) return;
    announced_ = job;
    std::printf("study: %s waits for %s (another process runs it)\n", Who().c_str(),
                plan_.jobs[size_t(job)].label.c_str());
    std::fflush(stdout);
  }

  void Record(const Job& job, double wall) {
    seconds_[job.kind].push_back(wall);
    summary_.job_s += wall;
  }

  /// Seconds left: the mean time of finished jobs of each kind (of all jobs for a kind with none
  /// yet) for every job of ours not done.
  double EstimateLeft() const {
    std::vector<double> all;
    for (const auto& [k, v] : seconds_) all.insert(all.end(), v.begin(), v.end());
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return v.empty() ? 0.0 : s / v.size();
    };
    double left = 0;
    for (size_t i = 0; i < plan_.jobs.size(); ++i) {
      if (state_[i] == kDone || !Mine(i)) continue;
      auto it = seconds_.find(plan_.jobs[i].kind);
      left += it != seconds_.end() ? mean(it->second) : mean(all);
    }
    return left;
  }

  int DoneCount() const { return int(std::count(state_.begin(), state_.end(), kDone)); }

  void Start(int i) {
    const Job& job = plan_.jobs[size_t(i)];
    const fs::path dir = o_.study_dir / job.dir;
    CheckNoLinkBelow(o_.study_dir, dir);  // checked at the start too; a link made since is not followed either
    bool resuming = false;
    if (fs::exists(dir)) {
      resuming = o_.resume && job.resumable;
      if (!resuming) fs::remove_all(dir);
      fs::remove(dir / kFailedJson);
    }
    fs::create_directories(dir);
    state_[size_t(i)] = kRunning;
    const double left = EstimateLeft();
    std::printf("study: job %d/%zu (%d done) | %s spent%s | %s%s\n", DoneCount() + 1, plan_.jobs.size(), DoneCount(),
                Duration(SecondsSince(start_)).c_str(),
                seconds_.empty() ? "" : (", about " + Duration(left) + " left").c_str(), job.label.c_str(),
                resuming ? " (resuming)" : "");
    std::fflush(stdout);
    if (job.kind == "subset-split") {
      const auto t0 = std::chrono::steady_clock::now();
      WriteSubsetSplit(o_.study_dir, job);
      Finish(i, SecondsSince(t0));
      return;
    }
    std::vector<std::string> args = ExpandArgs(o_.study_dir, job);
    if (resuming) args.push_back("--resume");
    WriteFileAtomic(dir / "command.txt", "mjnav " + ShellCommand(args) + "\n");
    const std::string log = (dir / kJobLog).string();
    std::fflush(stderr);
    const pid_t pid = fork();
    MJNAV_CHECK(pid >= 0, "study: fork failed: " << std::strerror(errno));
    if (pid == 0) {
      // The child dies with the study (kill -9 included), so a resumed study never meets a job
      // still writing into its folder.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() == 1) _exit(127);
      if (chdir(o_.study_dir.c_str()) != 0) _exit(127);
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW, 0644);
      if (fd < 0) _exit(127);
      dup2(fd, STDOUT_FILENO);
      // One job at a time: its progress bars and errors on the terminal; several: all in the log.
      if (o_.parallel > 1) dup2(fd, STDERR_FILENO);
      close(fd);
      // A study's job is whole and one process: a study started inside a Slurm array task or
      // as a rank must not hand its jobs a shard or a rank (docs/SCALING.md).
      for (const char* name : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_MAX",
                               "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_STEP", "RANK", "WORLD_SIZE",
                               "SLURM_PROCID", "SLURM_NTASKS"})
        unsetenv(name);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(o_.executable.c_str()));
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(o_.executable.c_str(), argv.data());
      _exit(127);
    }
    running_[pid] = {i, std::chrono::steady_clock::now()};
  }

  void Finish(int i, double wall) {
    const Job& job = plan_.jobs[size_t(i)];
    Json record = {{"key", job.key}, {"kind", job.kind}, {"label", job.label}, {"wall_s", wall}};
    WriteJsonFile(o_.study_dir / job.dir / kJobJson, record);
    state_[size_t(i)] = kDone;
    ++summary_.ran;
    Record(job, wall);
    if (o_.parallel > 1) {
      std::printf("study: done %s (%s)\n", job.label.c_str(), Duration(wall).c_str());
      std::fflush(stdout);
    }
  }

  const Plan& plan_;
  RunOptions o_;
  std::chrono::steady_clock::time_point start_;
  std::vector<State> state_;
  std::map<pid_t, Child> running_;
  std::map<std::string, std::vector<double>> seconds_;
  RunSummary summary_;
  const fs::file_time_type started_on_disk_ = fs::file_time_type::clock::now();
  int announced_ = -1;
};

}  // namespace

void CheckStudyFolder(const fs::path& study_dir, const Plan& plan) {
  EnsureRealDir(study_dir / "jobs");
  for (const Job& job : plan.jobs) {
    CheckNoLinkBelow(study_dir, study_dir / job.dir);
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(study_dir / job.dir, ec);
    MJNAV_CHECK(st.type() == fs::file_type::not_found || st.type() == fs::file_type::directory,
                (study_dir / job.dir).string() << ": exists and is not a folder (a job's folder)");
  }
}

bool JobDone(const fs::path& study_dir, const Job& job) { return !DoneRecord(study_dir, job).is_null(); }

RunSummary RunJobs(const Plan& plan, const RunOptions& options) { return Runner(plan, options).Run(); }

}  // namespace mjnav::study
