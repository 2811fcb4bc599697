// Features of a CCG derivation for the linear parse model: which lexical entry
// a token used (or borrowed from a similar word), which combinator applied to
// which categories, which tokens were skipped, the root category, and the
// predicate-argument pairs of the root's logical form. Keys are 64-bit hashes
// of stable names (entry lines, category text, constant names), so weights
// survive saving, loading and lexicon growth. Stateless; thread-safe.
#ifndef GDA_AGENT_PARSER_FEATURES_H_
#define GDA_AGENT_PARSER_FEATURES_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "agent/parser/category.h"
#include "agent/semantics/term_pool.h"

namespace gda::parser {

// How a chart item was built.
enum class Rule : uint8_t {
  kLexical,          // a lexicon entry for these tokens
  kBorrowed,         // an entry of a word similar to an unknown token
  kConstantName,     // a token that names an ontology entity ("3414a")
  kForwardApply,     // X/Y Y => X
  kBackwardApply,    // Y X\Y => X
  kForwardCompose,   // X/Y Y/Z => X/Z
  kBackwardCompose,  // Y\Z X\Y => X\Z
  kMerge,            // X X => X with and(), for predicates
  kTypeRaise,        // N : P => NP : a_X(lambda x.P(x))
  kSkipLeft,         // the leftmost token is left out
  kSkipRight,        // the rightmost token is left out
};
const char* RuleName(Rule r);

struct Feature {
  uint64_t key;
  float value;
};
using FeatureVector = std::vector<Feature>;

namespace feature {
// Fixed keys with priors in Weights::WithPriors().
inline constexpr uint64_t kSkip = 0x5c1b0001;
inline constexpr uint64_t kBorrowPenalty = 0x5c1b0002;  // value: 1 - similarity
inline constexpr uint64_t kConstantName = 0x5c1b0003;
inline constexpr uint64_t kBorrowRivals = 0x5c1b0004;  // value: ln(1 + rivals)
// Skipping a token with a digit: room numbers ("office 3420") are what the
// worker means, never noise (prior -10; see Weights::WithPriors).
inline constexpr uint64_t kSkipNumber = 0x5c1b0005;
// Skipping a word the lexicon has entries for: one weight for all such words.
// A per-word weight learnt where the word was noise ("the container with red
// top") was applied where it was not ("the top left pod"); whether a known word
// counts is for its entries' weights to say.
inline constexpr uint64_t kSkipKnown = 0x5c1b0006;

uint64_t Combine(uint64_t a, uint64_t b);
uint64_t RuleKey(Rule r);
uint64_t LexicalKey(uint64_t entry_key);
uint64_t BorrowKey(uint64_t token_hash, uint64_t entry_key);
uint64_t RuleCategoriesKey(Rule r, uint64_t left_cat_hash, uint64_t right_cat_hash);
uint64_t SkipWordKey(uint64_t token_hash);
uint64_t RootKey(uint64_t cat_hash);
uint64_t SemanticKey(uint64_t pred_hash, uint32_t position, uint64_t arg_hash);
}  // namespace feature

// Features of one combinator step over categories `left` and `right` (right
// is kNoCategory for unary rules).
void RuleFeatures(const CategoryTable& cats, Rule rule, CategoryId left, CategoryId right, FeatureVector* out);
// Features of a leaf: the entry's key, the token, and for borrowed entries the
// similarity and the number of rival meanings.
void LeafFeatures(Rule rule, uint64_t entry_key, std::string_view token, float similarity, int rivals,
                  FeatureVector* out);
// `known`: the token has lexicon entries of its own (see feature::kSkipKnown).
void SkipFeatures(std::string_view token, bool known, FeatureVector* out);
// Root category and predicate-argument pairs of `canonical` (a canonical term).
void RootFeatures(const CategoryTable& cats, CategoryId root, const semantics::TermPool& pool,
                  semantics::TermId canonical, FeatureVector* out);

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_FEATURES_H_
