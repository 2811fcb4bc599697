// The BeliefState is the agent's belief over the task: for each role a
// distribution over the constants that can fill it plus the unknown value ∅.
// An utterance's grounded parses give per-role distributions B_x and each
// mentioned role moves to (1-ρ)B + ρB_x; a confirmed value takes all of its
// role's mass; a denied value gets zero (and stays zero) and the rest is
// renormalised. Plain value; saves to and restores from JSON exactly.
#ifndef GDA_AGENT_DIALOG_BELIEF_STATE_H_
#define GDA_AGENT_DIALOG_BELIEF_STATE_H_

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>

#include "agent/dialog/roles.h"
#include "agent/util/status.h"

namespace gda::dialog {

struct BeliefConfig {
  double unknown_prior = 0.5;         // mass on ∅ at the start, for every role but the action
  double action_unknown_prior = 0.5;  // mass on ∅ for the action
  double rho = 0.5;                   // interpolation weight of a clarification's B_x
  double rho_first = 0.5;             // ... of the opening command's B_x
};

class BeliefState {
 public:
  BeliefState() = default;
  // Spreads each role's non-∅ mass uniformly over its candidates.
  BeliefState(const RoleCandidates& candidates, const BeliefConfig& config);

  // B <- (1-rho) B + rho B_x for each role in `bx` (whose values sum to 1).
  // Confirmed roles do not move; denied values stay at zero.
  void Update(const RoleDistributions& bx, double rho);
  void Confirm(Role role, const std::string& value);
  void Deny(Role role, const std::string& value);

  // The most believed value other than ∅ and its mass (("", 0) when none).
  std::pair<std::string, double> Top(Role role) const;
  double Mass(Role role, const std::string& value) const;
  double UnknownMass(Role role) const { return Mass(role, kUnknownValue); }
  const RoleDistribution& Of(Role role) const { return roles_.at(role); }
  // Values of `role` other than ∅ ranked by mass, best first, skipping denied ones.
  std::vector<std::pair<std::string, double>> Ranked(Role role) const;
  bool confirmed(Role role) const { return confirmed_.count(role) > 0; }
  bool denied(Role role, const std::string& value) const;

  nlohmann::json ToJson() const;
  static Result<BeliefState> FromJson(const nlohmann::json& j);

 private:
  void Renormalise(Role role);

  std::map<Role, RoleDistribution> roles_;
  std::set<Role> confirmed_;
  std::map<Role, std::set<std::string>> denied_;
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_BELIEF_STATE_H_
