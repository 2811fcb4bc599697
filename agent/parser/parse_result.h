// A ParseResult is what one parse of an utterance yields: the tokens, the
// chart, the term pool overlay holding the meanings built, and the root
// analyses ranked by score. It owns all of these; meanings are valid while it
// lives. It refers to the Lexicon it was parsed with, which must outlive it.
#ifndef GDA_AGENT_PARSER_PARSE_RESULT_H_
#define GDA_AGENT_PARSER_PARSE_RESULT_H_

#include <memory>
#include <string>
#include <vector>

#include "agent/parser/chart.h"
#include "agent/parser/features.h"
#include "agent/parser/lexicon.h"
#include "agent/semantics/term_pool.h"

namespace gda::parser {

struct Parse {
  CategoryId category = kNoCategory;
  semantics::TermId term = semantics::kNoTerm;
  semantics::TermId canonical = semantics::kNoTerm;
  double score = 0;
  int32_t item = -1;  // root chart item
};

class ParseResult {
 public:
  ParseResult(const Lexicon* lexicon, std::vector<std::string> tokens);

  const std::vector<std::string>& tokens() const { return tokens_; }
  // The k best analyses of the whole utterance, distinct in (category, form).
  const std::vector<Parse>& parses() const { return parses_; }
  // Every analysis of the whole utterance that survived the beam, best first.
  const std::vector<Parse>& ranked() const { return ranked_; }
  bool empty() const { return parses_.empty(); }
  // True when the work bound or deadline cut the search short.
  bool truncated() const { return truncated_; }
  int64_t work() const { return work_; }

  semantics::TermPool& pool() { return *pool_; }
  const Chart& chart() const { return chart_; }
  const Lexicon& lexicon() const { return *lexicon_; }

  // The logical form in the lexicon's notation, with readable variable names.
  std::string FormString(const Parse& p);
  std::string CategoryString(const Parse& p) const;
  // All features of the derivation behind p (their dot product with the
  // weights is p.score).
  FeatureVector Features(const Parse& p) const;
  // The derivation as a bracketed tree, e.g. "(> (lex go M/PP) ...)".
  std::string DerivationString(const Parse& p) const;
  // Lexical entries (as lines) used by the derivation behind p, including
  // borrowed ones.
  std::vector<std::string> EntriesUsed(const Parse& p) const;

 private:
  friend class CkyParser;
  void CollectFeatures(int32_t item, FeatureVector* out) const;
  void Describe(int32_t item, std::string* out) const;

  const Lexicon* lexicon_;
  std::vector<std::string> tokens_;
  std::unique_ptr<semantics::TermPool> pool_;
  Chart chart_;
  std::vector<Parse> parses_;
  std::vector<Parse> ranked_;
  std::vector<std::string> extra_lines_;  // lines of ParseOptions::extra_entries
  bool truncated_ = false;
  int64_t work_ = 0;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_PARSE_RESULT_H_
