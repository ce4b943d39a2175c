#include "study/bench_scores.h"

#include <cmath>

#include "core/json_io.h"

namespace mjnav::study {

namespace fs = std::filesystem;

namespace {

double NumberOrNan(const Json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

}  // namespace

std::string Houses(int n) { return std::to_string(n) + (n == 1 ? " house" : " houses"); }

BenchResult ReadBench(const fs::path& study_dir, const Plan& plan, const BenchJob& b, const StudySpec& spec) {
  BenchResult r;
  r.job = b;
  r.dir = plan.jobs[size_t(b.job)].dir + "/bench";
  const fs::path file = study_dir / r.dir / "scores.json";
  const Json j = ReadJsonFile(file);
  JsonField root(j, file.string());
  for (size_t i = 0; i < root["groups"].Size(); ++i) r.groups.push_back(root["groups"][i].String());
  // The bench lists its agents in the order of its --agent flags: the study's order.
  if (root["agents"].Size() != b.agents.size())
    root["agents"].Fail("has " + std::to_string(root["agents"].Size()) + " agents, the study's bench " +
                        std::to_string(b.agents.size()));
  for (size_t a = 0; a < root["agents"].Size(); ++a) {
    JsonField agent = root["agents"][a];
    AgentResult out;
    out.agent = agent["agent"].String();
    const std::string& name = b.agents[a];
    out.baseline = name != "random" && name != "oracle" && spec.Agent(name).baseline;
    out.seeds = int(agent["runs"].Size());
    for (size_t k = 0; k < agent["runs"].Size(); ++k)
      for (const auto& g : r.groups) {
        const JsonField c = agent["runs"][k][g];
        Cell& cell = out.cells[g];
        cell.sr.push_back(100 * c["sr"].NumberIn(0, 1));
        cell.spl.push_back(100 * c["spl_actions"].NumberIn(0, 1));
        cell.precision.push_back(NumberOrNan(c["stop_precision"].raw()));
        cell.recall.push_back(NumberOrNan(c["stop_recall"].raw()));
        cell.episodes = c["episodes"].Int(0);
      }
    r.agents.push_back(out);
  }
  return r;
}

}  // namespace mjnav::study
