// A Lexicon pairs surface words with CCG categories and typed meanings, read
// from and written to lines `surface :- Category : semantics` (multi-word
// surfaces allowed). It owns its Ontology, the TermPool of entry meanings and
// the CategoryTable. Not thread-safe: parses intern categories and read the
// pool, so give each thread its own Lexicon (Clone) or serialise access.
#ifndef GDA_AGENT_PARSER_LEXICON_H_
#define GDA_AGENT_PARSER_LEXICON_H_

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "agent/parser/category.h"
#include "agent/semantics/ontology.h"
#include "agent/semantics/term_pool.h"
#include "agent/util/status.h"

namespace gda::parser {

// kNotLent: hand-written entries read like seed ones but never lent to an
// unknown word (data/parsing/lex_after_seed.txt: "get :- M/PP/NP" for
// deliveries made "find" and "exit", which borrow from "get", deliveries).
enum class EntrySource : uint8_t { kSeed, kInduced, kNotLent };

struct LexicalEntry {
  std::vector<std::string> tokens;  // lowercase surface words
  CategoryId category = kNoCategory;
  semantics::TermId term = semantics::kNoTerm;
  // Canonical(term) in the lexicon's pool, set by Lexicon::Add so that parses
  // do not recompute it; kNoTerm in entries not (yet) in a lexicon.
  semantics::TermId canonical = semantics::kNoTerm;
  uint64_t key = 0;  // StableStringHash of the entry's line: names it in features
  EntrySource source = EntrySource::kSeed;
};

class Lexicon {
 public:
  explicit Lexicon(semantics::Ontology ontology);
  // The seed resources: ont.lex plus a lexicon file such as lex_bare_nouns.txt.
  static Result<Lexicon> LoadSeed(const std::string& ontology_path, const std::string& lexicon_path);
  Lexicon(Lexicon&&) = default;
  Lexicon& operator=(Lexicon&&) = default;
  // A deep copy (through the text notation).
  Result<Lexicon> Clone() const;

  // Adds every entry line of a lexicon file ('#' comments and blank lines are
  // skipped); errors read "path:line: what is wrong".
  Status LoadFile(const std::string& path, EntrySource source = EntrySource::kSeed);
  Status LoadText(std::string_view text, const std::string& source_name, EntrySource source);
  // Parses one entry line into its parts without adding it.
  Result<LexicalEntry> ParseLine(std::string_view line);
  // Adds an entry unless an identical one (same words, category and meaning)
  // exists; returns its index either way. Computes the entry's canonical form
  // in pool(), so no parse may be running on this lexicon meanwhile.
  size_t Add(LexicalEntry entry);

  // The entry's line in file notation; for seed lines, exactly the input line.
  std::string EntryLine(size_t index) const;
  std::string EntryLine(const LexicalEntry& e) const;
  // All entries' lines; those never lent after a "# not lent" marker, then
  // induced ones after a "# induced" marker (LoadText reads both back).
  std::string ToText() const;
  Status Save(const std::string& path) const;

  const std::vector<LexicalEntry>& entries() const { return entries_; }
  const LexicalEntry& entry(size_t i) const { return entries_[i]; }
  // Indices of entries whose first word is `token` (nullptr if none).
  const std::vector<size_t>* EntriesStartingWith(const std::string& token) const;
  bool HasWord(const std::string& token) const { return EntriesStartingWith(token) != nullptr; }
  // f(token, ids) for every first token of an entry, with its entries' indices in
  // ascending order; no copies (the parser scans it per misspelt word).
  template <typename F>
  void ForEachFirstWord(F&& f) const {
    for (const auto& [token, ids] : by_first_word_) f(token, ids);
  }
  // Distinct single-word surfaces, in first-seen order.
  std::vector<std::string> Words() const;
  // The words an unknown word may borrow entries from: words with a seed
  // entry, but not names, whose every one-word entry means one entity
  // ("david :- NP : d"; WordNet's David is a king). A word known only through
  // induced or conversation-learnt entries does not lend: those entries are
  // guesses, and lending them to every similar word multiplies their errors
  // (on held-out workers: walk commands right 15.1% -> 17.0%, grounded 87.8% -> 92.7%).
  std::vector<std::string> BorrowableWords() const;
  size_t CountSource(EntrySource s) const;

  semantics::Ontology& ontology() { return *ontology_; }
  const semantics::Ontology& ontology() const { return *ontology_; }
  semantics::TermPool& pool() { return *pool_; }
  const semantics::TermPool& pool() const { return *pool_; }
  CategoryTable& categories() { return *categories_; }
  const CategoryTable& categories() const { return *categories_; }

 private:
  std::unique_ptr<semantics::Ontology> ontology_;  // pointer-stable for pool_
  std::unique_ptr<semantics::TermPool> pool_;
  std::unique_ptr<CategoryTable> categories_;
  std::vector<LexicalEntry> entries_;
  std::unordered_map<std::string, std::vector<size_t>> by_first_word_;
  std::unordered_map<uint64_t, size_t> by_key_;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_LEXICON_H_
