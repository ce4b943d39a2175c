// mjnav study: the paper's experiments as one resumable job (study/): plans every job of a study
// file, runs what is not done, and writes the tables beside the paper's, summary.json and study.md.
// The jobs can also be split: --shard I/N between processes sharing the folder, --only-job for
// one, --slurm submitting them as Slurm array jobs (docs/SCALING.md).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "agent/actor_critic/baseline_config.h"
#include "agent/agent_registry.h"
#include "cli/commands.h"
#include "cli/validators.h"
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

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct StudyFlags {
  std::string file, out, command;
  int jobs = 1;
  bool resume = false, dry_run = false;
  std::string shard;     // "": from a Slurm array, else the whole study
  std::string only_job;  // a job's number in --dry-run's list, or its key
  bool slurm = false;
  std::string sbatch, sbatch_train;
};

/// --only-job: a number in --dry-run's list (1-based) or a job's key.
int FindJob(const study::Plan& plan, const std::string& text, const std::string& file) {
  for (size_t i = 0; i < plan.jobs.size(); ++i)
    if (plan.jobs[i].key == text || std::to_string(i + 1) == text) return int(i);
  MJNAV_FAIL("--only-job: '" << text << "' is neither a job number (1 to " << plan.jobs.size()
                             << ", as --dry-run lists them) nor the key of a job of " << file
                             << "'s plan (did the study file or its inputs change since the job was planned?)");
}

/// --slurm: the jobs not done, submitted as array jobs (or, with --dry-run, their scripts written).
void SubmitStudy(const StudyFlags& f, const study::StudySpec& spec, const study::Plan& plan, const fs::path& dir) {
  std::vector<bool> done(plan.jobs.size());
  for (size_t i = 0; i < plan.jobs.size(); ++i) done[i] = study::JobDone(dir, plan.jobs[i]);
  const std::vector<study::SlurmGroup> groups = study::GroupForSlurm(plan, done);
  study::SlurmOptions o;
  o.study_dir = dir;
  o.study_file = fs::absolute(f.file).string();
  o.executable = fs::read_symlink("/proc/self/exe").string();
  o.study_name = spec.name;
  o.sbatch = SplitWords(f.sbatch);
  o.sbatch_train = SplitWords(f.sbatch_train);
  if (!f.dry_run) study::CheckNoneQueued(dir);
  const fs::path submit = study::WriteSlurmScripts(plan, groups, o);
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
  const std::vector<study::SlurmJob> submitted = study::Submit(dir, submit);
  for (const auto& j : submitted) std::printf("submitted %s as Slurm job %s\n", j.group.c_str(), j.id.c_str());
  std::printf("study %s: the report job writes %s/tables.md, summary.json and study.md when every job is done; "
              "the jobs' output is in %s/logs/\n",
              spec.name.c_str(), f.out.c_str(), submit.parent_path().c_str());
}

void RunStudy(const StudyFlags& f) {
  const auto started = std::chrono::steady_clock::now();
  MJNAV_CHECK(fs::is_regular_file(f.file), f.file << ": no such study file");
  const study::StudySpec spec = study::ReadStudy(f.file, agent::Agents());
  const study::Plan plan = study::MakePlan(spec, fs::absolute(f.file).parent_path().string());
  if (f.dry_run && !f.slurm) {
    for (size_t i = 0; i < plan.jobs.size(); ++i) {
      const study::Job& j = plan.jobs[i];
      std::printf("%3zu  %-60s %s%s\n", i + 1, j.label.c_str(), j.dir.c_str(),
                  !f.out.empty() && study::JobDone(f.out, j) ? "  (done)" : "");
    }
    return;
  }
  // One job (what --slurm's array tasks run), a shard of the plan, or all of it.
  const int only = f.only_job.empty() ? -1 : FindJob(plan, f.only_job, f.file);
  if (only >= 0)
    for (int d : plan.jobs[size_t(only)].deps)
      MJNAV_CHECK(study::JobDone(f.out, plan.jobs[size_t(d)]),
                  "--only-job " << f.only_job << ": " << plan.jobs[size_t(only)].label << " reads "
                                << plan.jobs[size_t(d)].label << " (" << plan.jobs[size_t(d)].dir
                                << "), which is not done in " << f.out << "; run that job first");
  const Shard shard = only >= 0 || f.slurm ? Shard() : ResolveShard(f.shard, SlurmArrayEnvironment());
  OutputDir out(f.out, "--out");
  out.Keep();
  const fs::path dir = fs::absolute(f.out);
  study::CheckStudyFolder(dir, plan);
  WriteFileAtomic(dir / "study.json", ReadFile(f.file));
  Json jobs = Json::array();
  for (const auto& j : plan.jobs)
    jobs.push_back({{"label", j.label}, {"kind", j.kind}, {"key", j.key}, {"dir", j.dir}, {"args", j.args}, {"deps", j.deps}});
  WriteJsonFile(dir / "plan.json", {{"study", spec.name}, {"jobs", jobs}});
  if (f.slurm) {
    SubmitStudy(f, spec, plan, dir);
    return;
  }
  study::RunOptions o;
  o.study_dir = dir;
  o.executable = fs::read_symlink("/proc/self/exe").string();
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
  const study::RunSummary r = study::RunJobs(plan, o);
  if (only >= 0 || shard.index != 0) {
    std::printf("study %s: %s: %d jobs run, %d reused\n", spec.name.c_str(), o.shard_name.c_str(), r.ran, r.reused);
    return;
  }
  study::WriteStudyReport(spec, plan, dir, {f.command, r.job_s, SecondsSince(started), r.reused});
  std::printf("study %s: %d jobs run, %d reused; wrote %s/: tables.md, summary.json, study.md, figures/\n",
              spec.name.c_str(), r.ran, r.reused, f.out.c_str());
}

}  // namespace

