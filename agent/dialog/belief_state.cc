#include "agent/dialog/belief_state.h"

#include <algorithm>

namespace gda::dialog {

BeliefState::BeliefState(const RoleCandidates& candidates, const BeliefConfig& config) : config_(config) {
  for (Role role : kAllRoles) {
    const auto& values = candidates.For(role);
    double unknown = role == Role::kAction ? config.action_unknown_prior : config.unknown_prior;
    RoleDistribution& d = roles_[role];
    d[kUnknownValue] = values.empty() ? 1.0 : unknown;
    for (const std::string& v : values) d[v] = (1.0 - unknown) / static_cast<double>(values.size());
  }
}

void BeliefState::Update(const RoleDistributions& bx, double rho) {
  for (const auto& [role, dist] : bx) {
    if (confirmed(role) || dist.empty()) continue;
    // Silence is not evidence: readings that do not speak about the role
    // (its ∅ share of B_x) leave it as it was; the rest moves by rho. Mixing
    // the ∅ share in (the paper's update) let a one-in-a-thousand command
    // reading of "robert 's office" halve a settled walk and re-ask the task.
    auto silent = dist.find(kUnknownValue);
    const double spoken = 1.0 - (silent == dist.end() ? 0.0 : silent->second);
    if (spoken <= 1e-12) continue;
    Changed(role);
    RoleDistribution& d = roles_[role];
    for (auto& [value, mass] : d) mass *= (1.0 - rho * spoken);
    for (const auto& [value, mass] : dist) {
      if (value == kUnknownValue) continue;
      d[value] += rho * mass;
      if (mass <= config_.name_share) continue;
      // Named: a worker who says it again after a wrong "no" gets it back.
      if (auto den = denied_.find(role); den != denied_.end()) den->second.erase(value);
      std::vector<std::string>& named = named_[role];
      if (std::find(named.begin(), named.end(), value) == named.end()) named.push_back(value);
    }
    Renormalise(role);
  }
}

void BeliefState::Confirm(Role role, const std::string& value) {
  Changed(role);
  RoleDistribution& d = roles_[role];
  for (auto& [v, mass] : d) mass = 0;
  d[value] = 1.0;
  confirmed_.insert(role);
  if (auto den = denied_.find(role); den != denied_.end()) den->second.erase(value);
}

void BeliefState::Deny(Role role, const std::string& value) {
  Changed(role);
  denied_[role].insert(value);
  confirmed_.erase(role);
  RoleDistribution& d = roles_[role];
  if (auto it = d.find(value); it != d.end()) it->second *= config_.denial_keep;
  Renormalise(role);
}

bool BeliefState::denied(Role role, const std::string& value) const {
  auto it = denied_.find(role);
  return it != denied_.end() && it->second.count(value);
}

std::vector<std::string> BeliefState::named(Role role) const {
  auto it = named_.find(role);
  return it == named_.end() ? std::vector<std::string>{} : it->second;
}

void BeliefState::Renormalise(Role role) {
  RoleDistribution& d = roles_[role];
  double total = 0;
  for (const auto& [v, mass] : d) total += mass;
  if (total <= 0) {
    // Everything was denied: all belief goes back to "unknown".
    d[kUnknownValue] = 1.0;
    return;
  }
  for (auto& [v, mass] : d) mass /= total;
}

std::pair<std::string, double> BeliefState::Top(Role role) const {
  std::optional<std::pair<std::string, double>>& cached = top_[static_cast<size_t>(role)];
  if (cached) return *cached;
  const RoleDistribution& d = roles_.at(role);
  auto den = denied_.find(role);
  const std::set<std::string>* denied_values = den == denied_.end() || den->second.empty() ? nullptr : &den->second;
  const std::pair<const std::string, double>* best = nullptr;
  double best_mass = 0.0;
  for (const auto& entry : d)
    if (entry.second > best_mass && entry.first != kUnknownValue && !(denied_values && denied_values->count(entry.first)))
      best = &entry, best_mass = entry.second;
  cached = best ? std::make_pair(best->first, best_mass) : std::make_pair(std::string(kUnknownValue), 0.0);
  return *cached;
}

double BeliefState::Mass(Role role, const std::string& value) const {
  const RoleDistribution& d = roles_.at(role);
  auto it = d.find(value);
  return it == d.end() ? 0.0 : it->second;
}

std::vector<std::pair<std::string, double>> BeliefState::Ranked(Role role, bool with_denied) const {
  std::vector<std::pair<std::string, double>> out, denied_values;
  for (const auto& [v, mass] : roles_.at(role)) {
    if (v == kUnknownValue) continue;
    if (!denied(role, v)) out.push_back({v, mass});
    else if (with_denied) denied_values.push_back({v, mass});
  }
  auto by_mass = [](const auto& a, const auto& b) { return a.second > b.second; };
  std::stable_sort(out.begin(), out.end(), by_mass);
  std::stable_sort(denied_values.begin(), denied_values.end(), by_mass);
  out.insert(out.end(), denied_values.begin(), denied_values.end());
  return out;
}

nlohmann::json BeliefState::ToJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [role, dist] : roles_) {
    nlohmann::json r = {{"mass", dist}, {"confirmed", confirmed(role)}};
    auto den = denied_.find(role);
    r["denied"] = den == denied_.end() ? std::vector<std::string>{} : std::vector<std::string>(den->second.begin(), den->second.end());
    r["named"] = named(role);
    j[RoleName(role)] = std::move(r);
  }
  return j;
}

Result<BeliefState> BeliefState::FromJson(const nlohmann::json& j, const BeliefConfig& config) {
  BeliefState b;
  b.config_ = config;
  try {
    for (auto it = j.begin(); it != j.end(); ++it) {
      auto role = RoleFromName(it.key());
      if (!role) return Status::InvalidArgument("belief: unknown role '" + it.key() + "'");
      b.roles_[*role] = it->at("mass").get<RoleDistribution>();
      if (it->at("confirmed").get<bool>()) b.confirmed_.insert(*role);
      for (const auto& v : it->at("denied")) b.denied_[*role].insert(v.get<std::string>());
      if (it->contains("named"))  // absent in states saved before it existed
        for (const auto& v : it->at("named")) b.named_[*role].push_back(v.get<std::string>());
    }
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("belief: ") + e.what());
  }
  for (Role r : kAllRoles)
    if (!b.roles_.count(r)) return Status::InvalidArgument(std::string("belief: missing role ") + RoleName(r));
  return b;
}

}  // namespace gda::dialog
