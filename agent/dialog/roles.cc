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

std::vector<Role> RolesOfAction(const std::string& action) {
  std::vector<Role> out;
  for (const std::string& name : world::RolesOf(action)) out.push_back(*RoleFromName(name));
  return out;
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
