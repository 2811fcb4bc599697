#include "agent/dialog/agent_model.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/dialog/new_words.h"
#include "agent/parser/features.h"
#include "agent/parser/perceptron_trainer.h"
#include "agent/parser/training_pairs.h"
#include "agent/parser/wordnet_vectors.h"
#include "agent/util/crypto.h"
#include "agent/world/world_lexicon.h"

namespace gda::dialog {
namespace fs = std::filesystem;

namespace {

// The world's perceptual vocabulary (data/ispy32/predicates.txt) as noun and
// adjective entries over new <i,t> predicates: "the red can" is red ∧ can, not
// blue ∧ can borrowed from the nearest seed word. The predicates stay untrained
// (confidence 0.5) until people label objects with them. Words the lexicon has
// already for objects and words that are not single lower-case tokens
// ("half-full") are left; a word known only for rooms ("top :- N : north") gets
// the object sense too: "the container with red top" had to skip "top", and
// training on that taught the parser to skip it in "the top left pod".
bool HasObjectSense(const parser::Lexicon& lexicon, const std::string& w) {
  const std::vector<size_t>* ids = lexicon.EntriesStartingWith(w);
  if (!ids) return false;
  for (size_t i : *ids) {
    const parser::LexicalEntry& e = lexicon.entry(i);
    if (e.tokens.size() != 1) continue;
    if (lexicon.ontology().types().ToString(lexicon.pool().type(e.term)).find('i') != std::string::npos) return true;
  }
  return false;
}

Status AddConceptWords(const std::vector<std::string>& words, parser::Lexicon* lexicon) {
  auto type = lexicon->ontology().types().Parse("<i,t>");
  if (!type.ok()) return type.status();
  std::string text;
  for (const std::string& w : words) {
    if (w.empty() || HasObjectSense(*lexicon, w) ||
        !std::all_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; }))
      continue;
    if (!lexicon->ontology().Find(w)) {
      auto added = lexicon->ontology().Add(w, *type, false);
      if (!added.ok()) return added.status();
    }
    for (const std::string& line : NewConceptEntryLines(w)) text += line + "\n";
  }
  return lexicon->LoadText(text, "world concepts", parser::EntrySource::kSeed);
}

// A person's name read as their office ("go to dave") is a metonymy: where the
// person reads as well ("take the can to dave": a delivery, not a relocation to
// his office) the person wins, by this prior, unless training says otherwise.
constexpr float kMetonymyPrior = -2.0f;

Status DoubtMetonymies(const world::Office& office, parser::Lexicon* lexicon, parser::Weights* weights) {
  for (const std::string& line : world::OfficeForNameLines(office)) {
    auto entry = lexicon->ParseLine(line);
    if (!entry.ok()) return entry.status();
    weights->Set(parser::feature::LexicalKey(entry->key), kMetonymyPrior);
  }
  return Status::Ok();
}

const char* const kFiles[] = {"parser/MODEL", "parser/ontology.lex", "parser/lexicon.lex", "parser/weights.bin",
                              "concepts.json", "config.json"};

Result<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A snapshot's content id: SHA-256 (libcrypto, the hash the HIT's codes use)
// over each file in kFiles order as "name NUL size NUL bytes" (a missing file
// is size 0), as 64 hex digits. The framing keeps a byte from moving between a
// name and a file unnoticed.
std::string ContentId(const std::string& dir) {
  Sha256Stream h;
  for (const char* f : kFiles) {
    auto bytes = ReadFile(dir + "/" + f);
    const std::string content = bytes.ok() ? *bytes : "";
    h.Update(f);
    h.Update(std::string_view("\0", 1));
    h.Update(std::to_string(content.size()));
    h.Update(std::string_view("\0", 1));
    h.Update(content);
  }
  return ToHex(h.Finish());
}

// Snapshots written before the SHA-256 ids carry 16 hex digits of FNV-1a over
// each file's name and bytes. Kept only to check those manifests, so that
// installed snapshots, and the phases and assignments naming them, keep
// loading; a new snapshot never gets one.
constexpr size_t kLegacyIdSize = 16;

