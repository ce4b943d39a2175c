// Study files: what is refused (naming the field), and the plan's keys: the same study gives
// the same keys, a changed flag changes the key of its job and of every job that reads it only.

#include <algorithm>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "study/paper_numbers.h"
#include "study/study_plan.h"
#include "study/study_spec.h"

using namespace mjnav;
using namespace mjnav::study;

namespace {

/// Registry rows as agent::Agents() gives them (this library's tests link no torch).
std::vector<agent::AgentEntry> Rows() {
  std::vector<agent::AgentEntry> rows(4);
  rows[0].name = "neonav";
  rows[1].name = "neonav-semantic";
  rows[1].goal = agent::GoalKind::kLabel;
  rows[2].name = "td-a3c";
  rows[2].baseline = true;
  rows[3].name = "td-semantic";
  rows[3].goal = agent::GoalKind::kLabel;
  rows[3].baseline = true;
  return rows;
}
const std::vector<agent::AgentEntry> kAgents = Rows();

Json Tiny() {
  return ParseJson(R"({
    "name": "t", "seed": 0,
    "scenes": {"generate": {"--count": 3}},
    "splits": [{"name": "main", "train": 2, "test": 1, "targets_per_scene": 4},
               {"name": "small", "from": "main", "train": 1}],
    "agents": [{"name": "neo", "agent": "neonav", "seeds": [0, 1], "splits": ["main", "small"]},
               {"name": "td", "agent": "td-a3c", "seeds": [0, 1], "encoder": "neo"}],
    "suites": [{"suite": "cross-scene", "agents": ["random", "neo", "td"]},
               {"suite": "cross-scene", "stop": ["off"], "splits": ["small"], "agents": ["neo"]}]
  })", "t.json");
}

int Find(const Plan& p, const std::string& label) {
  for (size_t i = 0; i < p.jobs.size(); ++i)
    if (p.jobs[i].label == label) return int(i);
  FAIL("no job " << label);
  return -1;
}

}  // namespace

TEST_CASE("a study file plans every job once, each after what it reads") {
  const StudySpec spec = ParseStudy(Tiny(), "t.json", kAgents);
  const Plan plan = MakePlan(spec, ".");
  // generate, render, 2 splits, neo 2 splits x 2 seeds, td 2 seeds, 3 benches
  CHECK(plan.jobs.size() == 1 + 1 + 2 + 4 + 2 + 3);
  for (size_t i = 0; i < plan.jobs.size(); ++i)
    for (int d : plan.jobs[i].deps) CHECK(d < int(i));
  const Job& td = plan.jobs[size_t(Find(plan, "train td seed 1 on main"))];
  const Job& neo = plan.jobs[size_t(Find(plan, "train neo seed 1 on main"))];
  CHECK(std::find(td.args.begin(), td.args.end(), neo.dir + "/run") != td.args.end());
  CHECK(plan.benches.size() == 3);
}

TEST_CASE("plan keys: the same study gives the same keys, a changed flag changes its job and its readers only") {
  const Plan a = MakePlan(ParseStudy(Tiny(), "t.json", kAgents), ".");
  const Plan b = MakePlan(ParseStudy(Tiny(), "t.json", kAgents), ".");
  for (size_t i = 0; i < a.jobs.size(); ++i) CHECK(a.jobs[i].key == b.jobs[i].key);
  Json changed = Tiny();
  changed["agents"][1]["flags"] = {{"--updates", 50}};
  const Plan c = MakePlan(ParseStudy(changed, "t.json", kAgents), ".");
  for (size_t i = 0; i < a.jobs.size(); ++i) {
    const bool td = a.jobs[i].label.rfind("train td", 0) == 0;
    const bool reads_td = a.jobs[i].label == "bench cross-scene stop on on main" ||
                          a.jobs[i].label == "bench cross-scene stop off on main";
    INFO(a.jobs[i].label);
    CHECK((a.jobs[i].key != c.jobs[i].key) == (td || reads_td));
  }
}

