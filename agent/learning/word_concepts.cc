#include "agent/learning/word_concepts.h"

#include <map>
#include <set>

#include "agent/dialog/new_words.h"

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

Result<parser::ParserModel> WithWordConcepts(const parser::ParserModel& model, std::vector<WordConcept>* words,
                                             perception::ConceptStore* concepts) {
  const parser::Lexicon& from = *model.lexicon;
  auto ont = semantics::Ontology::Parse(from.ontology().ToString(), "<word concepts>");
  if (!ont.ok()) return ont.status();
  auto item_set = ont->types().Parse("<i,t>");
  if (!item_set.ok()) return item_set.status();
  std::set<std::string> become;
  for (auto it = words->begin(); it != words->end();) {
    bool ok = true;
    if (it->concept == it->word) {
      const std::optional<semantics::ConstId> c = ont->Find(it->word);
      ok = c ? ont->constant(*c).type == *item_set : ont->Add(it->word, *item_set, false).ok();
      ok = ok && concepts->AddPredicate(it->word).ok();
    }
    if (ok) {
      become.insert(it->word);
      ++it;
    } else {
      it = words->erase(it);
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