uint64_t Fnv1a(uint64_t h, const std::string& bytes) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string LegacyFnvContentId(const std::string& dir) {
  uint64_t h = 1469598103934665603ull;
  for (const char* f : kFiles) {
    auto bytes = ReadFile(dir + "/" + f);
    h = Fnv1a(Fnv1a(h, f), bytes.ok() ? *bytes : "");
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The perceptual predicates of the ontology: constants of type <i,t>.
std::vector<std::string> PerceptualPredicates(const semantics::Ontology& ontology) {
  std::vector<std::string> out;
  for (size_t c = 0; c < ontology.size(); ++c) {
    const semantics::Constant& k = ontology.constant(static_cast<semantics::ConstId>(c));
    if (ontology.types().ToString(k.type) == "<i,t>") out.push_back(k.name);
  }
  return out;
}

}  // namespace

Status AgentModel::Finish(bool word_vectors) {
  if (word_vectors) {
    auto vectors = parser::LoadDefaultWordVectors(world_->paths().data_dir);
    if (vectors.ok()) {
      auto shared = std::make_shared<const parser::WordVectors>(std::move(*vectors));
      similarity_ = std::make_unique<parser::SimilarityIndex>(shared, lexicon().BorrowableWords());
    } else {
      spdlog::warn("no word vectors, unknown words will not borrow entries: {}", vectors.status().message());
    }
  }
  parser_ = std::make_unique<parser::CkyParser>(&lexicon(), &parser_model_.weights, similarity_.get());
  name_words_ = NameWords(world_->office());
  auto kb = grounding::KnowledgeBase::Build(world_->office(), lexicon().ontology());
  if (!kb.ok()) return kb.status();
  kb_ = std::make_unique<grounding::KnowledgeBase>(std::move(*kb));
  return Status::Ok();
}

Result<std::unique_ptr<AgentModel>> AgentModel::BuildSeed(std::shared_ptr<const world::World> world,
                                                          const SeedOptions& options) {
  std::unique_ptr<AgentModel> m(new AgentModel());
  m->world_ = std::move(world);
  const std::string parsing = m->world_->paths().data_dir + "/parsing/";
  auto seed = parser::ParserModel::LoadSeed(m->world_->paths().data_dir);
  if (!seed.ok()) return seed.status();
  m->parser_model_ = std::move(*seed);
  if (options.world_names) {
    GDA_RETURN_IF_ERROR(m->lexicon().LoadText(world::WorldLexiconText(m->world_->office()), "world names",
                                              parser::EntrySource::kSeed));
    GDA_RETURN_IF_ERROR(AddConceptWords(m->world_->predicates(), &m->lexicon()));
    auto initial = ReadFile(parsing + "lex_initial.txt");
    if (!initial.ok()) return initial.status();
    GDA_RETURN_IF_ERROR(m->lexicon().LoadText(*initial, parsing + "lex_initial.txt", parser::EntrySource::kSeed));
    GDA_RETURN_IF_ERROR(DoubtMetonymies(m->world_->office(), &m->lexicon(), &m->parser_model_.weights));
  }
  GDA_RETURN_IF_ERROR(m->Finish(options.word_vectors));
  auto pairs = parser::LoadTrainingPairs(parsing + options.pairs);
  if (!pairs.ok()) return pairs.status();
  parser::TrainOptions train;
  train.epochs = options.epochs;
  // Training sees only the seed words; borrowing for unknown words is for parse time.
  parser::CkyParser trainer_parser(&m->lexicon(), &m->parser_model_.weights, nullptr);
  parser::PerceptronTrainer trainer(&trainer_parser, train);
  auto start = std::chrono::steady_clock::now();
  auto stats = trainer.Train(*pairs, &m->parser_model_.weights);
  if (!stats.ok()) return stats.status();
  spdlog::info("seed parser trained on {} pairs, {} epochs, {:.1f} s", pairs->size(), options.epochs,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (options.world_names && std::filesystem::exists(parsing + "lex_after_seed.txt")) {
    // Readings no seed pair exercises, added once the seed weights are set:
    // trained with them, the perceptron's wrong parses changed and so did
    // the weights of unrelated entries (a bare "room" moved "from the lab to
    // office b" to the conference room). A world without the file has none.
    auto after = ReadFile(parsing + "lex_after_seed.txt");
    if (!after.ok()) return after.status();
    GDA_RETURN_IF_ERROR(
        m->lexicon().LoadText(*after, parsing + "lex_after_seed.txt", parser::EntrySource::kNotLent));
  }
  // The lexicon gained induced entries; rebuild what depends on it.
  GDA_RETURN_IF_ERROR(m->Finish(options.word_vectors));
  auto concepts = perception::ConceptStore::Create(m->world_->objects());
  if (!concepts.ok()) return concepts.status();
  m->concepts_ = std::make_unique<perception::ConceptStore>(std::move(*concepts));
  for (const std::string& p : PerceptualPredicates(m->lexicon().ontology()))
    if (!m->concepts_->Has(p)) GDA_RETURN_IF_ERROR(m->concepts_->AddPredicate(p));
  return m;
}

Result<std::unique_ptr<AgentModel>> AgentModel::Load(const std::string& dir, std::shared_ptr<const world::World> world,
                                                     bool word_vectors) {
  auto manifest_text = ReadFile(dir + "/manifest.json");
  if (!manifest_text.ok()) return Status::NotFound(dir + ": not an agent snapshot (no manifest.json)");
  nlohmann::json manifest = nlohmann::json::parse(*manifest_text, nullptr, false);
  if (manifest.is_discarded() || manifest.value("format", "") != kFormat)
    return Status::Corruption(dir + "/manifest.json: not a gda agent snapshot manifest");
  if (manifest.value("version", 0) > kVersion)
    return Status::Unsupported(dir + ": snapshot format version " + std::to_string(manifest.value("version", 0)) +
                               " is newer than this gda (" + std::to_string(kVersion) + ")");
  std::unique_ptr<AgentModel> m(new AgentModel());
  m->world_ = std::move(world);
  auto parser_model = parser::ParserModel::Load(dir + "/parser");
  if (!parser_model.ok()) return parser_model.status();
  m->parser_model_ = std::move(*parser_model);
  auto config_text = ReadFile(dir + "/config.json");
  if (!config_text.ok()) return config_text.status();
  nlohmann::json config_json = nlohmann::json::parse(*config_text, nullptr, false);
  if (config_json.is_discarded())  // a cut-off or hand-edited file: say so, not "not an object"
    return Status::Corruption(dir + "/config.json: not valid JSON (cut off or edited?)");
  auto config = AgentConfig::FromJson(config_json);
  if (!config.ok()) return Status::Corruption(dir + "/config.json: " + config.status().message());
  m->config_ = *config;
  auto cache = perception::ContextCache::Build(m->world_->objects());
  if (!cache.ok()) return cache.status();
  auto concepts = perception::ConceptStore::Load(dir + "/concepts.json",
                                                 std::make_shared<const perception::ContextCache>(std::move(*cache)));
  if (!concepts.ok()) return concepts.status();
  m->concepts_ = std::make_unique<perception::ConceptStore>(std::move(*concepts));
  GDA_RETURN_IF_ERROR(m->Finish(word_vectors));
  const std::string computed = ContentId(dir);
  m->id_ = manifest.value("id", computed);
  const std::string expected = m->id_.size() == kLegacyIdSize ? LegacyFnvContentId(dir) : computed;
  if (m->id_ != expected) return Status::Corruption(dir + ": files do not match the manifest's content id");
  return m;
}

Result<std::unique_ptr<AgentModel>> AgentModel::FromParts(std::shared_ptr<const world::World> world,
                                                          parser::ParserModel parser_model,
                                                          perception::ConceptStore concepts, AgentConfig config,
                                                          bool word_vectors) {
  std::unique_ptr<AgentModel> m(new AgentModel());
  m->world_ = std::move(world);
  m->parser_model_ = std::move(parser_model);
  m->concepts_ = std::make_unique<perception::ConceptStore>(std::move(concepts));
  m->config_ = std::move(config);
  GDA_RETURN_IF_ERROR(m->Finish(word_vectors));
  return m;
}

Result<parser::ParserModel> AgentModel::CopyParserModel() const { return parser_model_.Clone(); }

Result<std::string> AgentModel::Save(const std::string& dir, const std::string& description,
                                     const nlohmann::json& extra) const {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Status::IoError(dir + ": " + ec.message());
  GDA_RETURN_IF_ERROR(parser_model_.Save(dir + "/parser"));
  GDA_RETURN_IF_ERROR(concepts_->Save(dir + "/concepts.json"));
  {
    std::ofstream config(dir + "/config.json");
    config << config_.ToJson().dump(2) << "\n";
  }
  std::string id = ContentId(dir);
  nlohmann::json manifest = {{"format", kFormat},
                             {"version", kVersion},
                             {"id", id},
                             {"description", description},
                             {"files", std::vector<std::string>(std::begin(kFiles), std::end(kFiles))},
                             {"lexical_entries", lexicon().entries().size()},
                             {"concept_predicates", concepts_->Predicates().size()}};
  for (const auto& [key, value] : extra.items())
    if (!manifest.contains(key)) manifest[key] = value;
  std::ofstream out(dir + "/manifest.json");
  out << manifest.dump(2) << "\n";
  if (!out) return Status::IoError(dir + "/manifest.json: cannot write");
  return id;
}

}  // namespace gda::dialog
