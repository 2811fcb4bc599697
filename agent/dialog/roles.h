// The semantic roles a task has (action, patient, recipient, source, goal),
// which constants can fill each, and how a grounded denotation assigns values
// to roles: walk(g), bring(p, r), move(p, s, g), or an atom answering a role.
#ifndef GDA_AGENT_DIALOG_ROLES_H_
#define GDA_AGENT_DIALOG_ROLES_H_

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "agent/world/tasks.h"

namespace gda::dialog {

enum class Role { kAction, kPatient, kRecipient, kSource, kGoal };
inline constexpr std::array<Role, 5> kAllRoles = {Role::kAction, Role::kPatient, Role::kRecipient, Role::kSource,
                                                  Role::kGoal};

const char* RoleName(Role role);  // "action", "patient", ...
std::optional<Role> RoleFromName(const std::string& name);
// The roles an action needs besides the action itself (walk: goal; bring: patient, recipient; ...).
const std::vector<Role>& RolesOfAction(const std::string& action);

// The constants that may fill each role, by kind of atom.
struct RoleCandidates {
  std::vector<std::string> actions = {"walk", "bring", "move"};
  std::vector<std::string> items;   // the objects a task may involve: "oidx_6", ...
  std::vector<std::string> people;  // "b", "d", ...
  std::vector<std::string> rooms;   // "3402", ...
  const std::vector<std::string>& For(Role role) const;
};

// A distribution over the values of one role (constants; "" is the unknown value).
using RoleDistribution = std::map<std::string, double>;
using RoleDistributions = std::map<Role, RoleDistribution>;

// The unknown value, written ∅ in the paper.
inline const std::string kUnknownValue;

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_ROLES_H_
