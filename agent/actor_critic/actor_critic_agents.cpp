// The registry rows of the actor-critic agents (agent/agent_registry.h): the paper's baselines,
// each network in its own file of this folder. A new agent is its file and one row here (with
// the declarations of what its file defines, just below).

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"
#include "agent/agent_registry.h"

namespace mjnav::agent {

// What each agent's file defines: its network and, where they differ from the shared ones, its
// widths and schedule.
std::shared_ptr<ActorCriticNet> MakeTdA3c(const BaselineConfig& config);  // td_a3c.cpp
void TdA3cUnsupervisedSchedule(ActorCriticSchedule& schedule);
std::shared_ptr<ActorCriticNet> MakeGatedLstmA3c(const BaselineConfig& config);  // gated_lstm_a3c.cpp
void GatedLstmA3cWidths(BaselineConfig& config);
std::shared_ptr<ActorCriticNet> MakeI2a(const BaselineConfig& config);  // i2a.cpp
void I2aSchedule(ActorCriticSchedule& schedule);
std::shared_ptr<ActorCriticNet> MakeTdSemantic(const BaselineConfig& config);  // td_semantic.cpp
void TdSemanticWidths(BaselineConfig& config);

std::vector<AgentEntry> ActorCriticAgentRows() {
  auto row = [](const char* name, const char* display, const char* help) {
    AgentEntry a;
    a.name = name;
    a.display = display;
    a.help = help;
    a.baseline = true;
    a.actor_critic = true;
    return a;
  };
  std::vector<AgentEntry> rows;
  rows.push_back(row("td-a3c", "TD-A3C", ""));
  rows.back().make_net = MakeTdA3c;
  rows.push_back(row("td-a3c-u", "TD-A3C-U", "no supervision"));
  rows.back().make_net = MakeTdA3c;
  rows.back().schedule = TdA3cUnsupervisedSchedule;
  rows.push_back(row("gated-lstm-a3c", "Gated-LSTM-A3C", ""));
  rows.back().make_net = MakeGatedLstmA3c;
  rows.back().preset_widths = GatedLstmA3cWidths;
  rows.push_back(row("i2a", "I2A", ""));
  rows.back().make_net = MakeI2a;
  rows.back().schedule = I2aSchedule;
  rows.push_back(row("td-semantic", "TD-Semantic",
                     "a category label as the goal, its own convolutions on the images, regressing action values"));
  rows.back().goal = GoalKind::kLabel;
  rows.back().takes_images = true;
  rows.back().make_net = MakeTdSemantic;
  rows.back().preset_widths = TdSemanticWidths;
  return rows;
}

}  // namespace mjnav::agent
