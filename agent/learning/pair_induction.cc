#include "agent/learning/pair_induction.h"

#include <map>
#include <set>

#include "agent/parser/tokenizer.h"

namespace gda::learning {

std::string TaskDenotation(const dialog::TaskValues& task) {
  auto action = task.find(dialog::Role::kAction);
  if (action == task.end()) return "";
  std::string d = action->second + "(";
  bool first = true;
  for (dialog::Role r : dialog::RolesOfAction(action->second)) {
    auto v = task.find(r);
    if (v == task.end() || v->second.empty()) return "";
    d += (first ? "" : ", ") + v->second;
    first = false;
  }
  return d + ")";
}

std::string NormalizedUtterance(const std::string& utterance) {
  std::string out;
  for (const std::string& t : parser::Tokenize(utterance)) out += (out.empty() ? "" : " ") + t;
  return out;
}

std::vector<GroundedPair> InducePairs(const std::vector<FinishedDialog>& dialogs, PairInductionStats* stats) {
  PairInductionStats local;
  PairInductionStats& s = stats ? *stats : local;
  std::vector<GroundedPair> candidates;
  for (const FinishedDialog& d : dialogs) {
    ++s.dialogs;
    if (!d.Succeeded()) continue;
    ++s.succeeded;
    const std::string task = TaskDenotation(d.drawn);
    if (task.empty()) continue;
    for (const std::string& c : d.commands)
      if (!NormalizedUtterance(c).empty()) candidates.push_back({c, "M", dialog::Role::kAction, task, d.worker, ""});
    for (const dialog::RoleAnswer& a : d.role_answers) {
      auto v = d.drawn.find(a.role);
      const std::string key = NormalizedUtterance(a.utterance);
      if (v == d.drawn.end() || key.empty()) continue;
      if (YesOrNoWord(key)) {
        ++s.confirmations;
        continue;
      }
      candidates.push_back({a.utterance, "NP", a.role, v->second, d.worker, task});
    }
  }
  // An utterance paired with two denotations of one category says nothing reliable about either.
  std::map<std::pair<std::string, std::string>, std::set<std::string>> meanings;
  for (const GroundedPair& p : candidates) meanings[{p.category, NormalizedUtterance(p.utterance)}].insert(p.denotation);
  std::vector<GroundedPair> kept;
  for (GroundedPair& p : candidates) {
    if (meanings[{p.category, NormalizedUtterance(p.utterance)}].size() > 1) {
      ++s.contradictions;
      continue;
    }
    kept.push_back(std::move(p));
  }
  s.pairs = static_cast<int>(kept.size());
  return kept;
}

}  // namespace gda::learning
