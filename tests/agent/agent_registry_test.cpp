// The registry of learned agents (agent/agent_registry.h): every row is reachable by its name,
// has its own display name and is the one place the rest of mjnav learns of an agent from; an
// unknown name is refused, never labelled as another agent.

#include <catch2/catch.hpp>

#include <set>

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"
#include "agent/actor_critic/baseline_config.h"
#include "agent/agent_registry.h"
#include "agent/neonav/model_config.h"
#include "agent/policy_factory.h"
#include "core/error.h"
#include "study/study_spec.h"

using namespace mjnav;
using namespace mjnav::agent;

TEST_CASE("every registered agent has its own name and display name and is found by its name") {
  std::set<std::string> names, displays;
  for (const AgentEntry& a : Agents()) {
    INFO(a.name);
    CHECK(names.insert(a.name).second);
    CHECK(displays.insert(a.display).second);
    CHECK(FindAgent(a.name) == &a);
    CHECK(&AgentNamed(a.name) == &a);
    CHECK(AgentNamesHelp(false).find(a.name) != std::string::npos);
    CHECK(AgentChoices().find(a.name + ":RUN_DIR") != std::string::npos);
    // Only actor-critic rows build networks; each has one.
    CHECK((a.make_net != nullptr) == a.actor_critic);
  }
  CHECK(Agents().front().name == "neonav");
  CHECK(AgentNames(true).size() + 2 == Agents().size());
}

TEST_CASE("an actor-critic agent's table name comes from its row, for every preset") {
  for (const std::string& name : AgentNames(true))
    for (const char* preset : {"cpu", "paper"}) {
      INFO(name << " " << preset);
      const BaselineConfig c = BaselineConfig::Preset(name, preset);
      CHECK(c.AgentName().rfind(AgentNamed(name).display + " (", 0) == 0);
      CHECK(c.AgentName().find(preset) != std::string::npos);
      CHECK(c.TakesImages() == AgentNamed(name).takes_images);
      CHECK(ActorCriticSchedule::For(name, preset).name == preset);
    }
  // The rows' own widths and schedules (TD-A3C-U unsupervised, I2A's model, House3D's widths).
  CHECK(ActorCriticSchedule::For("td-a3c-u", "paper").bc_updates == 0);
  CHECK(ActorCriticSchedule::For("td-a3c-u", "paper").alpha_gt == 0);
  CHECK(ActorCriticSchedule::For("td-a3c", "paper").bc_updates == 50000);
  CHECK(ActorCriticSchedule::For("i2a", "cpu").model_updates == 400);
  CHECK(ActorCriticSchedule::For("td-a3c", "cpu").model_updates == 0);
  CHECK(BaselineConfig::Preset("gated-lstm-a3c", "paper").embed == 256);
  CHECK(BaselineConfig::Preset("td-a3c", "paper").embed == 512);
  CHECK(BaselineConfig::Preset("td-semantic", "cpu").in_channels == 6);
}

TEST_CASE("an unknown agent is refused everywhere, never labelled as another") {
  CHECK(FindAgent("td-a3c-x") == nullptr);
  CHECK_THROWS_WITH(AgentNamed("td-a3c-x", "--agent"), Catch::Contains("--agent: unknown agent 'td-a3c-x'"));
  CHECK_THROWS_WITH(BaselineConfig::Preset("td-a3c-x", "cpu"), Catch::Contains("unknown actor-critic agent 'td-a3c-x'"));
  CHECK_THROWS_WITH(BaselineConfig::Preset("neonav", "cpu"), Catch::Contains("unknown actor-critic agent 'neonav'"));
  BaselineConfig c;
  c.agent = "my-agent";
  CHECK_THROWS_WITH(c.AgentName(), Catch::Contains("unknown agent 'my-agent'"));
  CHECK_THROWS_WITH(c.Validate(), Catch::Contains("unknown agent 'my-agent'"));
  CHECK_FALSE(c.TakesImages());
  CHECK_THROWS_WITH(ParseAgentSpecs({"my-agent:run"}), Catch::Contains("--agent my-agent:run: expected random, oracle"));
  CHECK_THROWS_WITH(ParseAgentSpecs({}), Catch::Contains("give at least one"));
}

TEST_CASE("the study takes each agent's goal kind and baseline role from its registry row") {
  // One study agent per registered agent; suites put each where its goal kind belongs.
  Json agents = Json::array(), view = Json::array(), label = Json::array();
  for (const AgentEntry& a : Agents()) {
    const std::string name = "a-" + a.name;
    Json row = {{"name", name}, {"agent", a.name}};
    // The baselines learn on a NeoNav run's encoder, except the one that takes images.
    if (a.actor_critic && !a.takes_images) row["encoder"] = "a-neonav";
    agents.push_back(row);
    (a.goal == GoalKind::kLabel ? label : view).push_back(name);
  }
  const Json j = {{"name", "registry"},
                  {"scenes", {{"generate", {{"--count", 3}}}}},
                  {"splits", {{{"name", "main"}, {"train", 2}, {"test", 1}, {"targets_per_scene", 2}}}},
                  {"agents", agents},
                  {"suites", {{{"suite", "cross-scene"}, {"agents", view}}, {{"suite", "semantic"}, {"agents", label}}}}};
  const study::StudySpec spec = study::ParseStudy(j, "registry.json", Agents());
  REQUIRE(spec.agents.size() == Agents().size());
  for (const study::AgentSpec& a : spec.agents) {
    INFO(a.name);
    const AgentEntry& row = AgentNamed(a.agent);
    CHECK(a.baseline == row.baseline);
    CHECK(a.label_goals == (row.goal == GoalKind::kLabel));
  }
  // An agent the registry does not know is refused by name.
  Json unknown = j;
  unknown["agents"][0]["agent"] = "my-agent";
  CHECK_THROWS_WITH(study::ParseStudy(unknown, "registry.json", Agents()), Catch::Contains("unknown agent 'my-agent'"));
}
