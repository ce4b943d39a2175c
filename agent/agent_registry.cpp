#include "agent/agent_registry.h"

#include "core/error.h"

namespace mjnav::agent {

const std::vector<AgentEntry>& Agents() {
  static const std::vector<AgentEntry> agents = [] {
    std::vector<AgentEntry> all;
    AgentEntry neonav;
    neonav.name = "neonav";
    neonav.display = "NeoNav";
    all.push_back(neonav);
    AgentEntry semantic;
    semantic.name = "neonav-semantic";
    semantic.display = "NeoNav-Semantic";
    semantic.help = "NeoNav with a category label as the goal";
    semantic.goal = GoalKind::kLabel;
    all.push_back(semantic);
    for (AgentEntry& row : ActorCriticAgentRows()) {
      MJNAV_CHECK(row.make_net, "agent registry: " << row.name << " has no network");
      all.push_back(std::move(row));
    }
    for (size_t i = 0; i < all.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        MJNAV_CHECK(all[i].name != all[j].name && all[i].display != all[j].display,
                    "agent registry: " << all[i].name << " and " << all[j].name << " share a name");
    return all;
  }();
  return agents;
}

const AgentEntry* FindAgent(const std::string& name) {
  for (const AgentEntry& a : Agents())
    if (a.name == name) return &a;
  return nullptr;
}

const AgentEntry& AgentNamed(const std::string& name, const std::string& what) {
  const AgentEntry* a = FindAgent(name);
  MJNAV_CHECK(a, what << ": unknown agent '" << name << "' (expected " << AgentNamesHelp(false) << ")");
  return *a;
}

std::vector<std::string> AgentNames(bool actor_critic_only) {
  std::vector<std::string> names;
  for (const AgentEntry& a : Agents())
    if (!actor_critic_only || a.actor_critic) names.push_back(a.name);
  return names;
}

std::string AgentNamesHelp(bool with_help) {
  const std::vector<AgentEntry>& all = Agents();
  std::string s;
  for (size_t i = 0; i < all.size(); ++i) {
    s += i == 0 ? "" : i + 1 == all.size() ? " or " : ", ";
    s += all[i].name;
    if (with_help && !all[i].help.empty()) s += " (" + all[i].help + ")";
  }
  return s;
}

}  // namespace mjnav::agent
