// Running a study (study/study_run.h).

#include "study/study_run.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "core/shard.h"
#include "core/shell_words.h"
#include "study/job_runner.h"
#include "study/slurm_submit.h"
#include "study/study_plan.h"
#include "study/study_report.h"
#include "study/study_spec.h"

namespace mjnav::study {

namespace fs = std::filesystem;

namespace {

/// --only-job: a number in --dry-run's list (1-based) or a job's key.
int FindJob(const Plan& plan, const std::string& text, const std::string& file) {
  for (size_t i = 0; i < plan.jobs.size(); ++i)
    if (plan.jobs[i].key == text || std::to_string(i + 1) == text) return int(i);
  MJNAV_FAIL("--only-job: '" << text << "' is neither a job number (1 to " << plan.jobs.size()
                             << ", as --dry-run lists them) nor the key of a job of " << file
                             << "'s plan (did the study file or its inputs change since the job was planned?)");
}

/// --slurm: the jobs not done, submitted as array jobs (or, with --dry-run, their scripts written).
void SubmitStudy(const StudyRunOptions& f, const StudySpec& spec, const Plan& plan, const fs::path& dir) {
  std::vector<bool> done(plan.jobs.size());
  for (size_t i = 0; i < plan.jobs.size(); ++i) done[i] = JobDone(dir, plan.jobs[i]);
  const std::vector<SlurmGroup> groups = GroupForSlurm(plan, done);
  SlurmOptions o;
  o.study_dir = dir;
  o.study_file = fs::absolute(f.file).string();
  o.executable = f.executable;
  o.study_name = spec.name;
  o.sbatch = SplitWords(f.sbatch);
  o.sbatch_train = SplitWords(f.sbatch_train);
  if (!f.dry_run) CheckNoneQueued(dir);
  const fs::path submit = WriteSlurmScripts(plan, groups, o);
  size_t jobs = 0;
  for (const auto& g : groups) jobs += g.jobs.size();
  std::printf("study %s: %zu of %zu jobs to run, in %zu array jobs and a report job; scripts in %s/\n",
              spec.name.c_str(), jobs, plan.jobs.size(), groups.size(), submit.parent_path().c_str());
  for (const auto& g : groups) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-16s %zu %-4s", g.name.c_str(), g.jobs.size(), g.jobs.size() == 1 ? "job" : "jobs");
    std::string text = line;
    for (int a : g.after) text += (a == g.after.front() ? " after " : ", ") + groups[size_t(a)].name;
    std::printf("%s\n", text.substr(0, text.find_last_not_of(' ') + 1).c_str());
  }
  if (f.dry_run) {
    std::printf("not submitted (--dry-run); submit them with: bash %s\n", submit.c_str());
    return;
  }
  const std::vector<SlurmJob> submitted = Submit(dir, submit);
  for (const auto& j : submitted) std::printf("submitted %s as Slurm job %s\n", j.group.c_str(), j.id.c_str());
  std::printf("study %s: the report job writes %s/tables.md, summary.json and study.md when every job is done; "
              "the jobs' output is in %s/logs/\n",
              spec.name.c_str(), f.out.c_str(), submit.parent_path().c_str());
}

}  // namespace

void RunStudy(const StudyRunOptions& f) {
  const auto started = std::chrono::steady_clock::now();
  MJNAV_CHECK(fs::is_regular_file(f.file), f.file << ": no such study file");
  const StudySpec spec = ReadStudy(f.file, f.agents);
  const Plan plan = MakePlan(spec, fs::absolute(f.file).parent_path().string());
  if (f.dry_run && !f.slurm) {
    for (size_t i = 0; i < plan.jobs.size(); ++i) {
      const Job& j = plan.jobs[i];
      std::printf("%3zu  %-60s %s%s\n", i + 1, j.label.c_str(), j.dir.c_str(),
                  !f.out.empty() && JobDone(f.out, j) ? "  (done)" : "");
    }
    return;
  }
  // One job (what --slurm's array tasks run), a shard of the plan, or all of it.
  const int only = f.only_job.empty() ? -1 : FindJob(plan, f.only_job, f.file);
  if (only >= 0)
    for (int d : plan.jobs[size_t(only)].deps)
      MJNAV_CHECK(JobDone(f.out, plan.jobs[size_t(d)]),
                  "--only-job " << f.only_job << ": " << plan.jobs[size_t(only)].label << " reads "
                                << plan.jobs[size_t(d)].label << " (" << plan.jobs[size_t(d)].dir
                                << "), which is not done in " << f.out << "; run that job first");
  const Shard shard = only >= 0 || f.slurm ? Shard() : ResolveShard(f.shard, SlurmArrayEnvironment());
  OutputDir out(f.out, "--out");
  out.Keep();
  const fs::path dir = fs::absolute(f.out);
  CheckStudyFolder(dir, plan);
  WriteFileAtomic(dir / "study.json", ReadFile(f.file));
  Json jobs = Json::array();
  for (const auto& j : plan.jobs)
    jobs.push_back({{"label", j.label}, {"kind", j.kind}, {"key", j.key}, {"dir", j.dir}, {"args", j.args}, {"deps", j.deps}});
  WriteJsonFile(dir / "plan.json", {{"study", spec.name}, {"jobs", jobs}});
  if (f.slurm) {
    SubmitStudy(f, spec, plan, dir);
    return;
  }
  RunOptions o;
  o.study_dir = dir;
  o.executable = f.executable;
  o.parallel = f.jobs;
  o.resume = f.resume;
  if (only >= 0) {
    o.mine.assign(plan.jobs.size(), false);
    o.mine[size_t(only)] = true;
    o.shard_name = "job " + std::to_string(only + 1);
    std::printf("study %s: job %d of %zu (%s) in %s\n", spec.name.c_str(), only + 1, plan.jobs.size(),
                plan.jobs[size_t(only)].label.c_str(), dir.c_str());
  } else if (!shard.Whole()) {
    const std::vector<size_t> mine = shard.Positions(plan.jobs.size());
    o.mine.assign(plan.jobs.size(), false);
    for (size_t i : mine) o.mine[i] = true;
    o.wait_for_all = shard.index == 0;
    o.shard_name = "shard " + shard.ToString();
    std::printf("study %s: shard %s (from %s): %zu of %zu jobs into %s%s\n", spec.name.c_str(),
                shard.ToString().c_str(), shard.source.c_str(), mine.size(), plan.jobs.size(), dir.c_str(),
                shard.index == 0 ? "; it writes the report when every shard is done" : "");
  } else {
    std::printf("study %s: %zu jobs into %s\n", spec.name.c_str(), plan.jobs.size(), dir.c_str());
  }
  std::fflush(stdout);
  const RunSummary r = RunJobs(plan, o);
  if (only >= 0 || shard.index != 0) {
    std::printf("study %s: %s: %d jobs run, %d reused\n", spec.name.c_str(), o.shard_name.c_str(), r.ran, r.reused);
    return;
  }
  WriteStudyReport(spec, plan, dir, {f.command, r.job_s, SecondsSince(started), r.reused});
  std::printf("study %s: %d jobs run, %d reused; wrote %s/: tables.md, summary.json, study.md, figures/\n",
              spec.name.c_str(), r.ran, r.reused, f.out.c_str());
}

}  // namespace mjnav::study
