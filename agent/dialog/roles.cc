#include "agent/dialog/roles.h"

namespace gda::dialog {

const char* RoleName(Role role) {
  switch (role) {
    case Role::kAction: return "action";
    case Role::kPatient: return "patient";
    case Role::kRecipient: return "recipient";
    case Role::kSource: return "source";
    case Role::kGoal: return "goal";
  }
  return "?";
}

std::optional<Role> RoleFromName(const std::string& name) {
  for (Role r : kAllRoles)
    if (name == RoleName(r)) return r;
  return std::nullopt;
}

const std::vector<Role>& RolesOfAction(const std::string& action) {
  // Built once: grounding asks for every denotation (a vector built per call was 4 % of a served turn).
  static const std::map<std::string, std::vector<Role>, std::less<>> kByAction = [] {
    std::map<std::string, std::vector<Role>, std::less<>> by_action;
    for (const auto& [name, roles] : world::ActionRoles())
      for (const std::string& role : roles) by_action[name].push_back(*RoleFromName(role));
    return by_action;
  }();
  static const std::vector<Role> kNone;
  auto it = kByAction.find(action);
  return it == kByAction.end() ? kNone : it->second;
}

const std::vector<std::string>& RoleCandidates::For(Role role) const {
  switch (role) {
    case Role::kAction: return actions;
    case Role::kPatient: return items;
    case Role::kRecipient: return people;
    case Role::kSource:
    case Role::kGoal: return rooms;
  }
  return actions;
}

}  // namespace gda::dialog
