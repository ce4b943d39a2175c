// mjnav study --slurm: the groups of array jobs (one kind at one dependency level, each after
// the groups it reads directly) and the scripts submit.sh runs.

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/shell_words.h"
#include "study/slurm_submit.h"
#include "study/study_plan.h"

using namespace mjnav;
using namespace mjnav::study;

namespace {

Job MakeJob(const std::string& kind, std::vector<int> deps) {
  Job j;
  j.kind = kind;
  j.label = kind;
  j.key = std::string(16, 'a');
  j.dir = "jobs/" + kind;
  j.deps = std::move(deps);
  return j;
}

// generate, render, split, two trainings (the second reads the first), two benches.
Plan Chain() {
  Plan p;
  p.jobs = {MakeJob("generate", {}),    MakeJob("render", {0}),        MakeJob("split", {1}),
            MakeJob("train", {1, 2}),   MakeJob("train", {1, 2, 3}),   MakeJob("bench", {1, 2, 3, 4}),
            MakeJob("bench", {1, 2, 3})};
  return p;
}

}  // namespace

TEST_CASE("slurm groups: one kind at one level each, after the groups they read directly") {
  const Plan plan = Chain();
  const auto groups = GroupForSlurm(plan, std::vector<bool>(plan.jobs.size(), false));
  REQUIRE(groups.size() == 7);
  std::vector<std::string> names;
  for (const auto& g : groups) names.push_back(g.name);
  CHECK(names == std::vector<std::string>{"01-generate", "02-render", "03-split", "04-train", "05-train",
                                          "06-bench", "07-bench"});
  CHECK(groups[3].after == std::vector<int>{2});  // render is implied by split
  CHECK(groups[4].after == std::vector<int>{3});
  CHECK(groups[5].jobs == std::vector<int>{6});  // the bench that reads only the first training
  CHECK(groups[5].after == std::vector<int>{3});
  CHECK(groups[6].after == std::vector<int>{4});
}

TEST_CASE("slurm groups: done jobs are left out and what reads only them starts at once") {
  const Plan plan = Chain();
  std::vector<bool> done(plan.jobs.size(), false);
  done[0] = done[1] = done[2] = done[3] = true;
  const auto groups = GroupForSlurm(plan, done);
  REQUIRE(groups.size() == 3);
  // Level 0, reading only done jobs: the second training and the bench of the first.
  CHECK(groups[0].name == "01-train");
  CHECK(groups[0].jobs == std::vector<int>{4});
  CHECK(groups[0].after.empty());
  CHECK(groups[1].name == "02-bench");
  CHECK(groups[1].jobs == std::vector<int>{6});
  CHECK(groups[1].after.empty());
  CHECK(groups[2].name == "03-bench");
  CHECK(groups[2].after == std::vector<int>{0});
  CHECK(GroupForSlurm(plan, std::vector<bool>(plan.jobs.size(), true)).empty());
}

TEST_CASE("slurm scripts: an array per group, the training options on training jobs only") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "mjnav_slurm_scripts_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Plan plan = Chain();
  const auto groups = GroupForSlurm(plan, std::vector<bool>(plan.jobs.size(), false));
  SlurmOptions o;
  o.study_dir = dir;
  o.study_file = "/studies/it's.json";
  o.executable = "/bin/mjnav";
  o.study_name = "t";
  o.sbatch = {"--time=1:00:00"};
  o.sbatch_train = {"--gres=gpu:1"};
  const fs::path submit = WriteSlurmScripts(plan, groups, o);
  const std::string text = ReadFile(submit);
  CHECK(text.find("--job-name=mjnav-t-05-train --kill-on-invalid-dep=yes --array=0-0") != std::string::npos);
  CHECK(text.find("--time=1:00:00 --gres=gpu:1 --dependency=afterok:$g4 ") != std::string::npos);
  CHECK(text.find("mjnav-t-06-bench --kill-on-invalid-dep=yes --array=0-0 --output=" + (dir / "slurm/logs").string() +
                  "/06-bench_%a.out --time=1:00:00 --dependency=afterok:$g4 ") != std::string::npos);
  size_t gres = 0;
  for (size_t at = text.find("--gres"); at != std::string::npos; at = text.find("--gres", at + 1)) ++gres;
  CHECK(gres == 2);  // the two training groups
  // The report waits for the groups nothing else waits for: the two benches.
  CHECK(text.find("--dependency=afterok:$g6:$g7 " + (dir / "slurm/report.sh").string()) != std::string::npos);
  const std::string train = ReadFile(dir / "slurm" / "04-train.sh");
  CHECK(train.find("exec /bin/mjnav study '/studies/it'\\''s.json' --out " + dir.string() +
                   " --only-job \"${keys[$SLURM_ARRAY_TASK_ID]}\" --resume") != std::string::npos);
  CHECK(fs::exists(dir / "slurm" / "report.sh"));
  CHECK((fs::status(submit).permissions() & fs::perms::owner_exec) != fs::perms::none);
  fs::remove_all(dir);
}

TEST_CASE("slurm scripts: a newline in a name or a folder stays inside a comment or a quoted word") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "mjnav_slurm_newline\ntouch pwned_dir";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Plan plan = Chain();
  plan.jobs[0].label = "generate\ntouch pwned_label";
  const auto groups = GroupForSlurm(plan, std::vector<bool>(plan.jobs.size(), false));
  SlurmOptions o;
  o.study_dir = dir;
  o.study_file = "/studies/s.json";
  o.executable = "/bin/mjnav";
  o.study_name = "t\ntouch pwned_name";  // the study file refuses such a name; the scripts hold anyway
  WriteSlurmScripts(plan, groups, o);
  // Run every script as Slurm would (sbatch a stub that prints a job id): a name that broke out
  // of its comment or its quotes would create pwned_* in the working folder.
  const fs::path bin = dir / "bin", work = dir / "work";
  fs::create_directories(bin);
  fs::create_directories(work);
  WriteFileAtomic(bin / "sbatch", "#!/bin/sh\necho 1\n");
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  int scripts = 0;
  for (const auto& e : fs::directory_iterator(dir / "slurm")) {
    if (e.path().extension() != ".sh") continue;
    ++scripts;
    const std::string command = "cd " + ShellQuote(work.string()) + " && PATH=" + ShellQuote(bin.string()) +
                                ":/usr/bin:/bin bash " + ShellQuote(e.path().string()) + " >/dev/null 2>&1";
    (void)std::system(command.c_str());
  }
  CHECK(scripts == int(groups.size()) + 2);  // the groups, report.sh and submit.sh
  CHECK(fs::is_empty(work));
  fs::remove_all(dir);
}
