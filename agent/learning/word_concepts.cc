#include "agent/learning/word_concepts.h"

#include <algorithm>
#include <map>
#include <set>

#include "agent/dialog/new_words.h"
#include "agent/learning/descriptions.h"
#include "agent/learning/validation.h"
#include "agent/parser/tokenizer.h"

namespace gda::learning {

bool SpellingVariants(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const std::string& s = a.size() <= b.size() ? a : b;
  const std::string& l = a.size() <= b.size() ? b : a;
  if (l == s + "s" || l == s + "es") return true;
  if (s.size() < 4 || l.size() - s.size() > 1) return false;
  // One edit: a substitution (same length) or one letter more in l.
  size_t i = 0;
  while (i < s.size() && s[i] == l[i]) ++i;
  if (s.size() == l.size()) return s.compare(i + 1, std::string::npos, l, i + 1, std::string::npos) == 0;
  return s.compare(i, std::string::npos, l, i + 1, std::string::npos) == 0;
}

std::vector<WordConcept> InducedPropertyWords(const parser::Lexicon& base, const parser::ParserModel& model,
                                              const perception::ConceptStore& concepts,
                                              const std::function<bool(const std::string&)>& may_name) {
  const parser::Lexicon& lex = *model.lexicon;
  const semantics::Ontology& ont = lex.ontology();
  const std::optional<semantics::ConstId> a_i = ont.Find("a_i");
  std::map<std::string, std::set<std::string>> properties;  // word -> the properties its entries name
  std::set<std::string> other;                              // words with an entry naming anything else
  for (const parser::LexicalEntry& e : lex.entries()) {
    if (e.source != parser::EntrySource::kInduced || e.tokens.size() != 1) continue;
    const std::string& w = e.tokens.front();
    if (base.HasWord(w)) continue;
    std::vector<semantics::ConstId> constants;
    lex.pool().CollectConstants(e.term, &constants);
    for (semantics::ConstId c : constants) {
      if (a_i && c == *a_i) continue;
      const std::string& name = ont.constant(c).name;
      if (concepts.Has(name)) properties[w].insert(concepts.Canonical(name));
      else other.insert(w);
    }
    if (constants.empty()) other.insert(w);
  }
  std::vector<WordConcept> out;
  const std::vector<std::string> known = concepts.Predicates();
  for (const auto& [w, ps] : properties) {
    if (other.count(w) || concepts.Has(w) || !may_name(w)) continue;
    std::string induced;
    bool keeps = false;  // a spelling of what induction found
    for (const std::string& p : ps) {
      induced += (induced.empty() ? "" : ",") + p;
      keeps = keeps || SpellingVariants(w, p);
    }
    if (keeps) continue;
    std::string concept = w;
    for (const std::string& p : known)
      if (SpellingVariants(w, p)) concept = concepts.Canonical(p);
    out.push_back({w, induced, concept});
  }
  return out;
}

namespace {

bool Locative(const std::string& w) {
  static const std::set<std::string> kWords = {"on", "in", "at", "from", "near", "by", "under", "beside", "next",
                                               "behind", "inside", "off", "onto", "into", "to", "for", "over"};
  return kWords.count(w) > 0;
}

}  // namespace

std::vector<WordConcept> DescribedNewWords(const std::vector<GroundedPair>& pairs, const parser::Lexicon& lexicon,
                                           const perception::ConceptStore& concepts,
                                           const std::function<bool(const std::string&)>& may_name, double max_p) {
  std::map<std::string, std::map<int, std::set<std::string>>> used;  // word -> object -> workers
  std::map<int, std::set<std::string>> describers;                    // object -> workers
  for (const GroundedPair& pair : pairs) {
    const int oidx = DescribedObject(pair);
    if (oidx < 0) continue;
    describers[oidx].insert(pair.worker);
    for (const std::string& t : parser::Tokenize(pair.utterance)) {
      if (Locative(t)) break;
      const bool word = t.size() >= 3 && std::all_of(t.begin(), t.end(), [](char c) { return c >= 'a' && c <= 'z'; });
      if (word && !lexicon.HasWord(t)) used[t][oidx].insert(pair.worker);
    }
  }
  double all = 0;
  for (const auto& [oidx, who] : describers) all += static_cast<double>(who.size());
  const std::vector<std::string> known_words = lexicon.Words();
  const std::vector<std::string> known_concepts = concepts.Predicates();
  std::vector<WordConcept> out;
  for (const auto& [w, objects] : used) {
    int uses = 0, best = -1, k = 0;
    for (const auto& [oidx, who] : objects) {
      uses += static_cast<int>(who.size());
      if (static_cast<int>(who.size()) > k) best = oidx, k = static_cast<int>(who.size());
    }
    if (k < 2 || concepts.Has(w) || !may_name(w)) continue;
    if (BinomialUpperTail(k, uses, describers[best].size() / all) > max_p) continue;
    std::string concept = w;
    bool spells_a_word = false;
    for (const std::string& p : known_concepts)
      if (SpellingVariants(w, p)) concept = concepts.Canonical(p);
    for (const std::string& x : known_words) spells_a_word = spells_a_word || SpellingVariants(w, x);
    if (spells_a_word && concept == w) continue;
    WordConcept c{w, "", concept};
    c.object = best, c.workers = k, c.uses = uses;
    out.push_back(std::move(c));
  }
  // Two spellings both new ("pill", "pills"): the one more workers used is the concept.
  std::vector<const WordConcept*> by_use;
  for (const WordConcept& c : out) by_use.push_back(&c);
  std::stable_sort(by_use.begin(), by_use.end(),
                   [](const WordConcept* a, const WordConcept* b) { return a->uses > b->uses; });
  std::map<std::string, std::string> means;
  for (size_t i = 0; i < by_use.size(); ++i)
    for (size_t j = 0; j < i && !means.count(by_use[i]->word); ++j)
      if (by_use[j]->concept == by_use[j]->word && !means.count(by_use[j]->word) &&
          SpellingVariants(by_use[i]->word, by_use[j]->word))
        means[by_use[i]->word] = by_use[j]->word;
  for (WordConcept& c : out)
    if (auto it = means.find(c.word); it != means.end() && c.concept == c.word) c.concept = it->second;
  return out;
}

Result<parser::ParserModel> WithWordConcepts(const parser::ParserModel& model, std::vector<WordConcept>* words,
                                             perception::ConceptStore* concepts) {
  const parser::Lexicon& from = *model.lexicon;
  auto ont = semantics::Ontology::Parse(from.ontology().ToString(), "<word concepts>");
  if (!ont.ok()) return ont.status();
  auto item_set = ont->types().Parse("<i,t>");
  if (!item_set.ok()) return item_set.status();
  std::set<std::string> become;
  auto is_property = [&](const std::string& name) {
    const std::optional<semantics::ConstId> c = ont->Find(name);
    return c && ont->constant(*c).type == *item_set;
  };
  // Words that are their own concept first: another word may mean one of them ("pills": "pill").
  for (const bool own : {true, false}) {
    for (auto it = words->begin(); it != words->end();) {
      if ((it->concept == it->word) != own) {
        ++it;
        continue;
      }
      bool ok = is_property(it->concept);
      // A word the term notation cannot name ("lambda") stays unknown.
      if (own && !ok && !ont->Find(it->word) && semantics::IsValidName(it->word))
        ok = ont->Add(it->word, *item_set, false).ok();
      if (own) ok = ok && concepts->AddPredicate(it->word).ok();
      if (ok) {
        become.insert(it->word);
        ++it;
      } else {
        it = words->erase(it);
      }
    }
  }
  parser::ParserModel out;
  out.lexicon = std::make_unique<parser::Lexicon>(std::move(*ont));
  out.weights = model.weights;
  for (const parser::LexicalEntry& e : from.entries()) {
    if (e.source == parser::EntrySource::kInduced && e.tokens.size() == 1 && become.count(e.tokens.front())) continue;
    auto parsed = out.lexicon->ParseLine(from.EntryLine(e));
    if (!parsed.ok()) return parsed.status();
    parsed->source = e.source;
    out.lexicon->Add(std::move(*parsed));
  }
  for (const WordConcept& w : *words) {
    for (const std::string& line : dialog::NewConceptEntryLines(w.word, w.concept)) {
      auto parsed = out.lexicon->ParseLine(line);
      if (!parsed.ok()) return parsed.status();
      parsed->source = parser::EntrySource::kInduced;
      out.lexicon->Add(std::move(*parsed));
    }
  }
  return out;
}

}  // namespace gda::learning
