#include "agent/dialog/policy.h"

#include <algorithm>

namespace gda::dialog {

nlohmann::json PolicyMemory::ToJson() const {
  nlohmann::json roles = nlohmann::json::object();
  for (const auto& [r, n] : failed_open) roles[RoleName(r)] = n;
  nlohmann::json asked = nlohmann::json::object();
  for (const auto& [r, n] : open_asked) asked[RoleName(r)] = n;
  nlohmann::json j = {{"failed_open_task", failed_open_task},
                      {"failed_open", roles},
                      {"task_denied", task_denied},
                      {"open_asked", asked}};
  if (!ambiguous_open.empty()) {  // states saved without any stay as they were
    nlohmann::json a = nlohmann::json::array();
    for (Role r : ambiguous_open) a.push_back(RoleName(r));
    j["ambiguous_open"] = std::move(a);
  }
  return j;
}

PolicyMemory PolicyMemory::FromJson(const nlohmann::json& j) {
  PolicyMemory m;
  m.failed_open_task = j.value("failed_open_task", 0);
  m.task_denied = j.value("task_denied", false);
  if (j.contains("failed_open"))
    for (const auto& [r, n] : j["failed_open"].items())
      if (auto role = RoleFromName(r)) m.failed_open[*role] = n.get<int>();
  if (j.contains("open_asked"))  // absent in states saved before it existed
    for (const auto& [r, n] : j["open_asked"].items())
      if (auto role = RoleFromName(r)) m.open_asked[*role] = n.get<int>();
  if (auto a = j.find("ambiguous_open"); a != j.end() && a->is_array())
    for (const auto& r : *a)
      if (r.is_string())
        if (auto role = RoleFromName(r.get<std::string>())) m.ambiguous_open.insert(*role);
  return m;
}

std::map<Role, std::string> ConfidentRoles(const BeliefState& belief, const PolicyConfig& config) {
  std::map<Role, std::string> known;
  for (Role r : kAllRoles) {
    auto [value, mass] = belief.Top(r);
    if (!value.empty() && (belief.confirmed(r) || mass >= config.confirm_threshold)) known[r] = value;
  }
  return known;
}

namespace {

// Open questions about `r` that did not settle it; and, as a bound for cycles,
// every open question about `r` past the first `cycle_allowance` ones.
int Failed(const PolicyMemory& m, Role r, int cycle_allowance) {
  auto it = m.failed_open.find(r);
  int failed = it == m.failed_open.end() ? 0 : it->second;
  auto asked = m.open_asked.find(r);
  if (asked != m.open_asked.end()) failed = std::max(failed, asked->second - cycle_allowance);
  return failed;
}

Question Ask(QuestionKind kind, Role role, const std::map<Role, std::string>& known) {
  Question q;
  q.kind = kind;
  q.role = role;
  q.known = known;
  return q;
}

// Appends the values the worker named for `role` that `options` lacks (a
// denied one too: the worker may have said "no" by mistake).
void AddNamed(const BeliefState& belief, Role role, std::vector<std::string>* options) {
  for (const std::string& v : belief.named(role))
    if (std::find(options->begin(), options->end(), v) == options->end()) options->push_back(v);
}

// Open question for `role`, a short list when the belief sits on a few values,
// or the full ranked list once open questions failed often enough.
Question OpenOrChoose(Role role, const BeliefState& belief, const PolicyConfig& config, const PolicyMemory& memory,
                      const std::map<Role, std::string>& known) {
  int failed = Failed(memory, role, config.open_asks_before_choice);
  if (std::vector<std::string> few = ShortList(belief, role, config); !few.empty()) {
    Question q = Ask(QuestionKind::kChooseRole, role, known);
    q.options = few;
    AddNamed(belief, role, &q.options);
    q.variant = 1;  // "Which of these do you mean?"
    return q;
  }
  if (failed >= config.open_asks_before_choice) {
    Question q = Ask(QuestionKind::kChooseRole, role, known);
    // Denied values too (last): one wrong "no" must not leave the list without the right value.
    for (const auto& [value, mass] : belief.Ranked(role, /*with_denied=*/true)) {
      if (static_cast<int>(q.options.size()) >= config.max_choice_options) break;
      q.options.push_back(value);
    }
    AddNamed(belief, role, &q.options);
    return q;
  }
  Question q = Ask(QuestionKind::kOpenRole, role, known);
  q.variant = failed;
  q.ambiguous = failed > 0 && memory.ambiguous_open.count(role) > 0;
  return q;
}

}  // namespace

std::vector<std::string> ShortList(const BeliefState& belief, Role role, const PolicyConfig& config) {
  const auto ranked = belief.Ranked(role);
  if (ranked.size() < 2 || ranked.front().second <= 0) return {};
  const double floor = config.short_list_ratio * ranked.front().second;
  std::vector<std::string> few;
  for (const auto& [value, mass] : ranked) {
    if (mass < floor) break;
    few.push_back(value);
  }
  if (few.size() < 2 || static_cast<int>(few.size()) > config.short_list_size) return {};
  return few;
}

Question NextQuestion(const BeliefState& belief, const PolicyConfig& config, const PolicyMemory& memory) {
  const auto known = ConfidentRoles(belief, config);
  auto [action, action_mass] = belief.Top(Role::kAction);
  const bool action_known = known.count(Role::kAction) > 0;

  if (!action_known) {
    // Asked for the task more than three times in all: the list, not a fourth open question.
    auto asked = memory.open_asked.find(Role::kAction);
    const int task_asks = asked == memory.open_asked.end() ? 0 : asked->second;
    const int failed_task = std::max(memory.failed_open_task, task_asks >= 3 ? 2 : 0);
    if (failed_task == 0) return Ask(QuestionKind::kOpenTask, Role::kAction, known);
    // A command read as more than one kind of task ("move": go, or move
    // something) was understood: which kind, from the short list, not "tell
    // me in another way".
    const bool kinds_named =
        memory.ambiguous_open.count(Role::kAction) && !ShortList(belief, Role::kAction, config).empty();
    if (failed_task == 1 && !kinds_named) return Ask(QuestionKind::kRephraseTask, Role::kAction, known);
    return OpenOrChoose(Role::kAction, belief, config, memory, known);
  }

  const std::vector<Role>& needed = RolesOfAction(action);
  bool all_confirmed = belief.confirmed(Role::kAction), all_known = true;
  for (Role r : needed) {
    all_confirmed = all_confirmed && belief.confirmed(r);
    all_known = all_known && known.count(r);
  }
  std::map<Role, std::string> task;  // the task as the belief has it, limited to this action's roles
  task[Role::kAction] = action;
  for (Role r : needed)
    if (known.count(r)) task[r] = known.at(r);
  if (all_confirmed) return Ask(QuestionKind::kDone, Role::kAction, task);
  if (all_known && !memory.task_denied) return Ask(QuestionKind::kConfirmTask, Role::kAction, task);

  if (!belief.confirmed(Role::kAction) && (memory.task_denied || !config.implicit_action)) {
    Question q = Ask(QuestionKind::kConfirmRole, Role::kAction, task);
    q.value = action;
    return q;
  }
  // The least-confident unconfirmed role of the action.
  Role target = needed.front();
  double lowest = 2;
  for (Role r : needed) {
    if (belief.confirmed(r)) continue;
    double mass = belief.Top(r).second;
    if (mass < lowest) {
      lowest = mass;
      target = r;
    }
  }
  if (known.count(target)) {
    Question q = Ask(QuestionKind::kConfirmRole, target, task);
    q.value = known.at(target);
    return q;
  }
  return OpenOrChoose(target, belief, config, memory, task);
}

}  // namespace gda::dialog
