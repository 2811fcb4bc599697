// An Ontology is the typed vocabulary of the semantic language: a TypeTable and
// named constants with their types, some marked commutative ('*' in the file),
// loaded from `name:type` lines (ont.lex). It owns its types and constants and
// may grow (new words become new predicates). Not thread-safe for mutation.
#ifndef GDA_AGENT_SEMANTICS_ONTOLOGY_H_
#define GDA_AGENT_SEMANTICS_ONTOLOGY_H_

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "agent/semantics/type_table.h"
#include "agent/util/status.h"

namespace gda::semantics {

using ConstId = int32_t;

struct Constant {
  std::string name;
  TypeId type = kNoType;
  bool commutative = false;
};

class Ontology {
 public:
  // Reads an ontology file; errors read "path:line: what is wrong".
  static Result<Ontology> Load(const std::string& path);
  // Parses ontology text; `source` names it in errors.
  static Result<Ontology> Parse(std::string_view text, const std::string& source);

  // Adds a constant. Re-adding a name with the same type and flag is a no-op
  // returning the existing id; a conflicting type is an error.
  Result<ConstId> Add(std::string_view name, TypeId type, bool commutative);
  std::optional<ConstId> Find(std::string_view name) const;
  const Constant& constant(ConstId id) const { return constants_[id]; }
  size_t size() const { return constants_.size(); }

  TypeTable& types() { return types_; }
  const TypeTable& types() const { return types_; }

  // The choice constant for entity type X, i.e. one of type <<X,t>,X> (a_i for
  // items, a_l for locations), or nullopt if the ontology has none.
  std::optional<ConstId> ChoiceFor(TypeId entity) const;

  // The ontology in its file notation, one constant per line.
  std::string ToString() const;

 private:
  TypeTable types_;
  std::vector<Constant> constants_;
  std::unordered_map<std::string, ConstId> index_;
};

// True when `name` is a legal constant or variable name ([A-Za-z0-9_]+, not a
// keyword of the term notation).
bool IsValidName(std::string_view name);

}  // namespace gda::semantics

#endif  // GDA_AGENT_SEMANTICS_ONTOLOGY_H_
