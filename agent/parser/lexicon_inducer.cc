#include "agent/parser/lexicon_inducer.h"

#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "agent/semantics/term_matcher.h"
#include "agent/semantics/term_reader.h"
#include "agent/semantics/term_writer.h"
#include "agent/util/strings.h"

namespace gda::parser {

using semantics::TermId;
using semantics::kNoTerm;

struct LexiconInducer::Search {
  ParseResult* result;
  std::unordered_set<std::string> visited;
  std::vector<std::string> candidates;  // entry lines, in discovery order
  std::unordered_set<std::string> seen;
  std::unordered_map<uint64_t, std::vector<TermId>> solve_memo;
  std::unordered_map<uint64_t, TermId> abstract_memo;
  int64_t steps = 0;
};

namespace {
// The types of the constants no_lone_people_or_rooms keeps out of new entries.
bool IsPersonOrRoom(const std::string& type) { return type == "p" || type == "l"; }
}  // namespace

LexiconInducer::LexiconInducer(const CkyParser* parser, InductionOptions options, ParseOptions parse_options)
    : parser_(parser), options_(options), parse_options_(parse_options) {}

// Distinct constants in `t` other than the structural and, a_i, a_l.
bool IsFunctionWord(const std::string& word) {
  static const std::set<std::string> kWords = {
      "a",    "an",   "the",  "this", "that", "these", "those", "it",    "its",  "of",   "to",   "from",
      "for",  "in",   "on",   "at",   "by",   "with",  "into",  "onto",  "and",  "or",   "but",  "please",
      "me",   "my",   "you",  "your", "i",    "is",    "are",   "be",    "could", "would", "will",
      "should", "his", "her", "their", "our", "some", "any", "s", "up", "out", "then", "there", "here"};
  return kWords.count(word) > 0;
}

int LexiconInducer::ContentConstants(semantics::TermPool& pool, TermId t) const {
  std::vector<semantics::ConstId> constants;
  pool.CollectConstants(t, &constants);
  std::sort(constants.begin(), constants.end());
  constants.erase(std::unique(constants.begin(), constants.end()), constants.end());
  int n = 0;
  for (semantics::ConstId c : constants) {
    const std::string& name = parser_->lexicon().ontology().constant(c).name;
    n += name != "and" && name != "a_i" && name != "a_l";
  }
  return n;
}

void LexiconInducer::Solve(Search* s, int b, int e, CategoryId c, TermId goal, int depth) {
  if (depth > options_.max_depth || ++s->steps > options_.max_steps || goal == kNoTerm) return;
  if (static_cast<int>(s->candidates.size()) >= 4 * options_.max_candidates) return;
  std::string key = std::to_string(b) + ":" + std::to_string(e) + ":" + std::to_string(c) + ":" + std::to_string(goal);
  if (!s->visited.insert(key).second) return;
  ParseResult& res = *s->result;
  const Chart& chart = res.chart();
  CategoryTable& cats = parser_->lexicon().categories();
  semantics::TermPool& pool = res.pool();
  bool satisfied = false;
  chart.ForEachItem(b, e, [&](int32_t id) {
    satisfied |= chart.item(id).category == c && chart.item(id).canonical == goal;
  });
  if (satisfied) return;
  std::vector<std::string> words(res.tokens().begin() + b, res.tokens().begin() + e);
  const bool plain = options_.plain_function_words && std::all_of(words.begin(), words.end(), IsFunctionWord);
  const bool fixed = std::any_of(words.begin(), words.end(),
                                 [&](const std::string& w) { return options_.fixed_words.count(w) > 0; });
  const bool lone_atom = options_.no_lone_people_or_rooms && pool.kind(goal) == semantics::TermKind::kConstant &&
                         IsPersonOrRoom(pool.types().ToString(pool.type(goal)));
  const bool command_sense =
      IsCommandCategory(cats.ToString(c)) && std::any_of(words.begin(), words.end(), [&](const std::string& w) {
        return options_.no_command_senses.count(w) > 0;
      });
  if (e - b <= options_.max_entry_tokens && !fixed && !lone_atom && !command_sense &&
      ContentConstants(pool, goal) <= (plain ? 0 : options_.max_entry_constants)) {
    std::string line = Join(words, " ") + " :- " + cats.ToString(c) + " : " +
                       semantics::WriteTerm(pool, pool.Prettify(goal));
    if (s->seen.insert(line).second) s->candidates.push_back(line);
  }
  auto solve = [&](TermId f) -> const std::vector<TermId>& {
    uint64_t k = (static_cast<uint64_t>(static_cast<uint32_t>(f)) << 32) | static_cast<uint32_t>(goal);
    auto it = s->solve_memo.find(k);
    if (it == s->solve_memo.end()) it = s->solve_memo.emplace(k, semantics::SolveArgument(&pool, f, goal)).first;
    return it->second;
  };
  auto abstract = [&](TermId a) {
    uint64_t k = (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(goal);
    auto it = s->abstract_memo.find(k);
    if (it == s->abstract_memo.end()) {
      TermId f = semantics::AbstractArgument(&pool, goal, a);
      it = s->abstract_memo.emplace(k, f == kNoTerm ? kNoTerm : pool.Canonical(f)).first;
    }
    return it->second;
  };
  for (int m = b + 1; m < e; ++m) {
    std::vector<int32_t> left, right;
    chart.ForEachItem(b, m, [&](int32_t id) { left.push_back(id); });
    chart.ForEachItem(m, e, [&](int32_t id) { right.push_back(id); });
    for (int32_t id : left) {
      const ChartItem& l = chart.item(id);
      if (cats.slash(l.category) == Slash::kForward && cats.result(l.category) == c) {
        for (TermId arg : solve(l.term)) Solve(s, m, e, cats.arg(l.category), arg, depth + 1);
      }
      TermId f = abstract(l.term);
      if (f != kNoTerm) Solve(s, m, e, cats.Complex(c, Slash::kBackward, l.category), f, depth + 1);
    }
    for (int32_t id : right) {
      const ChartItem& r = chart.item(id);
      if (cats.slash(r.category) == Slash::kBackward && cats.result(r.category) == c) {
        for (TermId arg : solve(r.term)) Solve(s, b, m, cats.arg(r.category), arg, depth + 1);
      }
      TermId f = abstract(r.term);
      if (f != kNoTerm) Solve(s, b, m, cats.Complex(c, Slash::kForward, r.category), f, depth + 1);
    }
  }
  // The goal may also lie inside the span with words at its edges skipped.
  if (e - b >= 2) {
    Solve(s, b + 1, e, c, goal, depth + 1);
    Solve(s, b, e - 1, c, goal, depth + 1);
  }
}

Result<std::vector<LexicalEntry>> LexiconInducer::Induce(const std::vector<std::string>& tokens,
                                                         const std::string& category, const std::string& form) {
  Lexicon& lex = parser_->lexicon();
  Result<CategoryId> cat = lex.categories().Parse(category);
  if (!cat.ok()) return cat.status();
  Result<TermId> gold_base = semantics::ReadTerm(&lex.pool(), form);
  if (!gold_base.ok()) return gold_base.status();
  std::vector<semantics::ConstId> allowed;
  lex.pool().CollectConstants(*gold_base, &allowed);
  std::sort(allowed.begin(), allowed.end());
  // Entities of the gold form, for unknown-token NP candidates (not a lone
  // person or room where the options forbid those: "know :- NP : r" and
  // "hallway :- NP : r" came this way from workers' commands).
  std::vector<std::string> entities;
  for (semantics::ConstId id : allowed) {
    const semantics::Constant& k = lex.ontology().constant(id);
    if (lex.ontology().types().IsFunction(k.type)) continue;
    if (options_.no_lone_people_or_rooms && IsPersonOrRoom(lex.ontology().types().ToString(k.type))) continue;
    entities.push_back(k.name);
  }

  std::vector<LexicalEntry> extra;
  std::unordered_set<std::string> extra_lines;
  std::unordered_set<std::string> tried;
  ParseOptions popt = parse_options_;
  popt.allowed_constants = &allowed;
  popt.k = 1 << 20;
  for (int round = 0; round <= options_.max_rounds; ++round) {
    std::vector<std::string> new_lines;
    {
      popt.extra_entries = &extra;
      Result<std::unique_ptr<ParseResult>> parsed = parser_->ParseTokens(tokens, popt);
      if (!parsed.ok()) return parsed.status();
      ParseResult& res = **parsed;
      Result<TermId> gold = semantics::ReadTerm(&res.pool(), form);
      if (!gold.ok()) return gold.status();
      TermId goal = res.pool().Canonical(*gold);
      for (const Parse& p : res.ranked()) {
        if (p.category != *cat || p.canonical != goal) continue;
        std::vector<LexicalEntry> used;
        for (const std::string& line : res.EntriesUsed(p)) {
          if (!extra_lines.count(line)) continue;
          for (const LexicalEntry& e : extra) {
            if (lex.EntryLine(e) == line) used.push_back(e);
          }
        }
        return used;
      }
      if (round == options_.max_rounds) break;
      Search search;
      search.result = &res;
      Solve(&search, 0, static_cast<int>(tokens.size()), *cat, goal, 0);
      // Prefer candidates on words the lexicon lacks, then shorter surfaces.
      auto unknown_count = [&](const std::string& line) {
        int n = 0;
        for (const std::string& w : Split(line.substr(0, line.find(" :- ")), ' ')) n += !lex.HasWord(w);
        return n;
      };
      std::stable_sort(search.candidates.begin(), search.candidates.end(),
                       [&](const std::string& a, const std::string& b) {
                         int ua = unknown_count(a), ub = unknown_count(b);
                         if (ua != ub) return ua > ub;
                         return a.find(" :- ") < b.find(" :- ");
                       });
      // Single-word entries first; longer surfaces only when those are spent,
      // so "mal :- NP : m" wins over "give mal :- M/NP : ...".
      for (int pass = 0; pass < 2 && new_lines.empty(); ++pass) {
        for (const std::string& line : search.candidates) {
          if (static_cast<int>(new_lines.size()) >= options_.max_candidates) break;
          bool single = line.find(' ') == line.find(" :- ");
          if (single != (pass == 0)) continue;
          if (tried.count(line)) continue;
          tried.insert(line);
          new_lines.push_back(line);
        }
      }
      if (round == 0) {
        for (const std::string& tok : tokens) {
          if (lex.HasWord(tok) || options_.fixed_words.count(tok)) continue;
          for (const std::string& ent : entities) new_lines.insert(new_lines.begin(), tok + " :- NP : " + ent);
        }
      }
    }  // the parse's overlay is gone; the lexicon's pool may grow again
    size_t before = extra.size();
    for (const std::string& line : new_lines) {
      Result<LexicalEntry> e = lex.ParseLine(line);
      if (!e.ok()) continue;  // e.g. a category whose notation does not read back
      if (!extra_lines.insert(lex.EntryLine(*e)).second) continue;
      e->source = EntrySource::kInduced;
      extra.push_back(std::move(*e));
    }
    if (extra.size() == before) break;
  }
  return std::vector<LexicalEntry>();
}

}  // namespace gda::parser
