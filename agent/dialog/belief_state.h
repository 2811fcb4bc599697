// The BeliefState is the agent's belief over the task: for each role a
// distribution over the constants that can fill it plus the unknown value ∅.
// An utterance's grounded parses give per-role distributions B_x and each
// mentioned role moves to (1-ρ)B + ρB_x; a confirmed value takes all of its
// role's mass. A denial lowers a value (to zero by default, as the paper) and
// keeps it out of Top() and confirmations, but does not bury it: an utterance
// that names it again, or a pick of it, lifts the denial, and choice lists
// still offer it (last). Plain value; saves to and restores from JSON exactly.
// Top() is kept per role until the role's mass or denials change (the policy
// asks for it several times a turn; the walk over a cold map was ~3 % of a
// served turn), so even const calls write that cache: not for concurrent use.
// Each role's distribution is two flat arrays, values in a map's key order and
// their masses, the values shared by copies: a served turn walked, copied and
// freed ~100 map nodes of cold memory several times (the replay after a
// concept answer, the record, the state).
#ifndef GDA_AGENT_DIALOG_BELIEF_STATE_H_
#define GDA_AGENT_DIALOG_BELIEF_STATE_H_

#include <array>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "agent/dialog/roles.h"
#include "agent/util/status.h"

namespace gda::dialog {

struct BeliefConfig {
  double unknown_prior = 0.5;         // mass on ∅ at the start, for every role but the action
  double action_unknown_prior = 0.5;  // mass on ∅ for the action
  double rho = 0.5;                   // interpolation weight of a clarification's B_x
  double rho_first = 0.5;             // ... of the opening command's B_x
  double denial_keep = 0.0;           // share of its mass a denied value keeps (the paper: 0)
  // Share of an utterance's B_x for a role at which the utterance names that
  // value: a named value is offered in every choice list of its role, and a
  // denied one named again is no longer denied.
  double name_share = 0.5;
};

class BeliefState {
 public:
  BeliefState() = default;
  // Spreads each role's non-∅ mass uniformly over its candidates.
  BeliefState(const RoleCandidates& candidates, const BeliefConfig& config);

  // B <- (1-rho) B + rho B_x for each role in `bx` (whose values sum to 1).
  // Confirmed roles do not move. A value holding at least name_share of a
  // role's B_x is named: it joins named(role) and loses any denial.
  void Update(const RoleDistributions& bx, double rho);
  // All of the role's mass on `value`; a denial of it is lifted.
  void Confirm(Role role, const std::string& value);
  // Scales `value`'s mass by denial_keep, renormalises, unconfirms the role.
  void Deny(Role role, const std::string& value);

  // The most believed value other than ∅ that is not denied, and its mass (("", 0) when none).
  std::pair<std::string, double> Top(Role role) const;
  double Mass(Role role, const std::string& value) const;
  double UnknownMass(Role role) const { return Mass(role, kUnknownValue); }
  // Values of `role` other than ∅ ranked by mass, best first: values not
  // denied, then (with `with_denied`) the denied ones, also by mass.
  std::vector<std::pair<std::string, double>> Ranked(Role role, bool with_denied = false) const;
  bool confirmed(Role role) const { return confirmed_.count(role) > 0; }
  bool denied(Role role, const std::string& value) const;
  // Values an utterance named for `role`, in the order first named.
  std::vector<std::string> named(Role role) const;

  nlohmann::json ToJson() const;
  // What ToJson() writes, role by role, for a writer that builds no JSON:
  // f(role, values (sorted, ∅ "" first), their masses, confirmed, denied values (sorted) or null, named values or null).
  template <class F>
  void ForEachRole(F f) const {
    for (Role role : kAllRoles) {
      const RoleMass& d = roles_[static_cast<size_t>(role)];
      if (!d.values) continue;
      auto den = denied_.find(role);
      auto nam = named_.find(role);
      f(role, *d.values, d.mass, confirmed(role), den == denied_.end() ? nullptr : &den->second,
        nam == named_.end() ? nullptr : &nam->second);
    }
  }
  // `config` gives denial_keep and name_share (they are the agent's, not the state's).
  static Result<BeliefState> FromJson(const nlohmann::json& j, const BeliefConfig& config = BeliefConfig{});

 private:
  // One role's distribution: values sorted as a map's keys, the mass of
  // values[i] at mass[i]. Copies share `values`; a value that joins copies them.
  struct RoleMass {
    std::shared_ptr<const std::vector<std::string>> values;
    std::vector<double> mass;
    // The index of `value`, or -1.
    int Find(const std::string& value) const;
    // The index of `value`, added with mass 0 where absent.
    size_t Slot(const std::string& value);
  };
  RoleMass& Of(Role role) { return roles_[static_cast<size_t>(role)]; }
  const RoleMass& Of(Role role) const { return roles_[static_cast<size_t>(role)]; }
  void Renormalise(Role role);
  // Forgets the cached Top() of `role` (every mutation of its mass or denials calls it).
  void Changed(Role role) { top_[static_cast<size_t>(role)].reset(); }

  BeliefConfig config_;
  std::array<RoleMass, kAllRoles.size()> roles_;  // by Role; values null until set
  std::set<Role> confirmed_;
  std::map<Role, std::set<std::string>> denied_;
  std::map<Role, std::vector<std::string>> named_;
  mutable std::array<std::optional<std::pair<std::string, double>>, kAllRoles.size()> top_;
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_BELIEF_STATE_H_
