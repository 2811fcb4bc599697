#include "agent/parser/parse_result.h"

#include "agent/semantics/term_writer.h"

namespace gda::parser {

ParseResult::ParseResult(const Lexicon* lexicon, std::vector<std::string> tokens)
    : lexicon_(lexicon),
      tokens_(std::move(tokens)),
      pool_(std::make_unique<semantics::TermPool>(&lexicon->pool())) {}

std::string ParseResult::FormString(const Parse& p) {
  return semantics::WriteTerm(*pool_, pool_->Prettify(p.term));
}

std::string ParseResult::CategoryString(const Parse& p) const {
  return lexicon_->categories().ToString(p.category);
}

FeatureVector ParseResult::Features(const Parse& p) const {
  FeatureVector out;
  CollectFeatures(p.item, &out);
  RootFeatures(lexicon_->categories(), p.category, *pool_, p.canonical, &out);
  return out;
}

void ParseResult::CollectFeatures(int32_t id, FeatureVector* out) const {
  const ChartItem& it = chart_.item(id);
  const CategoryTable& cats = lexicon_->categories();
  switch (it.rule) {
    case Rule::kLexical:
    case Rule::kBorrowed:
    case Rule::kConstantName:
      LeafFeatures(it.rule, it.entry_key, tokens_[it.begin], it.similarity, it.rivals, out);
      return;
    case Rule::kSkipLeft:
      SkipFeatures(tokens_[it.begin], lexicon_->HasWord(tokens_[it.begin]), out);
      CollectFeatures(it.left, out);
      return;
    case Rule::kSkipRight:
      SkipFeatures(tokens_[it.end - 1], lexicon_->HasWord(tokens_[it.end - 1]), out);
      CollectFeatures(it.left, out);
      return;
    case Rule::kTypeRaise:
      RuleFeatures(cats, it.rule, chart_.item(it.left).category, kNoCategory, out);
      CollectFeatures(it.left, out);
      return;
    default:
      RuleFeatures(cats, it.rule, chart_.item(it.left).category, chart_.item(it.right).category, out);
      CollectFeatures(it.left, out);
      CollectFeatures(it.right, out);
      return;
  }
}

std::string ParseResult::DerivationString(const Parse& p) const {
  std::string out;
  Describe(p.item, &out);
  return out;
}

void ParseResult::Describe(int32_t id, std::string* out) const {
  const ChartItem& it = chart_.item(id);
  const CategoryTable& cats = lexicon_->categories();
  *out += "(";
  *out += RuleName(it.rule);
  if (it.rule == Rule::kLexical || it.rule == Rule::kBorrowed || it.rule == Rule::kConstantName) {
    for (int k = it.begin; k < it.end; ++k) *out += " " + tokens_[k];
    *out += " " + cats.ToString(it.category) + ")";
    return;
  }
  if (it.rule == Rule::kSkipLeft) *out += " " + tokens_[it.begin];
  if (it.rule == Rule::kSkipRight) *out += " " + tokens_[it.end - 1];
  *out += " ";
  Describe(it.left, out);
  if (it.right >= 0) {
    *out += " ";
    Describe(it.right, out);
  }
  *out += ")";
}

std::vector<std::string> ParseResult::EntriesUsed(const Parse& p) const {
  std::vector<std::string> out;
  std::vector<int32_t> stack{p.item};
  while (!stack.empty()) {
    int32_t id = stack.back();
    stack.pop_back();
    const ChartItem& it = chart_.item(id);
    if (it.left < 0) {
      if (it.entry >= 0) out.push_back(lexicon_->EntryLine(static_cast<size_t>(it.entry)));
      if (it.entry <= -2) out.push_back(extra_lines_[static_cast<size_t>(-2 - it.entry)]);
      continue;
    }
    stack.push_back(it.left);
    if (it.right >= 0) stack.push_back(it.right);
  }
  return out;
}

}  // namespace gda::parser
