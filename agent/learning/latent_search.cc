#include "agent/learning/latent_search.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "agent/dialog/roles.h"
#include "agent/dialog/understanding.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/parser/cky_parser.h"
#include "agent/parser/tokenizer.h"

namespace gda::learning {
namespace {

bool Contains(const std::vector<std::string>& tokens, const std::string& t) {
  return std::find(tokens.begin(), tokens.end(), t) != tokens.end();
}

int RoomsOfType(const world::Office& office, const std::string& type) {
  return static_cast<int>(std::count_if(office.rooms().begin(), office.rooms().end(), [&](const world::Room& r) {
    return std::find(r.types.begin(), r.types.end(), type) != r.types.end();
  }));
}

// Forms for a role's value that no parse offered: a person's constant; a room
// as its owner's office, or by its type when the utterance names that type and
// the map has one room of it ("the pod" names none of five: as a gold form it
// would teach the parser to drop what the worker said of the pod).
// An item needs a perceptual description, which only a parse can give.
std::vector<std::string> ConstructedForms(const std::string& value, const std::vector<std::string>& tokens,
                                          const world::Office& office) {
  std::vector<std::string> out;
  if (office.FindPerson(value)) out.push_back(value);
  if (const world::Room* room = office.FindRoom(value)) {
    if (!room->owner.empty() && (Contains(tokens, "office") || Contains(tokens, "'s")))
      out.push_back("a_l(lambda x:l.(and(office(x), possesses(" + room->owner + ", x))))");
    for (const std::string& type : room->types)
      if (Contains(tokens, type) && RoomsOfType(office, type) == 1) out.push_back("a_l(lambda x:l.(" + type + "(x)))");
  }
  return out;
}

// Whether two denotations differ in a room or a person. The map is exact: a
// form that leaves two rooms equally likely has not said which one (it
// skipped the worker's "top left"), while ties over objects are the untrained
// concept models' and still count.
bool DiffersOnTheMap(const grounding::Denotation& a, const grounding::Denotation& b,
                     const semantics::Ontology& ontology) {
  auto is_item = [&](semantics::ConstId c) { return ontology.types().ToString(ontology.constant(c).type) == "i"; };
  if (a.kind != b.kind || a.head != b.head || a.args.size() != b.args.size())
    return !(a.kind == grounding::Denotation::Kind::kAtom && b.kind == a.kind && is_item(a.head) && is_item(b.head));
  for (size_t i = 0; i < a.args.size(); ++i)
    if (a.args[i] != b.args[i] && !(is_item(a.args[i]) && is_item(b.args[i]))) return true;
  return false;
}

// The grounding of `denotation` when it is near the top (confidence at least
// near_top of the best's) and no other grounding near the top differs from it
// on the map; else null. Groundings come best first.
const grounding::Grounding* NamedNearTop(const std::vector<grounding::Grounding>& groundings,
                                         const std::string& denotation, double near_top,
                                         const semantics::Ontology& ontology) {
  const double floor = near_top * groundings.front().confidence;
  const grounding::Grounding* named = nullptr;
  for (const grounding::Grounding& g : groundings) {
    if (g.confidence < floor) break;
    if (g.denotation.ToString(ontology) == denotation) named = &g;
  }
  if (!named) return nullptr;
  for (const grounding::Grounding& g : groundings) {
    if (g.confidence < floor) break;
    if (DiffersOnTheMap(g.denotation, named->denotation, ontology)) return nullptr;
  }
  return named;
}

// Whether `token` has a one-word entry that is a command (M...): a verb.
bool IsCommandWord(const parser::Lexicon& lexicon, const std::string& token) {
  const std::vector<size_t>* ids = lexicon.EntriesStartingWith(token);
  if (!ids) return false;
  for (size_t i : *ids) {
    const parser::LexicalEntry& e = lexicon.entry(i);
    if (e.tokens.size() == 1 && parser::IsCommandCategory(lexicon.categories().ToString(e.category))) return true;
  }
  return false;
}

// Tokens with entries of their own that the derivation behind `p` leaves out.
// A gold form should say what the worker said: "the container with red top"
// read as red(x) and container(x), skipping "top", taught the parser to skip
// "top" in "the top left pod" too (skip weights are per word, not per sense).
int SkippedKnownWords(const parser::ParseResult& pr, const parser::Parse& p, const parser::Lexicon& lexicon,
                      bool* skipped_verb = nullptr) {
  const parser::Chart& chart = pr.chart();
  int skipped = 0;
  std::vector<int32_t> stack = {p.item};
  while (!stack.empty()) {
    const int32_t id = stack.back();
    stack.pop_back();
    if (id < 0) continue;
    const parser::ChartItem& it = chart.item(id);
    if (it.rule == parser::Rule::kSkipLeft || it.rule == parser::Rule::kSkipRight) {
      const int token = it.rule == parser::Rule::kSkipLeft ? it.begin : it.end - 1;
      if (lexicon.HasWord(pr.tokens()[token])) ++skipped;
      if (skipped_verb && IsCommandWord(lexicon, pr.tokens()[token])) *skipped_verb = true;
    }
    stack.push_back(it.left);
    stack.push_back(it.right);
  }
  return skipped;
}

// One thread's parser and grounder over its own copy of the lexicon.
class Searcher {
 public:
  static Result<std::unique_ptr<Searcher>> Make(const SearchWorld& w) {
    auto lexicon = w.lexicon->Clone();
    if (!lexicon.ok()) return lexicon.status();
    std::unique_ptr<Searcher> s(new Searcher());
    s->lexicon_ = std::make_unique<parser::Lexicon>(std::move(*lexicon));
    auto kb = grounding::KnowledgeBase::Build(*w.office, s->lexicon_->ontology());
    if (!kb.ok()) return kb.status();
    s->kb_ = std::make_unique<grounding::KnowledgeBase>(std::move(*kb));
    s->parser_ = std::make_unique<parser::CkyParser>(s->lexicon_.get(), w.weights, w.similarity);
    s->grounder_ = std::make_unique<grounding::Grounder>(s->kb_.get(), &s->lexicon_->ontology(), w.grounding,
                                                         w.concepts);
    s->office_ = w.office;
    return s;
  }

