// A ParserModel is everything a trained parser needs on disk: the ontology
// (which may have grown), the lexicon (seed plus induced entries) and the
// weights, in a directory with a MODEL manifest carrying a magic and a
// version. Load(Save(m)) scores every parse exactly as m does. Owns its parts.
#ifndef GDA_AGENT_PARSER_PARSER_MODEL_H_
#define GDA_AGENT_PARSER_PARSER_MODEL_H_

#include <memory>
#include <string>

#include "agent/parser/lexicon.h"
#include "agent/parser/weights.h"
#include "agent/util/status.h"

namespace gda::parser {

struct ParserModel {
  static constexpr const char* kMagic = "gda-parser-model";
  static constexpr int kVersion = 1;

  // The untrained seed model: data_dir/parsing/ont.lex and lex_bare_nouns.txt
  // with the prior weights.
  static Result<ParserModel> LoadSeed(const std::string& data_dir);
  // Reads a directory written by Save; rejects a newer version clearly.
  static Result<ParserModel> Load(const std::string& dir);
  // Writes MODEL, ontology.lex, lexicon.lex and weights.bin into dir
  // (created if missing).
  Status Save(const std::string& dir) const;
  // Checks the seed resources the Initial agent is built from (ont.lex,
  // lex_bare_nouns.txt, parser_init_commands.txt): every entry and every seed
  // pair's form reads, the lexicon is not empty. Errors read "path:line: what".
  // On success *entries and *pairs (if given) get the counts.
  static Status CheckSeed(const std::string& data_dir, size_t* entries = nullptr, size_t* pairs = nullptr);
  // A deep copy (the lexicon through its text notation, the weights as they are).
  Result<ParserModel> Clone() const;

  std::unique_ptr<Lexicon> lexicon;
  Weights weights;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_PARSER_MODEL_H_
