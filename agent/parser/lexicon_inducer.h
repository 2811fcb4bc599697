// LexiconInducer proposes new lexical entries for an utterance whose gold
// meaning the lexicon cannot derive. It parses with the chart restricted to
// the gold form's constants, then works top-down by reverse application: where
// a span's known item is a functor, the sibling must be the argument that
// makes the functor yield the goal (SolveArgument); where it is an argument,
// the sibling must be the abstraction of the goal over it (AbstractArgument).
// Goals that reach a short uncovered span become candidate entries; unknown
// tokens also get the gold form's entities as NP candidates (GENLEX-style).
// Candidates are tried together; those the gold derivation uses are returned.
// Refers to the lexicon (categories and terms are interned there); not thread-safe.
#ifndef GDA_AGENT_PARSER_LEXICON_INDUCER_H_
#define GDA_AGENT_PARSER_LEXICON_INDUCER_H_

#include <set>
#include <string>
#include <vector>

#include "agent/parser/cky_parser.h"
#include "agent/parser/lexicon.h"

namespace gda::parser {

struct InductionOptions {
  int max_entry_tokens = 2;   // longest surface of a new entry
  // Most content constants (not and, a_i, a_l) in a new entry's meaning. The
  // seed pairs need more (44/44 fall to 42/44 at one); retraining on workers'
  // commands uses 1, as in every seed lexicon entry: "rogue :- M\PP :
  // bring(a_i(bean), r)" makes one word mean a whole task, and such entries
  // took over unrelated commands.
  int max_entry_constants = 1 << 20;
  // A new entry made of function words only (the, to, of, it, ... see
  // IsFunctionWord) holds no content constant. Retraining on workers' commands
  // sets it: "the :- NP : p" or "to :- M\N\N\N : bring(..., s)" fit one
  // command and then took over every delivery said with "the" or "to". The
  // seed pairs need it off (44/44 fall to 42/44).
  bool plain_function_words = false;
  // Words whose meaning the world fixes (people's names): no new sense is
  // induced for them. A worker who wrote "mallory" for Walter's task had made
  // "mallory :- NP : w", and "mal" a whole relocation.
  std::set<std::string> fixed_words;
  // No new entry means a lone person or room ("can :- NP : p", "deliver :- NP :
  // h", "b :- NP : h" from workers' commands): the world's lexicon names every
  // person and room already, and such an entry only records one worker's slip.
  bool no_lone_people_or_rooms = false;
  // Words that get no new command sense (a category whose result is M): seed
  // words that head no command ("office", "to", "lab"). Retraining had learnt
  // "office :- M\NP/NP : bring(y, x)" and "to :- M/NP : x" from a few
  // commands, and read relocations said with them as deliveries.
  std::set<std::string> no_command_senses;
  int max_depth = 10;         // nesting of reverse-application steps
  int max_candidates = 16;    // candidates tried per round
  int max_rounds = 4;         // rounds of propose-and-reparse (new senses per utterance)
  int64_t max_steps = 20000;  // bound on search steps per round
};

// English determiners, pronouns, prepositions without a spatial sense of their
// own, conjunctions and auxiliaries.
bool IsFunctionWord(const std::string& word);
// A category whose result is a command ("M", "M/PP/NP", "M\NP/NP").
inline bool IsCommandCategory(const std::string& category) { return !category.empty() && category[0] == 'M'; }

class LexiconInducer {
 public:
  LexiconInducer(const CkyParser* parser, InductionOptions options, ParseOptions parse_options);

  // Entries, not yet in the lexicon, with which `tokens` derives category :
  // form; empty when none were found. Errors only for a malformed gold form.
  Result<std::vector<LexicalEntry>> Induce(const std::vector<std::string>& tokens, const std::string& category,
                                           const std::string& form);

 private:
  struct Search;
  void Solve(Search* s, int b, int e, CategoryId c, semantics::TermId goal, int depth);
  int ContentConstants(semantics::TermPool& pool, semantics::TermId t) const;

  const CkyParser* parser_;
  InductionOptions options_;
  ParseOptions parse_options_;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_LEXICON_INDUCER_H_