  // The best acceptable form for `pair`, or nullopt; *parsed tells whether any
  // parse of the pair's category was found at all.
  std::optional<parser::TrainingPair> Search(const GroundedPair& pair, const LatentSearchOptions& o, bool* parsed,
                                             bool* constructed) {
    *parsed = false;
    found_by_parse_ = false;
    parser::ParseOptions popts;
    popts.k = o.k;
    popts.cell_beam = o.cell_beam;
    popts.max_millis = o.max_millis;
    auto result = parser_->Parse(pair.utterance, popts);
    if (!result.ok()) return std::nullopt;
    parser::ParseResult& pr = **result;
    const semantics::Ontology& ontology = lexicon_->ontology();
    std::optional<parser::TrainingPair> best;
    double best_score = -INFINITY;
    int best_skipped = INT_MAX;
    for (const parser::Parse& p : pr.parses()) {
      const std::string category = pr.CategoryString(p);
      // An answer read as the whole confirmed task: "go to office B" as an NP
      // would skip "go to" and teach the parser to skip verbs (one skip weight
      // for every known word), costing first commands their action.
      const bool as_task = category == "M" && pair.category == "NP" && !pair.task.empty();
      if (category != pair.category && !as_task) continue;
      if (!as_task) *parsed = true;
      auto groundings = grounder_->Ground(&pr.pool(), p.term);
      if (!groundings.ok() || groundings->empty()) continue;
      const std::string& denotation = as_task ? pair.task : pair.denotation;
      if (const grounding::Grounding* g = NamedNearTop(*groundings, denotation, o.near_top, ontology)) {
        // Fewest known words left out first, then parse score + grounding. An
        // answer read as a role's value never leaves out a verb: "deliver the
        // can" for what to deliver would teach the parser to drop verbs.
        bool skipped_verb = false;
        const int skipped = SkippedKnownWords(pr, p, *lexicon_, &skipped_verb);
        if (skipped_verb && category == "NP") continue;
        const double score = p.score + std::log1p(g->confidence);
        if (skipped < best_skipped || (skipped == best_skipped && score > best_score)) {
          best_skipped = skipped;
          best_score = score;
          best = parser::TrainingPair{pair.utterance, category, pr.FormString(p), 0};
          found_by_parse_ = true;
        }
      }
    }
    using A = LatentSearchOptions::Assemble;
    if (!best && (o.construct == A::kAll || (o.construct == A::kAnswers && pair.category == "NP")))
      best = Construct(pair, pr, o);
    if (best && constructed) *constructed = !found_by_parse_;
    return best;
  }

 private:
  Searcher() = default;

