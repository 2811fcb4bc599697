#include "agent/parser/parser_model.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/parser/training_pairs.h"
#include "agent/semantics/term_reader.h"
#include "agent/util/strings.h"

namespace gda::parser {

Result<ParserModel> ParserModel::LoadSeed(const std::string& data_dir) {
  Result<Lexicon> lex =
      Lexicon::LoadSeed(data_dir + "/parsing/ont.lex", data_dir + "/parsing/lex_bare_nouns.txt");
  if (!lex.ok()) return lex.status();
  ParserModel m;
  m.lexicon = std::make_unique<Lexicon>(std::move(*lex));
  m.weights = Weights::WithPriors();
  return m;
}

Result<ParserModel> ParserModel::Load(const std::string& dir) {
  std::ifstream manifest(dir + "/MODEL");
  if (!manifest) return Status::IoError("cannot open " + dir + "/MODEL (not a parser model directory?)");
  std::string magic;
  int version = 0;
  manifest >> magic >> version;
  if (magic != kMagic) return Status::Corruption(dir + "/MODEL: not a gda parser model (bad magic)");
  if (version > kVersion) {
    return Status::Unsupported(dir + "/MODEL: model version " + std::to_string(version) +
                               " is newer than this gda (reads up to " + std::to_string(kVersion) + ")");
  }
  if (version < 1) return Status::Corruption(dir + "/MODEL: bad version");
  Result<semantics::Ontology> ont = semantics::Ontology::Load(dir + "/ontology.lex");
  if (!ont.ok()) return ont.status();
  ParserModel m;
  m.lexicon = std::make_unique<Lexicon>(std::move(*ont));
  GDA_RETURN_IF_ERROR(m.lexicon->LoadFile(dir + "/lexicon.lex"));
  Result<Weights> w = Weights::Load(dir + "/weights.bin");
  if (!w.ok()) return w.status();
  m.weights = std::move(*w);
  return m;
}

Status ParserModel::Save(const std::string& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::IoError("cannot create " + dir + ": " + ec.message());
  {
    std::ofstream out(dir + "/MODEL", std::ios::trunc);
    out << kMagic << " " << kVersion << "\n";
    out << "entries " << lexicon->entries().size() << " induced " << lexicon->CountSource(EntrySource::kInduced)
        << " weights " << weights.size() << "\n";
    if (!out) return Status::IoError("cannot write " + dir + "/MODEL");
  }
  {
    std::ofstream out(dir + "/ontology.lex", std::ios::trunc);
    out << lexicon->ontology().ToString();
    if (!out) return Status::IoError("cannot write " + dir + "/ontology.lex");
  }
  GDA_RETURN_IF_ERROR(lexicon->Save(dir + "/lexicon.lex"));
  return weights.Save(dir + "/weights.bin");
}

Status ParserModel::CheckSeed(const std::string& data_dir, size_t* entries, size_t* pairs) {
  auto seed = LoadSeed(data_dir);
  if (!seed.ok()) return seed.status();
  if (seed->lexicon->entries().empty())
    return Status::Corruption(data_dir + "/parsing/lex_bare_nouns.txt: no lexical entries");
  // The default Initial agent's additions (AgentModel::BuildSeed), by file:line.
  for (const char* file : {"/parsing/lex_initial.txt", "/parsing/lex_after_seed.txt"}) {
    const std::string path = data_dir + file;
    if (!std::filesystem::exists(path)) continue;
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) return Status::IoError(path + ": cannot read file");
    GDA_RETURN_IF_ERROR(seed->lexicon->LoadText(text.str(), path, EntrySource::kSeed));
  }
  const std::string pairs_path = data_dir + "/parsing/parser_init_commands.txt";
  auto seed_pairs = LoadTrainingPairs(pairs_path);
  if (!seed_pairs.ok()) return seed_pairs.status();
  if (seed_pairs->empty()) return Status::Corruption(pairs_path + ": no seed pairs");
  for (const TrainingPair& p : *seed_pairs) {
    semantics::TermPool pool(&seed->lexicon->pool());
    auto term = semantics::ReadTerm(&pool, p.form);
    if (!term.ok()) return Status::AtLine(pairs_path, p.line, term.status().message());
    if (!seed->lexicon->categories().Parse(p.category).ok())
      return Status::AtLine(pairs_path, p.line, "unknown category '" + p.category + "'");
  }
  if (entries) *entries = seed->lexicon->entries().size();
  if (pairs) *pairs = seed_pairs->size();
  return Status::Ok();
}

Result<ParserModel> ParserModel::Clone() const {
  auto copy = lexicon->Clone();
  if (!copy.ok()) return copy.status();
  ParserModel out;
  out.lexicon = std::make_unique<Lexicon>(std::move(*copy));
  out.weights = weights;
  return out;
}

}  // namespace gda::parser
