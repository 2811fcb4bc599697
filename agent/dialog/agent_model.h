// An AgentModel is one agent snapshot loaded into memory: the ontology and
// lexicon, the parser weights, word similarity, the map knowledge base, the
// concept models, and the configuration. It is immutable in use except for
// what dialogs add under parse_mutex() (new words' entries in the shared term
// pool and ontology); dialogs copy the concept store before learning.
// Snapshots on disk are immutable folders named by their content id (64 hex
// digits of SHA-256 over the files; 16-hex FNV ids of older snapshots still load).
#ifndef GDA_AGENT_DIALOG_AGENT_MODEL_H_
#define GDA_AGENT_DIALOG_AGENT_MODEL_H_

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "agent/dialog/agent_config.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/parser/cky_parser.h"
#include "agent/parser/lexicon.h"
#include "agent/parser/parse_cache.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/weights.h"
#include "agent/perception/concept_store.h"
#include "agent/util/status.h"
#include "agent/world/world.h"

namespace gda::dialog {

struct SeedOptions {
  std::string pairs = "parser_init_commands.txt";  // under data/parsing/
  // The study trained 10; with one skip weight for every known word
  // (parser::feature::kSkipKnown) 10 and 20 leave a seed pair short of its gold
  // form, 30 none (the paper's seed lexicon and ours; 0.3 s more).
  int epochs = 30;
  bool word_vectors = true;  // load (or build and cache) the WordNet vectors for unknown words
  // Add the world's names (people's names, nicknames, last names, picture
  // letters, possessives without an apostrophe), its perceptual words and
  // data/parsing/lex_initial.txt to the seed lexicon (and, after the seed
  // parser is trained, data/parsing/lex_after_seed.txt). Off: the paper's Initial
  // agent exactly (`gda snapshot seed --paper`).
  bool world_names = true;

  static SeedOptions WithVectors(bool on) {
    SeedOptions o;
    o.word_vectors = on;
    return o;
  }
};

class AgentModel {
 public:
  static constexpr const char* kFormat = "gda-agent-snapshot";
  static constexpr int kVersion = 1;

  // The Initial agent: seed lexicon (plus the world's names unless
  // options.world_names is off: then exactly the paper's), parser trained on
  // the seed pairs, the seed perceptual predicates with no labels.
  static Result<std::unique_ptr<AgentModel>> BuildSeed(std::shared_ptr<const world::World> world,
                                                       const SeedOptions& options);
  // Loads a snapshot folder written by Save(); a newer format version is refused.
  static Result<std::unique_ptr<AgentModel>> Load(const std::string& dir, std::shared_ptr<const world::World> world,
                                                  bool word_vectors = true);
  // An agent from trained parts (the retraining job's output): the parser
  // model, the concept store and the configuration are taken over.
  static Result<std::unique_ptr<AgentModel>> FromParts(std::shared_ptr<const world::World> world,
                                                       parser::ParserModel parser_model,
                                                       perception::ConceptStore concepts, AgentConfig config,
                                                       bool word_vectors = true);
  // Writes the snapshot (manifest.json, parser/ as a ParserModel, concepts.json,
  // config.json) to `dir` and returns its content id. `extra` keys (the
  // retraining record: parent, phases, counts, validation) join the manifest.
  Result<std::string> Save(const std::string& dir, const std::string& description,
                           const nlohmann::json& extra = nlohmann::json::object()) const;
  // A deep copy of the parser model (lexicon and weights), for retraining.
  Result<parser::ParserModel> CopyParserModel() const;
  // The word vectors unknown words borrow through, or null when none were loaded.
  std::shared_ptr<const parser::WordVectors> word_vectors() const {
    return similarity_ ? similarity_->shared_vectors() : nullptr;
  }

  const std::string& id() const { return id_; }
  const world::World& world() const { return *world_; }
  std::shared_ptr<const world::World> shared_world() const { return world_; }
  const AgentConfig& config() const { return config_; }
  void set_config(AgentConfig c) { config_ = std::move(c); }
  parser::Lexicon& lexicon() const { return *parser_model_.lexicon; }
  const parser::Weights& weights() const { return parser_model_.weights; }
  const parser::CkyParser& parser() const { return *parser_; }
  const parser::SimilarityIndex* similarity() const { return similarity_.get(); }
  const grounding::KnowledgeBase& kb() const { return *kb_; }
  const perception::ConceptStore& concepts() const { return *concepts_; }
  // Words of people's names, which new-word questions skip.
  const std::set<std::string>& name_words() const { return name_words_; }
  perception::ConceptStore& mutable_concepts() { return *concepts_; }
  // Held while parsing and grounding: the parser interns categories and dialogs
  // add new words to the shared ontology and term pool.
  std::mutex& parse_mutex() const { return parse_mutex_; }
  // The parses of utterances this agent has read (parser/parse_cache.h).
  parser::ParseCache& parse_cache() const { return parse_cache_; }
  // Its budget: about 3,000 utterances (a loadtest's 548 real commands and answers held 2.8 MB, 5 KB each).
  static constexpr size_t kParseCacheBytes = 16u << 20;

 private:
  AgentModel() = default;
  Status Finish(bool word_vectors);  // builds parser, similarity, KB from lexicon + weights

  std::shared_ptr<const world::World> world_;
  parser::ParserModel parser_model_;
  std::unique_ptr<parser::SimilarityIndex> similarity_;
  std::unique_ptr<parser::CkyParser> parser_;
  std::unique_ptr<grounding::KnowledgeBase> kb_;
  std::unique_ptr<perception::ConceptStore> concepts_;
  AgentConfig config_;
  std::set<std::string> name_words_;
  std::string id_ = "unsaved";
  mutable std::mutex parse_mutex_;
  mutable parser::ParseCache parse_cache_{kParseCacheBytes};
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_AGENT_MODEL_H_