  // The best-scoring chart item (NP or PP, any span) that grounds to `value`
  // near the top, as a form; "" when none. *covered gets its span length.
  std::string ChartForm(parser::ParseResult& pr, const std::string& value, const LatentSearchOptions& o,
                        int* covered) {
    const parser::Chart& chart = pr.chart();
    const semantics::Ontology& ontology = lexicon_->ontology();
    std::string best;
    double best_score = -INFINITY;
    for (int b = 0; b < chart.size(); ++b) {
      for (int e = b + 1; e <= chart.size(); ++e) {
        chart.ForEachItem(b, e, [&](int32_t id) {
          const parser::ChartItem& it = chart.item(id);
          if (it.score <= best_score) return;
          const std::string cat = lexicon_->categories().ToString(it.category);
          if (cat != "NP" && cat != "PP") return;
          auto groundings = grounder_->Ground(&pr.pool(), it.term);
          if (!groundings.ok() || groundings->empty()) return;
          if (NamedNearTop(*groundings, value, o.near_top, ontology)) {
            parser::Parse p;
            p.category = it.category;
            p.term = it.term;
            best = pr.FormString(p);
            best_score = it.score;
            if (covered) *covered = e - b;
          }
        });
      }
    }
    return best;
  }

  // A gold form assembled from the pair's denotation when no whole parse
  // grounds to it: each argument from the chart or constructed. Lexicon
  // induction then has to find entries for the words in between.
  std::optional<parser::TrainingPair> Construct(const GroundedPair& pair, parser::ParseResult& pr,
                                                const LatentSearchOptions& o) {
    const std::vector<std::string>& tokens = pr.tokens();
    auto form_for = [&](const std::string& value, bool whole) -> std::string {
      int covered = 0;
      std::string f = ChartForm(pr, value, o, &covered);
      if (!f.empty() && (!whole || covered + 2 >= static_cast<int>(tokens.size()))) return f;
      auto made = ConstructedForms(value, tokens, *office_);
      return made.empty() ? "" : made.front();
    };
    if (pair.category == "NP") {
      // "Go into the office next to the lounge" is a command, not a value (see Search).
      if (!tokens.empty() && IsCommandWord(*lexicon_, tokens.front())) return std::nullopt;
      std::string f = form_for(pair.denotation, /*whole=*/true);
      if (f.empty()) return std::nullopt;
      return parser::TrainingPair{pair.utterance, "NP", f, 0};
    }
    auto [head, args] = dialog::SplitDenotation(pair.denotation);
    if (args.empty() || dialog::RolesOfAction(head).size() != args.size()) return std::nullopt;
    std::string form = head + "(";
    for (size_t i = 0; i < args.size(); ++i) {
      std::string f = form_for(args[i], /*whole=*/false);
      if (f.empty()) return std::nullopt;
      form += (i ? ", " : "") + f;
    }
    return parser::TrainingPair{pair.utterance, "M", form + ")", 0};
  }

  std::unique_ptr<parser::Lexicon> lexicon_;
  std::unique_ptr<grounding::KnowledgeBase> kb_;
  std::unique_ptr<parser::CkyParser> parser_;
  std::unique_ptr<grounding::Grounder> grounder_;
  const world::Office* office_ = nullptr;
  bool found_by_parse_ = false;
};

}  // namespace

Result<std::vector<std::optional<parser::TrainingPair>>> SearchLatentForms(const SearchWorld& world,
                                                                           const std::vector<GroundedPair>& pairs,
                                                                           const LatentSearchOptions& options,
                                                                           LatentSearchStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(pairs.size())));
  std::vector<std::unique_ptr<Searcher>> searchers;
  for (int t = 0; t < threads; ++t) {
    auto s = Searcher::Make(world);
    if (!s.ok()) return s.status();
    searchers.push_back(std::move(*s));
  }
  std::vector<std::optional<parser::TrainingPair>> found(pairs.size());
  std::vector<char> parsed(pairs.size(), 0), constructed(pairs.size(), 0);
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mu;
  auto work = [&](Searcher* s) {
    try {
      for (size_t i; (i = next.fetch_add(1)) < pairs.size();) {
        bool any = false, made = false;
        found[i] = s->Search(pairs[i], options, &any, &made);
        parsed[i] = any;
        constructed[i] = made;
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mu);
      error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, searchers[t].get());
  if (!pairs.empty()) work(searchers[0].get());
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);  // a programming error, not bad data
  if (stats) {
    stats->searched = static_cast<int>(pairs.size());
    stats->found = stats->no_parse = stats->constructed = 0;
    for (size_t i = 0; i < pairs.size(); ++i) {
      stats->found += found[i].has_value() && !constructed[i];
      stats->constructed += constructed[i];
      stats->no_parse += !parsed[i];
    }
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return found;
}

}  // namespace gda::learning
