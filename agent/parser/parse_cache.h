// A ParseCache keeps the k best parses of utterances the agent has read, so
// that one typed again is not parsed again. Workers repeat themselves: of the
// 19,831 texts the studies' workers typed, 77 % had been typed before (after
// the original's processing) — "yes", "no", "none", a name, a room. A parse is
// a function of the tokens, the lexicon and the weights, all fixed in a served
// agent (a dialog's new words are entries of its own, and its utterances are
// not cached); entries are dropped if the lexicon gains an entry.
//
// ParsedUtterance is what the cache keeps: each parse's category and form as
// text, its score, and its term in a pool of its own holding only those terms
// (no chart, no base: a dialog that learns a word adds terms to the lexicon's
// pool, whose overlays' ids would then collide; constants keep their ids, the
// ontology only grows). Understanding grounds a found one in an overlay of that pool:
// the same terms, so the same readings as when it was parsed (terms are
// compared by structure; tests/agent/dialog/parse_cache_test.cc). A search
// the work bound or the deadline cut short is not kept. Thread-safe; entries
// are immutable and shared.
#ifndef GDA_AGENT_PARSER_PARSE_CACHE_H_
#define GDA_AGENT_PARSER_PARSE_CACHE_H_

#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "agent/parser/lexicon.h"
#include "agent/parser/parse_result.h"
#include "agent/semantics/term_pool.h"

namespace gda::parser {

struct CachedParse {
  std::string category;  // ParseResult::CategoryString
  std::string form;      // ParseResult::FormString
  double score = 0;
  semantics::TermId term = semantics::kNoTerm;  // in ParsedUtterance::pool
};

struct ParsedUtterance {
  // The parses' terms and nothing else, over the lexicon's ontology.
  std::unique_ptr<semantics::TermPool> pool;
  std::vector<CachedParse> parses;
  bool truncated = false;  // the work bound or the deadline cut the search: never cached
  size_t bytes = 0;        // about what it holds in memory
};

// The parses of `pr` (its parses(), best first) in a ParsedUtterance.
std::shared_ptr<const ParsedUtterance> CompactParses(ParseResult& pr);

class ParseCache {
 public:
  explicit ParseCache(size_t max_bytes) : max_bytes_(max_bytes) {}

  // The key of tokens parsed for the k best: what a parse depends on besides the agent.
  static std::string Key(const std::vector<std::string>& tokens, int k);

  // The entry for `key`, or null; `generation` is the lexicon's now
  // (Generation): a change empties the cache first.
  std::shared_ptr<const ParsedUtterance> Find(const std::string& key, uint64_t generation);
  // Keeps `value` (not a truncated one), dropping the least recently used past max_bytes.
  void Insert(const std::string& key, std::shared_ptr<const ParsedUtterance> value, uint64_t generation);

  static uint64_t Generation(const Lexicon& lexicon);

  // A new budget (0: keep nothing), dropping the least recently used past it.
  void Resize(size_t max_bytes);

  uint64_t hits() const;
  uint64_t misses() const;
  size_t bytes() const;
  size_t size() const;

 private:
  struct Entry {
    std::string key;
    std::shared_ptr<const ParsedUtterance> value;
  };
  void ClearIfStale(uint64_t generation);  // mu_ held
  void Evict();                            // mu_ held

  size_t max_bytes_;
  mutable std::mutex mu_;
  std::list<Entry> lru_;  // most recent first
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  size_t bytes_ = 0;
  uint64_t generation_ = 0;
  uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_PARSE_CACHE_H_
