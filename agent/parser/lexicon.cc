#include "agent/parser/lexicon.h"

#include <fstream>
#include <sstream>
#include <unordered_set>

#include "agent/semantics/term_reader.h"
#include "agent/semantics/term_writer.h"
#include "agent/util/strings.h"

namespace gda::parser {

using semantics::Ontology;
using semantics::TermPool;

Lexicon::Lexicon(Ontology ontology)
    : ontology_(std::make_unique<Ontology>(std::move(ontology))),
      pool_(std::make_unique<TermPool>(ontology_.get())),
      categories_(std::make_unique<CategoryTable>()) {}

Result<Lexicon> Lexicon::LoadSeed(const std::string& ontology_path, const std::string& lexicon_path) {
  Result<Ontology> ont = Ontology::Load(ontology_path);
  if (!ont.ok()) return ont.status();
  Lexicon lex(std::move(*ont));
  GDA_RETURN_IF_ERROR(lex.LoadFile(lexicon_path));
  return lex;
}

Result<Lexicon> Lexicon::Clone() const {
  Result<Ontology> ont = Ontology::Parse(ontology_->ToString(), "<clone>");
  if (!ont.ok()) return ont.status();
  Lexicon copy(std::move(*ont));
  for (const LexicalEntry& e : entries_) {
    Result<LexicalEntry> parsed = copy.ParseLine(EntryLine(e));
    if (!parsed.ok()) return parsed.status();
    parsed->source = e.source;
    copy.Add(std::move(*parsed));
  }
  return copy;
}

Status Lexicon::LoadFile(const std::string& path, EntrySource source) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError("cannot open lexicon file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return LoadText(ss.str(), path, source);
}

Status Lexicon::LoadText(std::string_view text, const std::string& source_name, EntrySource source) {
  int line_no = 0;
  for (const std::string& raw : Split(text, '\n')) {
    ++line_no;
    std::string_view line = Trim(raw);
    if (line == "# induced") source = EntrySource::kInduced;  // written by ToText()
    if (line == "# not lent") source = EntrySource::kNotLent;
    if (line.empty() || line[0] == '#') continue;
    Result<LexicalEntry> e = ParseLine(line);
    if (!e.ok()) return Status::AtLine(source_name, line_no, e.status().message());
    e->source = source;
    Add(std::move(*e));
  }
  return Status::Ok();
}

Result<LexicalEntry> Lexicon::ParseLine(std::string_view line) {
  line = Trim(line);
  size_t sep = line.find(":-");
  if (sep == std::string_view::npos) {
    return Status::InvalidArgument("expected 'surface :- Category : semantics', got '" + std::string(line) + "'");
  }
  std::string_view surface = Trim(line.substr(0, sep));
  std::string_view rest = line.substr(sep + 2);
  size_t colon = rest.find(':');  // categories never contain ':'
  if (colon == std::string_view::npos) return Status::InvalidArgument("expected ': semantics' after the category");
  std::string_view cat_text = Trim(rest.substr(0, colon));
  std::string_view sem_text = Trim(rest.substr(colon + 1));
  LexicalEntry e;
  for (const std::string& w : Split(surface, ' ')) {
    if (!w.empty()) e.tokens.push_back(ToLower(w));
  }
  if (e.tokens.empty()) return Status::InvalidArgument("empty surface form");
  Result<CategoryId> cat = categories_->Parse(cat_text);
  if (!cat.ok()) return cat.status();
  e.category = *cat;
  if (sem_text.empty()) return Status::InvalidArgument("empty semantics");
  Result<semantics::TermId> term = semantics::ReadTerm(pool_.get(), sem_text);
  if (!term.ok()) return term.status();
  e.term = *term;
  e.key = StableStringHash(EntryLine(e));
  return e;
}

size_t Lexicon::Add(LexicalEntry entry) {
  if (entry.key == 0) entry.key = StableStringHash(EntryLine(entry));
  auto it = by_key_.find(entry.key);
  if (it != by_key_.end()) return it->second;
  // Recomputed even when set: a copied entry may carry another lexicon's id.
  entry.canonical = pool_->Canonical(entry.term);
  size_t index = entries_.size();
  by_first_word_[entry.tokens[0]].push_back(index);
  by_key_.emplace(entry.key, index);
  entries_.push_back(std::move(entry));
  return index;
}

std::string Lexicon::EntryLine(size_t index) const { return EntryLine(entries_[index]); }

std::string Lexicon::EntryLine(const LexicalEntry& e) const {
  return Join(e.tokens, " ") + " :- " + categories_->ToString(e.category) + " : " +
         semantics::WriteTerm(*pool_, e.term);
}

std::string Lexicon::ToText() const {
  std::string out;
  constexpr EntrySource kOrder[] = {EntrySource::kSeed, EntrySource::kNotLent, EntrySource::kInduced};
  for (EntrySource source : kOrder) {
    bool marked = false;
    for (const LexicalEntry& e : entries_) {
      if (e.source != source) continue;
      if (!marked && source != EntrySource::kSeed)
        out += source == EntrySource::kInduced ? "\n# induced\n" : "\n# not lent\n";
      marked = true;
      out += EntryLine(e) + "\n";
    }
  }
  return out;
}

Status Lexicon::Save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Status::IoError("cannot write lexicon file " + path);
  out << ToText();
  return out ? Status::Ok() : Status::IoError("write failed: " + path);
}

const std::vector<size_t>* Lexicon::EntriesStartingWith(const std::string& token) const {
  auto it = by_first_word_.find(token);
  return it == by_first_word_.end() ? nullptr : &it->second;
}

std::vector<std::string> Lexicon::Words() const {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  for (const LexicalEntry& e : entries_) {
    if (e.tokens.size() == 1 && seen.insert(e.tokens[0]).second) out.push_back(e.tokens[0]);
  }
  return out;
}

std::vector<std::string> Lexicon::BorrowableWords() const {
  std::vector<std::string> out;
  for (const std::string& w : Words()) {
    bool name = true, seed = false;
    for (size_t i : *EntriesStartingWith(w)) {
      const LexicalEntry& e = entries_[i];
      seed = seed || e.source == EntrySource::kSeed;
      if (e.tokens.size() != 1) continue;
      // A predicate constant ("center :- N : middle") is a meaning to lend.
      const bool entity = pool_->kind(e.term) == semantics::TermKind::kConstant &&
                          !pool_->types().IsFunction(ontology_->constant(pool_->node(e.term).sym).type);
      if (!entity) name = false;
    }
    if (!name && seed) out.push_back(w);
  }
  return out;
}

size_t Lexicon::CountSource(EntrySource s) const {
  size_t n = 0;
  for (const LexicalEntry& e : entries_) n += e.source == s;
  return n;
}

}  // namespace gda::parser
