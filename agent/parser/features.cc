#include "agent/parser/features.h"

#include <algorithm>
#include <cmath>

namespace gda::parser {

using semantics::TermId;
using semantics::TermKind;
using semantics::TermPool;

const char* RuleName(Rule r) {
  switch (r) {
    case Rule::kLexical: return "lex";
    case Rule::kBorrowed: return "borrowed";
    case Rule::kConstantName: return "name";
    case Rule::kForwardApply: return ">";
    case Rule::kBackwardApply: return "<";
    case Rule::kForwardCompose: return ">B";
    case Rule::kBackwardCompose: return "<B";
    case Rule::kMerge: return "merge";
    case Rule::kTypeRaise: return "raise";
    case Rule::kSkipLeft: return "skip<";
    case Rule::kSkipRight: return "skip>";
  }
  return "?";
}

namespace feature {

uint64_t Combine(uint64_t a, uint64_t b) {
  uint64_t z = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
// Each family starts from its own tag so families never share keys.
uint64_t RuleKey(Rule r) { return Combine(0x1001, static_cast<uint64_t>(r)); }
uint64_t LexicalKey(uint64_t entry_key) { return Combine(0x1002, entry_key); }
uint64_t BorrowKey(uint64_t token_hash, uint64_t entry_key) {
  return Combine(Combine(0x1003, token_hash), entry_key);
}
uint64_t RuleCategoriesKey(Rule r, uint64_t l, uint64_t rc) {
  return Combine(Combine(Combine(0x1004, static_cast<uint64_t>(r)), l), rc);
}
uint64_t SkipWordKey(uint64_t token_hash) { return Combine(0x1005, token_hash); }
uint64_t RootKey(uint64_t cat_hash) { return Combine(0x1006, cat_hash); }
uint64_t SemanticKey(uint64_t pred, uint32_t pos, uint64_t arg) {
  return Combine(Combine(Combine(0x1007, pred), pos), arg);
}

}  // namespace feature

void RuleFeatures(const CategoryTable& cats, Rule rule, CategoryId left, CategoryId right, FeatureVector* out) {
  out->push_back({feature::RuleKey(rule), 1.0f});
  uint64_t lh = left == kNoCategory ? 0 : cats.StableHash(left);
  uint64_t rh = right == kNoCategory ? 0 : cats.StableHash(right);
  out->push_back({feature::RuleCategoriesKey(rule, lh, rh), 1.0f});
}

void LeafFeatures(Rule rule, uint64_t entry_key, std::string_view token, float similarity, int rivals,
                  FeatureVector* out) {
  if (rule == Rule::kConstantName) {
    out->push_back({feature::kConstantName, 1.0f});
    return;
  }
  out->push_back({feature::LexicalKey(entry_key), 1.0f});
  if (rule == Rule::kBorrowed) {
    out->push_back({feature::BorrowKey(StableStringHash(token), entry_key), 1.0f});
    out->push_back({feature::kBorrowPenalty, 1.0f - similarity});
    if (rivals > 0) {
      // A contested borrowing costs what skipping the token would, and more:
      // it wins only where a derivation needs the word.
      out->push_back({feature::kSkip, 1.0f});
      out->push_back({feature::kBorrowRivals, std::log(1.0f + static_cast<float>(rivals))});
    }
  }
}

void SkipFeatures(std::string_view token, bool known, FeatureVector* out) {
  out->push_back({feature::kSkip, 1.0f});
  out->push_back({known ? feature::kSkipKnown : feature::SkipWordKey(StableStringHash(token)), 1.0f});
  if (std::any_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }))
    out->push_back({feature::kSkipNumber, 1.0f});
}

namespace {

uint64_t HeadHash(const TermPool& pool, TermId t) {
  switch (pool.kind(t)) {
    case TermKind::kConstant:
      return StableStringHash(pool.ontology().constant(pool.node(t).sym).name);
    case TermKind::kApply:
      return HeadHash(pool, pool.child(t, 0));
    case TermKind::kVariable: return 0x7601;
    case TermKind::kLambda: return HeadHash(pool, pool.body(t)) ^ 0x7602;
    case TermKind::kAnd: return 0x7603;
  }
  return 0;
}

void SemanticPairs(const TermPool& pool, TermId t, FeatureVector* out, int depth) {
  if (depth > 64) return;
  const semantics::TermNode& n = pool.node(t);
  if (n.kind == TermKind::kApply && pool.kind(pool.child(t, 0)) == TermKind::kConstant) {
    uint64_t pred = HeadHash(pool, pool.child(t, 0));
    // Arguments of a commutative predicate have no position.
    bool commutative = pool.ontology().constant(pool.node(pool.child(t, 0)).sym).commutative;
    for (uint32_t k = 1; k < n.count; ++k) {
      out->push_back({feature::SemanticKey(pred, commutative ? 0 : k, HeadHash(pool, pool.child(t, k))), 1.0f});
    }
  }
  for (uint32_t k = 0; k < n.count; ++k) SemanticPairs(pool, pool.child(t, k), out, depth + 1);
}

}  // namespace

void RootFeatures(const CategoryTable& cats, CategoryId root, const TermPool& pool, TermId canonical,
                  FeatureVector* out) {
  out->push_back({feature::RootKey(cats.StableHash(root)), 1.0f});
  SemanticPairs(pool, canonical, out, 0);
}

}  // namespace gda::parser
