#include "agent/perception/label_set.h"

#include <algorithm>
#include <cctype>

#include "agent/util/strings.h"
#include "agent/world/csv_reader.h"

namespace gda::perception {

void LabelSet::Add(const std::string& predicate, int oidx, bool applies) {
  LabelVotes& v = votes[predicate][oidx];
  (applies ? v.positive : v.negative) += 1;
}

void LabelSet::Set(const std::string& predicate, int oidx, int positive, int negative) {
  if (positive + negative == 0) {
    auto it = votes.find(predicate);
    if (it == votes.end()) return;
    it->second.erase(oidx);
    if (it->second.empty()) votes.erase(it);
    return;
  }
  votes[predicate][oidx] = {positive, negative};
}

LabelSet LabelSet::Restrict(const std::set<int>& keep) const {
  LabelSet out;
  for (const auto& [predicate, objects] : votes)
    for (const auto& [oidx, v] : objects)
      if (keep.count(oidx)) out.votes[predicate][oidx] = v;
  return out;
}

std::vector<int> LabelSet::Objects() const {
  std::set<int> all;
  for (const auto& [predicate, objects] : votes)
    for (const auto& [oidx, v] : objects) all.insert(oidx);
  return {all.begin(), all.end()};
}

int LabelSet::CountClass(const std::string& predicate, int cls) const {
  auto it = votes.find(predicate);
  if (it == votes.end()) return 0;
  int n = 0;
  for (const auto& [oidx, v] : it->second) n += v.Majority() == cls;
  return n;
}

LabelSet LabelSet::FromAnnotations(const std::vector<world::Annotation>& annotations) {
  LabelSet out;
  for (const world::Annotation& a : annotations) out.Add(a.predicate, a.oidx, a.label);
  return out;
}

Result<LabelSet> LoadLabelFile(const std::string& path, const world::ObjectSet& objects) {
  auto table = world::ReadCsv(path, {"oidx", "predicate", "label"});
  if (!table.ok()) return table.status();
  LabelSet out;
  for (const world::CsvRow& row : table->rows) {
    auto oidx = ParseInt(row.fields[0]);
    if (!oidx || !objects.Find(*oidx)) return Status::AtLine(path, row.line, "unknown object '" + row.fields[0] + "'");
    const std::string& word = row.fields[1];
    bool ok = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
      return std::islower(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!ok) return Status::AtLine(path, row.line, "predicate '" + word + "' must be lower-case letters, '_' or '-'");
    if (row.fields[2] != "0" && row.fields[2] != "1")
      return Status::AtLine(path, row.line, "label must be 0 or 1, not '" + row.fields[2] + "'");
    out.Add(word, *oidx, row.fields[2] == "1");
  }
  return out;
}

}  // namespace gda::perception
