#include "agent/dialog/understanding.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "agent/parser/tokenizer.h"
#include "agent/semantics/term_writer.h"

namespace gda::dialog {
namespace {



// The role an atom answers, given its type and the question asked.
std::optional<Role> RoleOfAtom(const std::string& type, std::optional<Role> asked) {
  auto fits = [&](Role r) {
    if (type == "i") return r == Role::kPatient;
    if (type == "p") return r == Role::kRecipient;
    if (type == "l") return r == Role::kSource || r == Role::kGoal;
    if (type == "a") return r == Role::kAction;
    return false;
  };
  if (asked) {
    // An answer to "What should I deliver?" that grounds to a room is a misreading, not a goal.
    if (fits(*asked)) return asked;
    return std::nullopt;
  }
  if (type == "i") return Role::kPatient;
  if (type == "p") return Role::kRecipient;
  if (type == "l") return Role::kGoal;
  return std::nullopt;
}

// One denotation's mass added to the roles it fills: an action to its
// arguments' roles (alone, a bare verb: the action only), an atom to the role
// its type answers.
void AddToRoles(const std::string& head, semantics::TypeId type, const std::vector<std::string>& args, double conf,
                const semantics::Ontology& ontology, std::optional<Role> asked_role, RoleDistributions* roles) {
  const std::vector<Role>& action_roles = RolesOfAction(head);
  if (!action_roles.empty()) {
    (*roles)[Role::kAction][head] += conf;
    for (size_t a = 0; a < args.size() && a < action_roles.size(); ++a) (*roles)[action_roles[a]][args[a]] += conf;
  } else if (auto role = RoleOfAtom(ontology.types().AtomName(type), asked_role)) {
    (*roles)[*role][head] += conf;
  }
}

}  // namespace

std::pair<std::string, std::vector<std::string>> SplitDenotation(const std::string& d) {
  size_t open = d.find('(');
  if (open == std::string::npos || d.back() != ')') return {d, {}};
  std::vector<std::string> args;
  std::string cur;
  for (size_t i = open + 1; i + 1 < d.size(); ++i) {
    if (d[i] == ',') {
      args.push_back(cur);
      cur.clear();
    } else if (d[i] != ' ') {
      cur += d[i];
    }
  }
  args.push_back(cur);
  return {d.substr(0, open), args};
}

nlohmann::json Understanding::ToJson() const { return UnderstandingRecord::Of(*this).ToJson(); }

UnderstandingRecord UnderstandingRecord::Of(const Understanding& u) {
  UnderstandingRecord out;
  out.tokens = u.tokens;
  out.unknown_words = u.unknown_words;
  out.readings.reserve(u.readings.size());
  for (const Reading& r : u.readings) out.readings.push_back({r.category, r.form, r.score, r.weight, r.groundings});
  out.bx = u.bx;
  out.yes_no = u.yes_no;
  out.perceptual_predicates = u.perceptual_predicates;
  return out;
}

nlohmann::json UnderstandingRecord::ToJson() const {
  nlohmann::json readings_j = nlohmann::json::array();
  for (const ReadingRecord& r : readings) {
    nlohmann::json g = nlohmann::json::array();
    for (const auto& [d, c] : r.groundings) g.push_back({{"denotation", d}, {"confidence", c}});
    readings_j.push_back({{"category", r.category}, {"form", r.form}, {"score", r.score}, {"weight", r.weight}, {"groundings", std::move(g)}});
  }
  nlohmann::json bx_j = nlohmann::json::object();
  for (const auto& [role, dist] : bx) bx_j[RoleName(role)] = dist;
  return {{"tokens", tokens},
          {"unknown_words", unknown_words},
          {"readings", std::move(readings_j)},  // moved: an initializer list copies lvalues
          {"bx", std::move(bx_j)},
          {"yes_no", yes_no ? nlohmann::json(*yes_no) : nlohmann::json(nullptr)},
          {"perceptual_predicates", perceptual_predicates}};
}

RoleDistributions RoleDistributionsOf(const std::vector<Reading>& readings, const semantics::Ontology& ontology,
                                      std::optional<Role> asked_role) {
  RoleDistributions bx;
  std::map<Role, double> mentioned;  // reading weight that spoke about each role
  for (const Reading& r : readings) {
    std::map<Role, RoleDistribution> local = r.roles;
    if (local.empty()) {
      for (const auto& [denotation, conf] : r.groundings) {
        auto [head, args] = SplitDenotation(denotation);
        auto head_id = ontology.Find(head);
        if (head_id) AddToRoles(head, ontology.constant(*head_id).type, args, conf, ontology, asked_role, &local);
      }
    }
    for (auto& [role, dist] : local) {
      double total = 0;
      for (const auto& [v, m] : dist) total += m;
      if (total <= 0) continue;
      for (const auto& [v, m] : dist) bx[role][v] += r.weight * m / total;
      mentioned[role] += r.weight;
    }
  }
  for (auto& [role, dist] : bx) {
    double silent = std::max(0.0, 1.0 - mentioned[role]);
    if (silent > 1e-12) dist[kUnknownValue] += silent;
    double total = 0;
    for (const auto& [v, m] : dist) total += m;
    for (auto& [v, m] : dist) m /= total;
  }
  return bx;
}

namespace {

// The action a command's verb names when the words give it no arguments: a
// parse of category M/... ("deliver" :- M/PP/NP, "move" :- M/PP) whose body
// applies an action constant. Empty for anything else.
std::string BareVerbAction(const semantics::TermPool& pool, const parser::CachedParse& p) {
  const std::string& category = p.category;
  if (category.size() < 2 || category[0] != 'M' || (category[1] != '/' && category[1] != '\\')) return "";
  semantics::TermId t = p.term;
  while (pool.kind(t) == semantics::TermKind::kLambda) t = pool.body(t);
  if (pool.kind(t) != semantics::TermKind::kApply) return "";
  semantics::TermId head = pool.child(t, 0);
  if (pool.kind(head) != semantics::TermKind::kConstant) return "";
  const std::string name = pool.ontology().constant(pool.node(head).sym).name;
  return RolesOfAction(name).empty() ? "" : name;
}

// A hurried worker's bare verb ("deliver", "Go", "move"): no parse of the
// words is a command, but a verb's parses say which action is meant. Each
// becomes a reading with only the action (its roles stay open for the dialog
// to ask), grounded to the action's name; the first such parse per action.
// The verb alone does not say which of its actions is meant ("move": go, or
// move something), and its entries' weights were learnt from commands with
// their arguments, so every action it can mean gets the best one's score.
void AddBareVerbs(const semantics::TermPool& pool, const std::vector<parser::CachedParse>& parses,
                  std::vector<Reading>* readings) {
  std::set<std::string> seen;
  const size_t first = readings->size();
  for (const parser::CachedParse& p : parses) {
    const std::string action = BareVerbAction(pool, p);
    if (action.empty() || !seen.insert(action).second) continue;
    Reading r;
    r.category = p.category;
    r.form = p.form;
    r.score = p.score;
    r.groundings = {{action, 1.0}};
    r.roles[Role::kAction][action] = 1.0;
    readings->push_back(std::move(r));
  }
  if (readings->size() <= first) return;
  double best = (*readings)[first].score;
  for (size_t i = first; i < readings->size(); ++i) best = std::max(best, (*readings)[i].score);
  for (size_t i = first; i < readings->size(); ++i) (*readings)[i].score = best;
}

// The k best parses of some tokens, and the pool their terms are in.
struct ParsesRead {
  std::unique_ptr<parser::ParseResult> fresh;             // parsed now: its pool
  std::shared_ptr<const parser::ParsedUtterance> found;   // the cache's: an overlay of its pool
  std::unique_ptr<semantics::TermPool> overlay;
  std::vector<parser::CachedParse> parses;                // best first
  semantics::TermPool& pool() { return fresh ? fresh->pool() : *overlay; }
};

// The cache's parses when it has them (and the dialog has learnt no words,
// whose entries would change them), else parsed now and kept there. Grounding
// builds terms, so it never runs in a cached pool itself: parsed now, in the
// parse's pool as without a cache; found, in an overlay of this call's own.
// False when the parser refuses the tokens.
bool ReadParses(const parser::CkyParser& parser, const std::vector<std::string>& tokens,
                const UnderstandingOptions& options, ParsesRead* out) {
  parser::ParseCache* cache =
      options.extra_entries && !options.extra_entries->empty() ? nullptr : options.parse_cache;
  std::string key;
  uint64_t generation = 0;
  if (cache) {
    key = parser::ParseCache::Key(tokens, options.k);
    generation = parser::ParseCache::Generation(parser.lexicon());
    if ((out->found = cache->Find(key, generation))) {
      out->overlay = std::make_unique<semantics::TermPool>(out->found->pool.get(), /*expected_terms=*/64);
      out->parses = out->found->parses;
      return true;
    }
  }
  parser::ParseOptions popts;
  popts.k = options.k;
  popts.extra_entries = options.extra_entries;
  auto result = parser.ParseTokens(tokens, popts);
  if (!result.ok()) return false;
  out->fresh = std::move(*result);
  parser::ParseResult& pr = *out->fresh;
  if (cache) {
    auto kept = parser::CompactParses(pr);
    out->parses = kept->parses;
    for (size_t i = 0; i < out->parses.size(); ++i) out->parses[i].term = pr.parses()[i].term;
    cache->Insert(key, std::move(kept), generation);
    return true;
  }
  for (const parser::Parse& p : pr.parses())
    out->parses.push_back({pr.CategoryString(p), pr.FormString(p), p.score, p.term});
  return true;
}

}  // namespace

void KeepGroundings(const std::vector<grounding::Grounding>& all, const semantics::Ontology& ontology,
                    std::optional<Role> asked_role, Reading* r) {
  r->groundings.clear();
  r->roles.clear();
  // Each (role, constant)'s mass summed in the groundings' order, as adding to
  // the maps one grounding at a time would (the same doubles), but by index:
  // "move the object" has ~20,000 groundings and only ~60 distinct values.
  constexpr size_t kRoles = kAllRoles.size();
  thread_local std::vector<double> mass;
  thread_local std::vector<uint8_t> seen;
  thread_local std::vector<uint32_t> touched;  // role * size + constant, in first-touch order
  auto clear = [] {
    for (uint32_t at : touched) mass[at] = 0.0, seen[at] = 0;
    touched.clear();
  };
  clear();  // (left set only if the last call threw)
  const size_t n = ontology.size();
  if (mass.size() < kRoles * n) mass.assign(kRoles * n, 0.0), seen.assign(kRoles * n, 0);
  auto add = [&](Role role, semantics::ConstId c, double conf) {
    const size_t at = static_cast<size_t>(role) * n + static_cast<size_t>(c);
    if (!seen[at]) seen[at] = 1, touched.push_back(static_cast<uint32_t>(at));
    mass[at] += conf;
  };
  semantics::ConstId last_head = -1;
  const std::vector<Role>* action_roles = nullptr;
  std::optional<Role> atom_role;
  for (const grounding::Grounding& g : all) {
    const grounding::Denotation& d = g.denotation;
    if (static_cast<int>(r->groundings.size()) < kGroundingsKept)
      r->groundings.push_back({d.ToString(ontology), g.confidence});
    if (d.kind == grounding::Denotation::Kind::kTruth || d.head < 0) continue;
    if (d.head != last_head) {  // groundings come in runs of one head: look its roles up once a run
      const semantics::Constant& head = ontology.constant(d.head);
      last_head = d.head;
      action_roles = &RolesOfAction(head.name);
      atom_role = action_roles->empty() ? RoleOfAtom(ontology.types().AtomName(head.type), asked_role) : std::nullopt;
    }
    if (!action_roles->empty()) {
      add(Role::kAction, d.head, g.confidence);
      for (size_t a = 0; a < d.args.size() && a < action_roles->size(); ++a)
        add((*action_roles)[a], d.args[a], g.confidence);
    } else if (atom_role) {
      add(*atom_role, d.head, g.confidence);
    }
  }
  for (uint32_t at : touched)
    r->roles[static_cast<Role>(at / n)][ontology.constant(static_cast<semantics::ConstId>(at % n)).name] = mass[at];
  clear();
}

Understanding Understand(const parser::CkyParser& parser, const grounding::Grounder& grounder,
                         const grounding::KnowledgeBase& kb, const std::string& utterance,
                         const UnderstandingOptions& options) {
  Understanding u;
  u.tokens = parser::Tokenize(utterance);
  for (const std::string& t : u.tokens)
    if (!parser.lexicon().HasWord(t) &&
        std::find(u.unknown_words.begin(), u.unknown_words.end(), t) == u.unknown_words.end())
      u.unknown_words.push_back(t);
  if (u.tokens.empty()) return u;
  ParsesRead parsed;
  if (!ReadParses(parser, u.tokens, options, &parsed)) return u;
  semantics::TermPool& pool = parsed.pool();
  const semantics::Ontology& ontology = parser.lexicon().ontology();
  for (const parser::CachedParse& p : parsed.parses) {
    if (options.grounded_from) *options.grounded_from = Reading::GroundedFrom();
    auto groundings = grounder.Ground(&pool, p.term);
    if (!groundings.ok() || groundings->empty()) continue;
    Reading r;
    r.category = p.category;
    r.form = p.form;
    r.score = p.score;
    KeepGroundings(*groundings, ontology, options.asked_role, &r);
    if (options.grounded_from) {
      r.grounded_from = std::move(*options.grounded_from);
      r.grounded_from.valid = true;
      r.grounded_from.ontology_size = ontology.size();
      r.grounded_from.asked_role = options.asked_role;
    }
    if (u.perceptual_predicates.empty() && u.readings.empty()) {
      std::vector<semantics::ConstId> constants;
      pool.CollectConstants(p.term, &constants);
      for (semantics::ConstId c : constants) {
        const semantics::Constant& k = ontology.constant(c);
        if (ontology.types().ToString(k.type) == "<i,t>" && !kb.IsMapPredicate(c)) u.perceptual_predicates.push_back(k.name);
      }
    }
    u.readings.push_back(std::move(r));
  }
  if (options.command) {
    auto is_action = [](const Reading& r) {
      return r.category == "M" && !r.groundings.empty() && !SplitDenotation(r.groundings.front().first).second.empty();
    };
    if (!std::any_of(u.readings.begin(), u.readings.end(), is_action)) AddBareVerbs(pool, parsed.parses, &u.readings);
    if (std::any_of(u.readings.begin(), u.readings.end(), is_action))
      u.readings.erase(std::remove_if(u.readings.begin(), u.readings.end(),
                                      [&](const Reading& r) { return r.category != "M"; }),
                       u.readings.end());
  }
  if (options.asked_role) {
    // The question says what kind of thing the answer is: "bob" answering "Who should I
    // deliver this to?" is the person, not his office (a name reads as both).
    auto atom_fits = [&](const Reading& r, bool want) {
      if (r.groundings.empty()) return false;
      auto [head, args] = SplitDenotation(r.groundings.front().first);
      auto id = ontology.Find(head);
      if (!args.empty() || !id) return false;
      const bool fits = RoleOfAtom(ontology.types().AtomName(ontology.constant(*id).type), options.asked_role) ==
                        options.asked_role;
      return fits == want;
    };
    if (std::any_of(u.readings.begin(), u.readings.end(), [&](const Reading& r) { return atom_fits(r, true); }))
      u.readings.erase(std::remove_if(u.readings.begin(), u.readings.end(),
                                      [&](const Reading& r) { return atom_fits(r, false); }),
                       u.readings.end());
  }
  // Readings share the utterance's belief by a softmax over their parse scores.
  if (!u.readings.empty()) {
    double best = u.readings.front().score, total = 0;
    for (const Reading& r : u.readings) best = std::max(best, r.score);
    for (Reading& r : u.readings) total += (r.weight = std::exp(r.score - best));
    for (Reading& r : u.readings) r.weight /= total;
  }
  // Confirmations: the best reading that grounds to yes or no decides.
  for (const Reading& r : u.readings) {
    if (r.groundings.empty()) continue;
    const std::string& top = r.groundings.front().first;
    if (top == "yes" || top == "no") {
      u.yes_no = top == "yes";
      break;
    }
  }
  u.bx = RoleDistributionsOf(u.readings, ontology, options.asked_role);
  return u;
}

}  // namespace gda::dialog