void SetupStudyCommand(CLI::App& app) {
  auto f = std::make_shared<StudyFlags>();
  CLI::App* cmd = app.add_subcommand(
      "study",
      "Run the paper's experiments as one job from a study file (studies/*.json): generate and render\n"
      "the houses, make the splits, train every agent, split and seed, bench every suite; each job\n"
      "once, keyed by a hash of its inputs (a finished job is reused), resumable after any\n"
      "interruption. Writes tables.md (beside the paper's numbers), summary.json and study.md");
  cmd->add_option("STUDY", f->file, "the study file (JSON; see studies/tiny.json and docs/PROTOCOL.md)")->required();
  cmd->add_option("--out", f->out, "study folder: jobs/, tables.md, summary.json, study.md, figures/");
  cmd->add_option("--jobs", f->jobs, "jobs run at the same time (each job uses its own threads too)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_flag("--resume", f->resume,
                "continue interrupted jobs (a training from its last checkpoint) instead of starting them again; "
                "finished jobs are reused either way");
  cmd->add_flag("--dry-run", f->dry_run,
                "print the jobs (and which are done in --out) without running any; with --slurm, write the "
                "scripts without submitting them");
  CLI::Option* shard =
      cmd->add_option("--shard", f->shard,
                      "I/N: run the jobs whose number in the plan (--dry-run lists them, from 1) less one is I "
                      "modulo N, waiting for the jobs of other shards they read (the shards share --out); shard 0 "
                      "waits for every shard and writes the report; in a Slurm array job it defaults to the "
                      "task's place in the array (SLURM_ARRAY_TASK_ID), else the whole study");
  CLI::Option* only = cmd->add_option(
      "--only-job", f->only_job,
      "run one job of the plan, given by its number in --dry-run's list or its key; the jobs it reads must be "
      "done (what the array tasks of --slurm run); writes no report")
      ->check([](const std::string& k) { return k.empty() ? std::string("names no job (give a number or a key)") : ""; });
  CLI::Option* slurm = cmd->add_flag(
      "--slurm", f->slurm,
      "submit the jobs not done to Slurm instead of running them: one array job per dependency level and kind "
      "(generate, render, splits, training, benches), each after the ones it reads (afterok), then a job that "
      "writes the report; the scripts and logs are in --out/slurm/ (submit.sh submits them)");
  cmd->add_option("--sbatch", f->sbatch,
                  "with --slurm: extra sbatch options for every job, e.g. \"--partition=cpu --time=02:00:00\"");
  cmd->add_option("--sbatch-train", f->sbatch_train,
                  "with --slurm: extra sbatch options for the training jobs, after --sbatch's, e.g. "
                  "\"--cpus-per-task=8 --gres=gpu:1\"");
  shard->excludes(only);
  slurm->excludes(shard);
  slurm->excludes(only);
  cmd->callback([f, cmd] {
    f->command = CommandLineOf(*cmd);
    MJNAV_CHECK(f->dry_run || !f->out.empty(), "--out: required (the study folder)");
    MJNAV_CHECK(!f->slurm || !f->out.empty(), "--out: required with --slurm (the study folder the jobs share)");
    MJNAV_CHECK(f->slurm || f->sbatch.empty(), "--sbatch: only with --slurm");
    MJNAV_CHECK(f->slurm || f->sbatch_train.empty(), "--sbatch-train: only with --slurm");
    RunStudy(*f);
  });
}

}  // namespace mjnav::cli
