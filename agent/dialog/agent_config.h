// AgentConfig gathers the agent's tunable behaviour: belief priors and ρ, the
// policy's thresholds, the active-learning budget, new-word handling, and the
// objects tasks may involve. Part of every agent snapshot (config.json).
#ifndef GDA_AGENT_DIALOG_AGENT_CONFIG_H_
#define GDA_AGENT_DIALOG_AGENT_CONFIG_H_

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "agent/dialog/belief_state.h"
#include "agent/dialog/policy.h"
#include "agent/util/status.h"

namespace gda::dialog {

struct AgentConfig {
  BeliefConfig belief;
  PolicyConfig policy;
  int parse_k = 5;                   // parses of each utterance that share its belief update
  int max_concept_questions = 3;     // active-learning questions per dialog (the paper's G2 cap)
  bool off_topic_questions = true;   // after on-topic words, ask about other concept words
  int max_new_word_neighbours = 3;   // "Does 'X' mean the same thing as 'Y'?" over at most this many Y
  double new_word_min_similarity = 0.6;  // a neighbour must be at least this similar
  int max_new_words = 1;             // new-word sub-dialogs per dialog (each costs up to four questions)
  // Words earlier phases' workers said describe no object ("map", "pill"): no
  // new-word question about them (learnt by gda retrain).
  std::set<std::string> not_property_words;
  std::vector<int> items = {6, 11, 12, 13, 22, 25, 26, 28};  // objects a task may involve

  nlohmann::json ToJson() const;
  // Missing keys keep their defaults; a key of the wrong type is an error.
  static Result<AgentConfig> FromJson(const nlohmann::json& j);
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_AGENT_CONFIG_H_
