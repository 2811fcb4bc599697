// Understanding one utterance: parse it (k best), ground every parse, and turn
// the groundings into per-role distributions B_x for the belief update, a
// yes/no reading for confirmations, and the words the lexicon does not know.
// The caller must hold the agent's parse lock (the parser interns categories
// and the grounder reads the shared ontology).
#ifndef GDA_AGENT_DIALOG_UNDERSTANDING_H_
#define GDA_AGENT_DIALOG_UNDERSTANDING_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/dialog/roles.h"
#include "agent/grounding/grounder.h"
#include "agent/parser/cky_parser.h"
#include "agent/parser/parse_cache.h"

namespace gda::dialog {

// Denotations kept per reading: every room of an ambiguous description fits.
inline constexpr int kGroundingsKept = 64;

struct Reading {  // one parse of the utterance and what it grounds to
  std::string category;
  std::string form;
  double score = 0;
  double weight = 0;  // share of the utterance's belief (softmax over scores of readings that ground)
  std::vector<std::pair<std::string, double>> groundings;  // denotations, best first (at most kGroundingsKept)
  // Each role's values over every grounding, not only the kept ones: "take the
  // coke to the pod" moves it from some location, and the first 64 of its 1,040
  // groundings name one source. Not saved: Replay grounds the readings again.
  RoleDistributions roles;
  // What Replay last grounded this reading from: the ontology's size, the role
  // asked, and each concept confidence the grounder asked for with its answer.
  // The grounder reads nothing else that changes during a dialog, so while
  // every answer is the same the groundings would be too and Replay keeps
  // them. Not saved (a restored dialog grounds its readings again).
  struct GroundedFrom {
    bool valid = false;
    size_t ontology_size = 0;
    std::optional<Role> asked_role;
    std::vector<std::pair<std::string, int>> asked;  // (predicate, object), in the order asked
    std::vector<double> answers;
  };
  GroundedFrom grounded_from;
};

// Fills r->groundings (the best kGroundingsKept) and r->roles (from all of them).
void KeepGroundings(const std::vector<grounding::Grounding>& all, const semantics::Ontology& ontology,
                    std::optional<Role> asked_role, Reading* r);

struct Understanding {
  std::vector<std::string> tokens;
  std::vector<std::string> unknown_words;  // tokens with no lexical entry
  std::vector<Reading> readings;
  RoleDistributions bx;           // per mentioned role, values (and ∅ for readings silent on it) summing to 1
  std::optional<bool> yes_no;     // the utterance reads as yes or as no
  std::vector<std::string> perceptual_predicates;  // concept words in the best reading, for on-topic learning
  nlohmann::json ToJson() const;
};

// What a turn's record keeps of an Understanding (its ToJson()), without what
// only the turn itself reads (each reading's roles and grounding provenance):
// the agent keeps this instead of the JSON, which a caller that stores the
// record writes straight to text (the server, store/turn_record.h).
struct UnderstandingRecord {
  struct ReadingRecord {
    std::string category;
    std::string form;
    double score = 0;
    double weight = 0;
    std::vector<std::pair<std::string, double>> groundings;
  };
  std::vector<std::string> tokens;
  std::vector<std::string> unknown_words;
  std::vector<ReadingRecord> readings;
  RoleDistributions bx;
  std::optional<bool> yes_no;
  std::vector<std::string> perceptual_predicates;

  static UnderstandingRecord Of(const Understanding& u);
  nlohmann::json ToJson() const;  // Understanding::ToJson() of the understanding it is of
  // The agent made something of the text: a reading grounded to a role, a yes/no, or a perceptual word.
  bool MadeSomethingOf() const { return !bx.empty() || yes_no.has_value() || !perceptual_predicates.empty(); }
};

struct UnderstandingOptions {
  int k = 5;                             // parses considered
  std::optional<Role> asked_role;        // the role an open question asked about, if any
  // The utterance answers "What should I do?": when some reading is a command
  // (category M) that grounds to an action, readings of other categories (a
  // bare place, "the lab") are dropped rather than sharing the belief; a
  // trained parser scores both close, which left the action unsettled.
  bool command = false;
  const std::vector<parser::LexicalEntry>* extra_entries = nullptr;  // words learned in this dialog
  // Where the grounder records what it asks (a grounder made with this
  // record): each parse's record becomes its reading's grounded_from, so a
  // later Replay keeps the reading while the answers stay the same.
  Reading::GroundedFrom* grounded_from = nullptr;
  // Parses of utterances read before (the agent's; used only without extra_entries).
  parser::ParseCache* parse_cache = nullptr;
};

// Parses and grounds `utterance`. Never fails: an empty or unparseable utterance
// gives an Understanding with no readings.
Understanding Understand(const parser::CkyParser& parser, const grounding::Grounder& grounder,
                         const grounding::KnowledgeBase& kb, const std::string& utterance,
                         const UnderstandingOptions& options);

// B_x from readings: their `roles`, or where a reading has none (a test's,
// a restored state's before Replay) its kept groundings as denotation strings.
RoleDistributions RoleDistributionsOf(const std::vector<Reading>& readings, const semantics::Ontology& ontology,
                                      std::optional<Role> asked_role);

// Splits a denotation string "move(oidx_6, 3414, 3510)" into its head and
// arguments; an atom ("3414") has no arguments.
std::pair<std::string, std::vector<std::string>> SplitDenotation(const std::string& d);

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_UNDERSTANDING_H_
