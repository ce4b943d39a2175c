#pragma once
// The one table of learned agents (after habitat-baselines' baseline_registry): every name
// `mjnav train --agent` and `mjnav bench --agent` take, with what the rest of mjnav needs to know
// of it. `--help`, train, bench, the study and its claims all read it; a name not in it is
// refused, never taken for another. NeoNav's rows are in agent_registry.cpp, the actor-critic
// agents' in agent/actor_critic/actor_critic_agents.cpp. No torch here.

#include <memory>
#include <string>
#include <vector>

namespace mjnav::agent {

class ActorCriticNet;
struct ActorCriticSchedule;
struct BaselineConfig;

/// What an agent takes as its goal: a target view (cross-scene, cross-target, reversed) or a
/// category label (the semantic suite).
enum class GoalKind { kView, kLabel };

struct AgentEntry {
  std::string name;     ///< as --agent names it: "td-a3c"
  std::string display;  ///< the start of its name in tables: "TD-A3C"
  std::string help;     ///< what --help says of it ("" when the name says it)
  GoalKind goal = GoalKind::kView;
  /// One of the paper's baselines: the claim "NeoNav ahead of every baseline" compares NeoNav
  /// with each one in a bench.
  bool baseline = false;
  /// Trained by the shared actor-critic loop (agent/actor_critic/); else NeoNav's two stages.
  bool actor_critic = false;
  /// Actor-critic agents only. Its own convolutions on the images instead of the shared
  /// encoder's frozen features (TD-Semantic).
  bool takes_images = false;
  /// Its network, built from its config.
  std::shared_ptr<ActorCriticNet> (*make_net)(const BaselineConfig& config) = nullptr;
  /// Its widths where they differ from the shared ones of config.preset (nullptr: none).
  void (*preset_widths)(BaselineConfig& config) = nullptr;
  /// Its schedule where it differs from the shared one of schedule.name (nullptr: none).
  void (*schedule)(ActorCriticSchedule& schedule) = nullptr;
};

/// Every learned agent: NeoNav's rows, then the actor-critic agents'.
const std::vector<AgentEntry>& Agents();
/// The actor-critic agents' rows (agent/actor_critic/actor_critic_agents.cpp).
std::vector<AgentEntry> ActorCriticAgentRows();

/// The row of `name`, or nullptr.
const AgentEntry* FindAgent(const std::string& name);
/// The row of `name`; fails "`what`: unknown agent 'NAME' (expected neonav, ...)" otherwise.
const AgentEntry& AgentNamed(const std::string& name, const std::string& what = "--agent");

/// The names of every learned agent (`actor_critic_only`: of the actor-critic ones), in the
/// table's order.
std::vector<std::string> AgentNames(bool actor_critic_only = false);
/// "neonav, neonav-semantic (NeoNav with ...), ... or td-semantic (...)" for --help.
std::string AgentNamesHelp(bool with_help = true);

}  // namespace mjnav::agent
