#include "agent/dialog/belief_state.h"

#include <algorithm>

namespace gda::dialog {

int BeliefState::RoleMass::Find(const std::string& value) const {
  if (!values) return -1;
  auto it = std::lower_bound(values->begin(), values->end(), value);
  return it != values->end() && *it == value ? static_cast<int>(it - values->begin()) : -1;
}

size_t BeliefState::RoleMass::Slot(const std::string& value) {
  if (!values) values = std::make_shared<const std::vector<std::string>>();
  auto it = std::lower_bound(values->begin(), values->end(), value);
  const size_t i = static_cast<size_t>(it - values->begin());
  if (it != values->end() && *it == value) return i;
  auto grown = std::make_shared<std::vector<std::string>>(*values);  // other copies keep theirs
  grown->insert(grown->begin() + static_cast<std::ptrdiff_t>(i), value);
  values = std::move(grown);
  mass.insert(mass.begin() + static_cast<std::ptrdiff_t>(i), 0.0);
  return i;
}

BeliefState::BeliefState(const RoleCandidates& candidates, const BeliefConfig& config) : config_(config) {
  for (Role role : kAllRoles) {
    const auto& candidate_values = candidates.For(role);
    double unknown = role == Role::kAction ? config.action_unknown_prior : config.unknown_prior;
    auto values = std::make_shared<std::vector<std::string>>(candidate_values);
    values->push_back(kUnknownValue);
    std::sort(values->begin(), values->end());
    values->erase(std::unique(values->begin(), values->end()), values->end());
    RoleMass& d = Of(role);
    d.mass.assign(values->size(), (1.0 - unknown) / static_cast<double>(candidate_values.size()));
    d.values = std::move(values);
    d.mass[static_cast<size_t>(d.Find(kUnknownValue))] = candidate_values.empty() ? 1.0 : unknown;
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
    RoleMass& d = Of(role);
    for (double& mass : d.mass) mass *= (1.0 - rho * spoken);
    for (const auto& [value, mass] : dist) {
      if (value == kUnknownValue) continue;
      d.mass[d.Slot(value)] += rho * mass;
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
  RoleMass& d = Of(role);
  for (double& mass : d.mass) mass = 0;
  d.mass[d.Slot(value)] = 1.0;
  confirmed_.insert(role);
  if (auto den = denied_.find(role); den != denied_.end()) den->second.erase(value);
}

void BeliefState::Deny(Role role, const std::string& value) {
  Changed(role);
  denied_[role].insert(value);
  confirmed_.erase(role);
  RoleMass& d = Of(role);
  if (int i = d.Find(value); i >= 0) d.mass[static_cast<size_t>(i)] *= config_.denial_keep;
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
  RoleMass& d = Of(role);
  double total = 0;
  for (double mass : d.mass) total += mass;
  if (total <= 0) {
    // Everything was denied: all belief goes back to "unknown".
    d.mass[d.Slot(kUnknownValue)] = 1.0;
    return;
  }
  for (double& mass : d.mass) mass /= total;
}

std::pair<std::string, double> BeliefState::Top(Role role) const {
  std::optional<std::pair<std::string, double>>& cached = top_[static_cast<size_t>(role)];
  if (cached) return *cached;
  const RoleMass& d = Of(role);
  auto den = denied_.find(role);
  const std::set<std::string>* denied_values = den == denied_.end() || den->second.empty() ? nullptr : &den->second;
  int best = -1;
  double best_mass = 0.0;
  for (size_t i = 0; i < d.mass.size(); ++i) {
    const std::string& v = (*d.values)[i];
    if (d.mass[i] > best_mass && v != kUnknownValue && !(denied_values && denied_values->count(v)))
      best = static_cast<int>(i), best_mass = d.mass[i];
  }
  cached = best >= 0 ? std::make_pair((*d.values)[static_cast<size_t>(best)], best_mass)
                     : std::make_pair(std::string(kUnknownValue), 0.0);
  return *cached;
}

double BeliefState::Mass(Role role, const std::string& value) const {
  const RoleMass& d = Of(role);
  const int i = d.Find(value);
  return i < 0 ? 0.0 : d.mass[static_cast<size_t>(i)];
}

std::vector<std::pair<std::string, double>> BeliefState::Ranked(Role role, bool with_denied) const {
  std::vector<std::pair<std::string, double>> out, denied_values;
  const RoleMass& d = Of(role);
  for (size_t i = 0; i < d.mass.size(); ++i) {
    const std::string& v = (*d.values)[i];
    if (v == kUnknownValue) continue;
    if (!denied(role, v)) out.push_back({v, d.mass[i]});
    else if (with_denied) denied_values.push_back({v, d.mass[i]});
  }
  auto by_mass = [](const auto& a, const auto& b) { return a.second > b.second; };
  std::stable_sort(out.begin(), out.end(), by_mass);
  std::stable_sort(denied_values.begin(), denied_values.end(), by_mass);
  out.insert(out.end(), denied_values.begin(), denied_values.end());
  return out;
}

nlohmann::json BeliefState::ToJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (Role role : kAllRoles) {
    const RoleMass& d = Of(role);
    if (!d.values) continue;
    nlohmann::json mass = nlohmann::json::object();
    for (size_t i = 0; i < d.mass.size(); ++i) mass[(*d.values)[i]] = d.mass[i];
    nlohmann::json r = {{"mass", std::move(mass)}, {"confirmed", confirmed(role)}};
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
      RoleMass& d = b.Of(*role);
      auto values = std::make_shared<std::vector<std::string>>();
      d.mass.clear();
      for (const auto& [value, mass] : it->at("mass").items()) {  // a JSON object's keys are sorted
        values->push_back(value);
        d.mass.push_back(mass.get<double>());
      }
      d.values = std::move(values);
      if (it->at("confirmed").get<bool>()) b.confirmed_.insert(*role);
      for (const auto& v : it->at("denied")) b.denied_[*role].insert(v.get<std::string>());
      if (it->contains("named"))  // absent in states saved before it existed
        for (const auto& v : it->at("named")) b.named_[*role].push_back(v.get<std::string>());
    }
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("belief: ") + e.what());
  }
  for (Role r : kAllRoles)
    if (!b.Of(r).values) return Status::InvalidArgument(std::string("belief: missing role ") + RoleName(r));
  return b;
}

}  // namespace gda::dialog
