#include "server/hit/stored_turn.h"

#include <vector>

#include "server/store/turn_record.h"

namespace gda::hit {

void WriteStoredBelief(const dialog::BeliefState& belief, std::string* out) {
  thread_local std::vector<store::StoredBeliefRole> roles;
  roles.clear();
  belief.ForEachRole([&](dialog::Role role, const std::vector<std::string>& values, const std::vector<double>& mass,
                         bool confirmed, const std::set<std::string>* denied, const std::vector<std::string>* named) {
    roles.push_back({dialog::RoleName(role), &values, &mass, confirmed, denied, named});
  });
  store::WriteStoredBelief(roles, out);
}

void WriteStoredUnderstanding(const dialog::UnderstandingRecord& u, std::string* out) {
  thread_local store::StoredUnderstanding s;
  s.tokens = &u.tokens;
  s.unknown_words = &u.unknown_words;
  s.perceptual_predicates = &u.perceptual_predicates;
  s.yes_no = u.yes_no;
  s.readings.clear();
  for (const dialog::UnderstandingRecord::ReadingRecord& r : u.readings)
    s.readings.push_back({r.category, r.form, r.score, r.weight, &r.groundings});
  s.bx.clear();
  for (const auto& [role, dist] : u.bx) s.bx.push_back({dialog::RoleName(role), &dist});
  store::WriteStoredUnderstanding(s, out);
}

}  // namespace gda::hit
