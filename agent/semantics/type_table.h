// A TypeTable interns the simple types of the semantic language: atomic types
// (c, p, l, a, i, t, ...) and function types <A,B>, so that a type is an int and
// type equality is integer equality. Written as in the lexicon: "<i,<p,a>>".
// Not thread-safe for concurrent interning; reads of existing ids are safe.
#ifndef GDA_AGENT_SEMANTICS_TYPE_TABLE_H_
#define GDA_AGENT_SEMANTICS_TYPE_TABLE_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "agent/util/status.h"

namespace gda::semantics {

using TypeId = int32_t;
inline constexpr TypeId kNoType = -1;

class TypeTable {
 public:
  TypeTable();

  // Interns an atomic type by name (letters, digits, '_').
  TypeId Atomic(std::string_view name);
  // Interns <arg,ret>.
  TypeId Function(TypeId arg, TypeId ret);

  bool IsFunction(TypeId t) const { return nodes_[t].arg != kNoType; }
  TypeId Arg(TypeId t) const { return nodes_[t].arg; }
  TypeId Ret(TypeId t) const { return nodes_[t].ret; }
  // The truth type "t", interned at construction.
  TypeId truth() const { return truth_; }
  // True for t and for function types whose final result is t (predicates),
  // the types that `and` may conjoin.
  bool EndsInTruth(TypeId t) const;
  // Number of arguments before the final non-function result.
  int Arity(TypeId t) const;

  // Parses "i" or "<i,<p,a>>"; an error names the offending column.
  Result<TypeId> Parse(std::string_view text);
  std::string ToString(TypeId t) const;
  // An atomic type's name ("i"), "" for a function type: ToString without building a string.
  const std::string& AtomName(TypeId t) const { return nodes_[t].name; }
  size_t size() const { return nodes_.size(); }

 private:
  struct Node {
    std::string name;  // atomic only
    TypeId arg = kNoType;
    TypeId ret = kNoType;
  };
  Result<TypeId> ParseAt(std::string_view text, size_t* pos, int depth);
  void Write(TypeId t, std::string* out) const;

  std::vector<Node> nodes_;
  std::unordered_map<std::string, TypeId> atomic_index_;
  std::unordered_map<uint64_t, TypeId> function_index_;
  TypeId truth_ = kNoType;
};

// True for characters allowed in names of types, constants and variables.
inline bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace gda::semantics

#endif  // GDA_AGENT_SEMANTICS_TYPE_TABLE_H_
