#include "study/slurm_submit.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/shell_words.h"
#include "core/text_sinks.h"

namespace mjnav::study {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSubmitted = "submitted.json";

/// The kinds in the order a study runs them, for the groups' names.
int KindOrder(const std::string& kind) {
  static const std::vector<std::string> order = {"generate", "render", "split", "subset-split", "train", "bench"};
  const auto it = std::find(order.begin(), order.end(), kind);
  return int(it - order.begin());
}

void WriteScript(const fs::path& path, const std::string& text) {
  WriteFileAtomic(path, text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

/// Runs `command` through the shell and returns what it printed; `status` gets its exit status.
std::string Output(const std::string& command, int& status) {
  FILE* pipe = popen(command.c_str(), "r");
  MJNAV_CHECK(pipe != nullptr, "study --slurm: cannot run " << command);
  std::string out;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int raw = pclose(pipe);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return out;
}

}  // namespace

std::vector<SlurmGroup> GroupForSlurm(const Plan& plan, const std::vector<bool>& done) {
  const size_t n = plan.jobs.size();
  std::vector<int> level(n, -1);
  // The plan lists every job after the jobs it reads, so one pass gives the levels.
  std::map<std::pair<int, int>, std::vector<int>> members;  // (level, kind order) -> jobs
  for (size_t i = 0; i < n; ++i) {
    if (done[i]) continue;
    int l = 0;
    for (int d : plan.jobs[i].deps) {
      MJNAV_CHECK(size_t(d) < i, "study plan: " << plan.jobs[i].label << " comes before a job it reads");
      if (!done[size_t(d)]) l = std::max(l, level[size_t(d)] + 1);
    }
    level[i] = l;
    members[{l, KindOrder(plan.jobs[i].kind)}].push_back(int(i));
  }
  std::vector<SlurmGroup> groups;
  std::vector<std::set<int>> reach;  // per group: every group it waits for, directly or not
  std::vector<int> group_of(n, -1);
  for (const auto& [place, jobs] : members) {
    SlurmGroup g;
    char name[64];
    std::snprintf(name, sizeof name, "%02zu-%s", groups.size() + 1, plan.jobs[size_t(jobs[0])].kind.c_str());
    g.name = name;
    g.jobs = jobs;
    std::set<int> after;
    for (int j : jobs) {
      group_of[size_t(j)] = int(groups.size());
      for (int d : plan.jobs[size_t(j)].deps)
        if (!done[size_t(d)]) after.insert(group_of[size_t(d)]);
    }
    // Only the groups it reads directly: one that another of them waits for already is implied.
    for (int a : std::set<int>(after))
      for (int b : after)
        if (b != a && reach[size_t(b)].count(a)) {
          after.erase(a);
          break;
        }
    std::set<int> reached = after;
    for (int a : after) reached.insert(reach[size_t(a)].begin(), reach[size_t(a)].end());
    reach.push_back(reached);
    g.after.assign(after.begin(), after.end());
    groups.push_back(std::move(g));
  }
  return groups;
}

fs::path WriteSlurmScripts(const Plan& plan, const std::vector<SlurmGroup>& groups, const SlurmOptions& o) {
  const fs::path dir = o.study_dir / "slurm";
  EnsureRealDir(dir);
  EnsureRealDir(dir / "logs");
  const std::vector<std::string> study = {o.executable, "study", o.study_file, "--out", o.study_dir.string()};
  std::ostringstream submit;
  size_t jobs = 0;
  for (const auto& g : groups) jobs += g.jobs.size();
  // Names and folders reach the comments through ShellComment: a newline in them would end the
  // comment and make the rest a command that submit.sh runs.
  submit << "#!/bin/bash\n"
         << ShellComment("Submits the " + std::to_string(jobs) + " jobs of study " + o.study_name + " not done in " +
                         o.study_dir.string())
         << "\n# as " << groups.size() << " array jobs, each after the ones it reads (afterok), and a job\n"
         << "# that writes the report. Written by mjnav study --slurm, which runs it; each line prints\n"
         << "# the job id and the script.\n"
         << "set -euo pipefail\n";
  // sbatch takes the last of an option given twice: ours, then --sbatch's, then --sbatch-train's.
  auto sbatch = [&](const std::string& var, const std::string& name, const std::vector<std::string>& ours,
                    const std::vector<std::string>& last, const std::vector<int>& after,
                    const std::vector<std::string>& groups_vars) {
    std::vector<std::string> words = {"sbatch", "--parsable", "--job-name=mjnav-" + o.study_name + "-" + name,
                                      "--kill-on-invalid-dep=yes"};
    words.insert(words.end(), ours.begin(), ours.end());
    words.insert(words.end(), o.sbatch.begin(), o.sbatch.end());
    words.insert(words.end(), last.begin(), last.end());
    std::string line = var + "=$(" + ShellCommand(words);
    if (!after.empty()) {
      line += " --dependency=afterok";
      for (int a : after) line += ":$" + groups_vars[size_t(a)];
    }
    submit << line << " " << ShellQuote((dir / (name + ".sh")).string()) << ")\n"
           << var << "=${" << var << "%%;*}\n"
           << "echo \"$" << var << " " << name << "\"\n";
  };
  std::vector<std::string> vars;
  for (size_t k = 0; k < groups.size(); ++k) {
    const SlurmGroup& g = groups[k];
    const std::string& kind = plan.jobs[size_t(g.jobs[0])].kind;
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << ShellComment("Study " + o.study_name + ", group " + g.name + ": " + std::to_string(g.jobs.size()) +
                      (g.jobs.size() == 1 ? " job" : " jobs") + ", array task k runs job k below")
      << "\n"
      << "# (submit.sh submits it with --array=0-" << g.jobs.size() - 1 << ").\n";
    for (size_t t = 0; t < g.jobs.size(); ++t) {
      const Job& job = plan.jobs[size_t(g.jobs[t])];
      s << ShellComment("  " + std::to_string(t) + ": " + job.label + " (" + job.dir + ")") << "\n";
    }
    s << "set -euo pipefail\nkeys=(";
    for (size_t t = 0; t < g.jobs.size(); ++t) s << (t ? " " : "") << plan.jobs[size_t(g.jobs[t])].key;
    s << ")\nexec " << ShellCommand(study) << " --only-job \"${keys[$SLURM_ARRAY_TASK_ID]}\" --resume\n";
    WriteScript(dir / (g.name + ".sh"), s.str());
    vars.push_back("g" + std::to_string(k + 1));
    sbatch(vars.back(), g.name,
           {"--array=0-" + std::to_string(g.jobs.size() - 1), "--output=" + (dir / "logs" / (g.name + "_%a.out")).string()},
           kind == "train" ? o.sbatch_train : std::vector<std::string>(), g.after, vars);
  }
  WriteScript(dir / "report.sh",
              "#!/bin/bash\n" +
                  ShellComment("Study " + o.study_name + ": every job is done (and reused); writes tables.md, summary.json, study.md.") +
                  "\nset -euo pipefail\nexec " + ShellCommand(study) + "\n");
  std::vector<bool> awaited(groups.size(), false);
  for (const auto& g : groups)
    for (int a : g.after) awaited[size_t(a)] = true;
  std::vector<int> ends;  // the groups no other group waits for: the report waits for those
  for (size_t k = 0; k < groups.size(); ++k)
    if (!awaited[k]) ends.push_back(int(k));
  sbatch("report", "report", {"--output=" + (dir / "logs" / "report.out").string()}, {}, ends, vars);
  const fs::path path = dir / "submit.sh";
  WriteScript(path, submit.str());
  return path;
}

void CheckNoneQueued(const fs::path& study_dir) {
  const fs::path record = study_dir / "slurm" / kSubmitted;
  if (!fs::exists(record)) return;
  std::set<std::string> ours;
  const Json submitted = ReadJsonFile(record);
  const JsonField jobs = JsonField(submitted, record.string())["jobs"];
  for (size_t k = 0; k < jobs.Size() && k < 100000; ++k) ours.insert(jobs[k]["id"].String());
  int status = 0;
  // %F: the array's job id (a job's own id when it is not an array), as sbatch --parsable prints it.
  const std::string queue = Output("squeue --noheader --me --format=%F 2>&1", status);
  MJNAV_CHECK(status == 0, "study --slurm: squeue failed (exit " << status << "): " << queue);
  std::istringstream in(queue);
  std::vector<std::string> queued;
  for (std::string id; in >> id;)
    if (ours.count(id) && std::find(queued.begin(), queued.end(), id) == queued.end()) queued.push_back(id);
  std::string ids;
  for (const auto& id : queued) ids += (ids.empty() ? "" : ",") + id;
  MJNAV_CHECK(queued.empty(), record.string() << ": Slurm jobs " << ids
                                              << " of an earlier submission of this study are still queued or running; "
                                                 "wait for them or cancel them (scancel "
                                              << ids << ") before submitting again");
}

std::vector<SlurmJob> Submit(const fs::path& study_dir, const fs::path& submit_sh) {
  int status = 0;
  const std::string out = Output("bash " + ShellQuote(submit_sh.string()), status);
  std::vector<SlurmJob> jobs;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    SlurmJob j;
    if (words >> j.id >> j.group) jobs.push_back(j);
  }
  Json list = Json::array();
  for (const auto& j : jobs) list.push_back({{"id", j.id}, {"group", j.group}});
  WriteJsonFile(study_dir / "slurm" / kSubmitted, {{"jobs", list}});
  if (status != 0) {
    std::string ids;
    for (const auto& j : jobs) ids += (ids.empty() ? "" : " ") + j.id;
    MJNAV_FAIL(submit_sh.string() << ": sbatch failed (exit " << status << ") after submitting "
                                  << (jobs.empty() ? "nothing" : "jobs " + ids + " (cancel them with scancel " + ids + ")")
                                  << "; its message is above");
  }
  return jobs;
}

}  // namespace mjnav::study
