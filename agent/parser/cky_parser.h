// CkyParser is the CCG chart parser: lexical lookup (with similar-word
// borrowing for unknown tokens), forward/backward application and
// composition, merge of predicates with `and`, type raising of bare nouns and
// skipped tokens, beam-pruned per span and bounded in total work, scored by a
// linear model. It refers to, and does not own, the lexicon, weights and
// similarity index. Parse() interns new categories in the lexicon, so one
// parser (and lexicon) must not be used by two threads at once.
#ifndef GDA_AGENT_PARSER_CKY_PARSER_H_
#define GDA_AGENT_PARSER_CKY_PARSER_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "agent/parser/lexicon.h"
#include "agent/parser/parse_result.h"
#include "agent/parser/weights.h"
#include "agent/util/status.h"

namespace gda::parser {

class SimilarityIndex;

struct ParseOptions {
  int k = 10;                 // analyses returned in parses()
  int cell_beam = 12;         // items kept per span
  int64_t max_work = 200000;  // combination attempts per utterance
  double max_millis = 500;    // wall-clock bound per utterance
  int max_tokens = 40;        // longer input is refused with InvalidArgument
  // Unknown tokens borrow the entries of up to this many similar lexicon words
  // (as a whole, and again through each sense; SimilarityIndex::
  // NearestPerSense) whose similarity is at least min_similarity.
  int max_neighbours = 3;
  float min_similarity = 0.65f;
  // Unknown tokens also borrow, before any similar word, from a seed word they
  // are a plural of ("cans", "boxes") or, when the token is no word the
  // vectors know, one edit away from ("ofice", "loung", "walter" for
  // "walterr"): Damerau distance 1, both at least 4 letters. Workers type
  // fast; a misspelt word has no vector, so similarity alone never finds it.
  bool spelling = true;
  // When set (sorted), items whose meaning mentions another constant are
  // dropped: training uses the gold form's constants to find its derivation.
  const std::vector<semantics::ConstId>* allowed_constants = nullptr;
  // Entries tried as if they were in the lexicon (lexicon induction). Their
  // terms must live in the lexicon's pool.
  const std::vector<LexicalEntry>* extra_entries = nullptr;
};

class CkyParser {
 public:
  CkyParser(Lexicon* lexicon, const Weights* weights, const SimilarityIndex* similarity = nullptr);

  // Tokenizes and parses. An empty utterance gives an empty result; more than
  // options.max_tokens tokens is an InvalidArgument error.
  Result<std::unique_ptr<ParseResult>> Parse(std::string_view utterance, const ParseOptions& options = {}) const;
  Result<std::unique_ptr<ParseResult>> ParseTokens(std::vector<std::string> tokens,
                                                   const ParseOptions& options = {}) const;

  Lexicon& lexicon() const { return *lexicon_; }
  const Weights& weights() const { return *weights_; }
  void set_weights(const Weights* w) { weights_ = w; }
  void set_similarity(const SimilarityIndex* s) { similarity_ = s; }

 private:
  Lexicon* lexicon_;
  const Weights* weights_;
  const SimilarityIndex* similarity_;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_CKY_PARSER_H_
