// mjnav study: its flags to study::RunStudy (study/study_run.h): the paper's experiments as one
// resumable job. The jobs can also be split: --shard I/N between processes sharing the folder,
// --only-job for one, --slurm submitting them as Slurm array jobs (docs/SCALING.md).

#include <filesystem>
#include <memory>

#include "agent/agent_registry.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/error.h"
#include "study/study_run.h"

namespace mjnav::cli {

void SetupStudyCommand(CLI::App& app) {
  auto f = std::make_shared<study::StudyRunOptions>();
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
    f->executable = std::filesystem::read_symlink("/proc/self/exe").string();
    f->agents = agent::Agents();
    study::RunStudy(*f);
  });
}

}  // namespace mjnav::cli