TEST_CASE("bad study files are refused naming the field") {
  auto refused = [](Json j, const std::string& message) {
    REQUIRE_THROWS_WITH(ParseStudy(j, "t.json", kAgents), Catch::Contains(message));
  };
  Json j = Tiny();
  j["agents"][0]["lr"] = 1;
  refused(j, "t.json: agents[0].lr: unknown field");
  j = Tiny();
  j["agents"][1]["agent"] = "dqn";
  refused(j, "agents[1].agent: unknown agent 'dqn'");
  j = Tiny();
  j["splits"][0]["train"] = 3;
  refused(j, "splits[0]: 3 training + 1 test scenes, but the study has 3 scenes");
  j = Tiny();
  j["splits"][1]["train"] = 4;
  refused(j, "splits[1].train: 4 training scenes, more than the 2 of split 'main'");
  j = Tiny();
  j["suites"][0]["agents"].push_back("gated");
  refused(j, "suites[0].agents[3]: 'gated' is not an agent of the study");
  j = Tiny();
  j["suites"][1]["agents"] = {"td"};
  refused(j, "suites[1].agents[0]: 'td' is not trained on split 'small'");
  j = Tiny();
  j["agents"][1]["seeds"] = ParseJson("[0, 2]", "seeds");
  refused(j, "agents[1].encoder: 'neo' has no run of seed 2");
  j = Tiny();
  j["agents"][0]["flags"] = {{"--out", "x"}};
  refused(j, "agents[0].flags.--out: is set by the study");
  j = Tiny();
  j["name"] = "tiny\ntouch x";
  refused(j, "t.json: name: 'tiny\\ntouch x' must be 1 to 64 letters, digits");
  j = Tiny();
  j["splits"][0]["name"] = "../main";
  refused(j, "splits[0].name: '../main' must be 1 to 64 letters");
  j = Tiny();
  j["agents"][0]["name"] = "neo$(id)";
  refused(j, "agents[0].name: 'neo$(id)' must be");
  j = Tiny();
  j["suites"][0]["suite"] = "cross-galaxy";
  refused(j, "suites[0].suite: unknown suite 'cross-galaxy'");
  j = Tiny();
  j["agents"][1]["start_from"] = "neo";
  refused(j, "agents[1].start_from: only a neonav agent starts from a NeoNav run's weights");
  j = Tiny();
  j["agents"].push_back({{"name", "gc"}, {"agent", "neonav"}, {"start_from", "td"}});
  refused(j, "agents[2].start_from: 'td' is not a NeoNav agent (every weight comes from one)");
  j = Tiny();
  j["agents"].push_back({{"name", "gc"}, {"agent", "neonav"}, {"start_from", "neo"}, {"encoder", "neo"}});
  refused(j, "agents[2].start_from: give encoder or start_from, not both");
  j = Tiny();
  j["agents"].push_back({{"name", "gc"}, {"agent", "neonav"}, {"flags", {{"--start-from", "x"}}}});
  refused(j, "agents[2].flags.--start-from: is set by the study");
}

TEST_CASE("an agent that starts from another's runs gets --start-from its run of the same seed and split") {
  Json j = Tiny();
  j["agents"].push_back(ParseJson(R"({"name": "gc", "agent": "neonav", "seeds": [1], "start_from": "neo",
                                      "flags": {"--goal-checker": true}})", "gc"));
  const Plan plan = MakePlan(ParseStudy(j, "t.json", kAgents), ".");
  const Job& gc = plan.jobs[size_t(Find(plan, "train gc seed 1 on main"))];
  const int neo = Find(plan, "train neo seed 1 on main");
  auto at = std::find(gc.args.begin(), gc.args.end(), "--start-from");
  REQUIRE(at != gc.args.end());
  CHECK(*(at + 1) == plan.jobs[size_t(neo)].dir + "/run");
  CHECK(std::find(gc.deps.begin(), gc.deps.end(), neo) != gc.deps.end());
  CHECK(std::find(gc.args.begin(), gc.args.end(), "--encoder") == gc.args.end());
}

TEST_CASE("our agents' table names map to the paper's rows") {
  CHECK(PaperRowName("NeoNav (cpu)") == "Ours");
  CHECK(PaperRowName("NeoNav-NoGen (cpu)") == "Ours-NoGen");
  CHECK(PaperRowName("NeoNav (RGB, cpu)") == "Ours (RGB)");
  CHECK(PaperRowName("NeoNav (RGB-D, cpu)") == "Ours (RGBD)");
  CHECK(PaperRowName("TD-A3C-U (cpu)") == "TD-A3C-U");
  CHECK(PaperRowName("NeoNav-Semantic (cpu)") == "Ours (Depth)");
  CHECK(PaperRowName("TD-Semantic (masks, cpu)") == "TD-Semantic (Object)");
  CHECK(PaperRowName("Oracle (fewest actions)").empty());
  CHECK(PaperRowName("NeoNav+GC (sampled, cpu)").empty());  // an extension: no paper row
  REQUIRE(PaperTableFor("cross-scene", "on") != nullptr);
  CHECK(PaperTableFor("cross-scene", "on")->rows.at("Ours").back() == "19.9 / 5.9");
  CHECK(PaperTableFor("cross-target", "on") == nullptr);
}
