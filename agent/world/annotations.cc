#include "agent/world/annotations.h"

#include <algorithm>
#include <fstream>
#include <set>

#include "agent/util/strings.h"
#include "agent/world/csv_reader.h"

namespace gda::world {

Result<std::vector<std::string>> LoadPredicates(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError(path + ": cannot open file");
  std::vector<std::string> out;
  std::set<std::string> seen;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    std::string word(Trim(line));
    if (word.empty() || word.front() == '#') continue;
    bool ok = std::all_of(word.begin(), word.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
    if (!ok) return Status::AtLine(path, line_no, "predicate '" + word + "' must be lower-case letters, '_' or '-'");
    if (!seen.insert(word).second) return Status::AtLine(path, line_no, "duplicate predicate '" + word + "'");
    out.push_back(word);
  }
  if (out.empty()) return Status::Corruption(path + ": no predicates");
  return out;
}

Result<std::vector<Annotation>> LoadAnnotations(const std::string& path, const std::vector<std::string>& predicates,
                                                const ObjectSet& objects) {
  auto table = ReadCsv(path, {"oidx", "predicate", "label"});
  if (!table.ok()) return table.status();
  std::set<std::string> known(predicates.begin(), predicates.end());
  std::set<std::pair<int, std::string>> seen;
  std::vector<Annotation> out;
  for (const CsvRow& row : table->rows) {
    auto oidx = ParseInt(row.fields[0]);
    if (!oidx || !objects.Find(*oidx)) return Status::AtLine(path, row.line, "unknown object '" + row.fields[0] + "'");
    if (!known.count(row.fields[1])) return Status::AtLine(path, row.line, "unknown predicate '" + row.fields[1] + "'");
    if (row.fields[2] != "0" && row.fields[2] != "1")
      return Status::AtLine(path, row.line, "label must be 0 or 1, not '" + row.fields[2] + "'");
    if (!seen.insert({*oidx, row.fields[1]}).second)
      return Status::AtLine(path, row.line, "object " + row.fields[0] + " already has a label for '" + row.fields[1] + "'");
    out.push_back({*oidx, row.fields[1], row.fields[2] == "1"});
  }
  return out;
}

}  // namespace gda::world
