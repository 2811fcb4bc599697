// A CategoryTable interns CCG syntactic categories: atomic ones (M, NP, N, PP,
// C, ...) and slashed ones X/Y (argument to the right) and X\Y (to the left),
// so that a category is an int. Slashes associate to the left as in the
// lexicon: N/NP\N is (N/NP)\N. Not thread-safe for interning.
#ifndef GDA_AGENT_PARSER_CATEGORY_H_
#define GDA_AGENT_PARSER_CATEGORY_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "agent/util/status.h"

namespace gda::parser {

using CategoryId = int32_t;
inline constexpr CategoryId kNoCategory = -1;

enum class Slash : uint8_t { kNone, kForward, kBackward };

class CategoryTable {
 public:
  CategoryId Atomic(std::string_view name);
  CategoryId Complex(CategoryId result, Slash slash, CategoryId arg);
  // Parses "M/PP/NP", "N\N/NP", "(N\N)/(N\N)"; errors name the column.
  Result<CategoryId> Parse(std::string_view text);
  std::string ToString(CategoryId c) const;

  bool IsAtomic(CategoryId c) const { return nodes_[c].slash == Slash::kNone; }
  Slash slash(CategoryId c) const { return nodes_[c].slash; }
  CategoryId result(CategoryId c) const { return nodes_[c].result; }
  CategoryId arg(CategoryId c) const { return nodes_[c].arg; }
  // A hash of the category's text: the same across processes and tables, so
  // features keyed by it survive saving and loading a model.
  uint64_t StableHash(CategoryId c) const { return nodes_[c].stable_hash; }
  size_t size() const { return nodes_.size(); }

 private:
  struct Node {
    Slash slash = Slash::kNone;
    CategoryId result = kNoCategory;
    CategoryId arg = kNoCategory;
    std::string text;
    uint64_t stable_hash = 0;
  };
  Result<CategoryId> ParseAt(std::string_view text, size_t* pos, int depth);
  Result<CategoryId> ParsePrimary(std::string_view text, size_t* pos, int depth);

  std::vector<Node> nodes_;
  std::unordered_map<std::string, CategoryId> index_;  // by text
  // Complex categories by (result, slash, arg): the parser asks for them in
  // its inner loop, where building the text to look up cost more than a rule.
  std::unordered_map<uint64_t, CategoryId> complex_index_;
};

// FNV-1a over bytes: stable across runs and platforms.
uint64_t StableStringHash(std::string_view s);

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_CATEGORY_H_
