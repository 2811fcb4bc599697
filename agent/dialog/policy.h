// The clarification policy: from the belief state to the next question, as in
// the paper's Table I. It settles the action first, then the least-confident
// role the action needs; a role whose top value has enough mass is confirmed,
// otherwise asked openly; after two failed open questions for a role it offers
// a choice list ranked by belief (denied values last, every value the worker
// named included); when every role is confident it confirms the
// whole task; when every role is confirmed it is done. Stateless; the memory
// it needs travels in PolicyMemory (part of the dialog's saved state).
#ifndef GDA_AGENT_DIALOG_POLICY_H_
#define GDA_AGENT_DIALOG_POLICY_H_

#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "agent/dialog/belief_state.h"
#include "agent/dialog/question.h"

namespace gda::dialog {

struct PolicyConfig {
  double confirm_threshold = 0.5;  // top-value mass at which a role is confirmed rather than asked openly
  int open_asks_before_choice = 2;  // failed open questions for one role before a choice list
  int max_choice_options = 30;      // entries in a choice list, best first (every room fits)
  // When the belief of a role sits on a few values (at most short_list_size
  // values hold at least short_list_ratio of the top value's mass, and every
  // other value less), offer those as a short list. Five: every kind of room
  // but the offices has at most five members (the pods), so "the pod" is a
  // list of pods at once, not an open question the worker can only answer
  // with "pod" again; five pictures still fit a phone's screen.
  int short_list_size = 5;
  double short_list_ratio = 0.3;
  // "None of these" to a short list of a role with at most this many values
  // (three kinds of task, eight objects, nine people: as many pictures as a
  // concept question shows) is followed by the whole list, the others first,
  // not open questions the worker answers with the same words again; a room
  // (26) is asked openly first.
  int whole_list_after_none = 9;
  // Take a confident action as given and confirm it with the whole task (or a
  // role question phrased with it) instead of asking about it first.
  bool implicit_action = true;
};

struct PolicyMemory {
  int failed_open_task = 0;         // "What should I do?" answers that settled no action
  std::map<Role, int> failed_open;  // per role, open questions that did not settle it
  bool task_denied = false;         // the whole-task confirmation was denied: go role by role
  // Open questions asked per role (the action for "What should I do?"), over
  // the whole dialog, answered or not: answers that undo each other (a goal
  // answer read as a new command, the command undoing the source) can cycle
  // through several questions without any one of them failing; the count
  // still leads to a choice list, where a pick confirms the role.
  std::map<Role, int> open_asked;
  // Roles whose last open answer spoke of the role but settled it on no one
  // value ("the pod": five pods): asked again, the question says it is unsure
  // which one is meant, not that it did not understand.
  std::set<Role> ambiguous_open;

  nlohmann::json ToJson() const;
  static PolicyMemory FromJson(const nlohmann::json& j);
};

Question NextQuestion(const BeliefState& belief, const PolicyConfig& config, const PolicyMemory& memory);

// The few values holding most of `role`'s belief, when there are 2..short_list_size of them.
std::vector<std::string> ShortList(const BeliefState& belief, Role role, const PolicyConfig& config);

// The roles the belief is confident about (confirmed, or top mass at or above the
// threshold), with their top values: the context a question shows.
std::map<Role, std::string> ConfidentRoles(const BeliefState& belief, const PolicyConfig& config);

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_POLICY_H_
