// mjnav study: the paper's experiments as one resumable job (study/): plans every job of a study
// file, runs what is not done, and writes the tables beside the paper's, summary.json and study.md.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "agent/baseline_config.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "study/job_runner.h"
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
};

void RunStudy(const StudyFlags& f) {
  const auto started = std::chrono::steady_clock::now();
  MJNAV_CHECK(fs::is_regular_file(f.file), f.file << ": no such study file");
  const study::StudySpec spec = study::ReadStudy(f.file, agent::LearnedAgents());
  const study::Plan plan = study::MakePlan(spec, fs::absolute(f.file).parent_path().string());
  if (f.dry_run) {
    for (size_t i = 0; i < plan.jobs.size(); ++i) {
      const study::Job& j = plan.jobs[i];
      std::printf("%3zu  %-60s %s%s\n", i + 1, j.label.c_str(), j.dir.c_str(),
                  !f.out.empty() && study::JobDone(f.out, j) ? "  (done)" : "");
    }
    return;
  }
  OutputDir out(f.out, "--out");
  out.Keep();
  const fs::path dir = fs::absolute(f.out);
  WriteFileAtomic(dir / "study.json", ReadFile(f.file));
  Json jobs = Json::array();
  for (const auto& j : plan.jobs)
    jobs.push_back({{"label", j.label}, {"kind", j.kind}, {"key", j.key}, {"dir", j.dir}, {"args", j.args}, {"deps", j.deps}});
  WriteJsonFile(dir / "plan.json", {{"study", spec.name}, {"jobs", jobs}});
  std::printf("study %s: %zu jobs into %s\n", spec.name.c_str(), plan.jobs.size(), dir.c_str());
  std::fflush(stdout);
  study::RunOptions o;
  o.study_dir = dir;
  o.executable = fs::read_symlink("/proc/self/exe").string();
  o.parallel = f.jobs;
  o.resume = f.resume;
  const study::RunSummary r = study::RunJobs(plan, o);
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
  cmd->add_flag("--dry-run", f->dry_run, "print the jobs (and which are done in --out) without running any");
  cmd->callback([f, cmd] {
    f->command = CommandLineOf(*cmd);
    MJNAV_CHECK(f->dry_run || !f->out.empty(), "--out: required (the study folder)");
    RunStudy(*f);
  });
}

}  // namespace mjnav::cli
