// How a turn's research record (the agent's TurnRecord(): the question, the
// understanding with its readings, groundings considered and B_x, the belief
// after, labels, synonymy) is stored: written straight to JSON text without
// building a second tree, without the input and output (the turn's own
// columns hold them), numbers rounded to four significant digits, and the
// belief's and B_x's per-role distributions (value -> mass) shortened: mass
// under kMinMass left out (the largest entry always stays), and the flat
// remainder, a mass that three or more values share, written once as "*":
// every candidate value of the role that is not listed has that mass
// ({"": 0.25, "3514": 0.5096, "*": 0.009615} over the office's 26 rooms).
// Readers put input and output back.
#ifndef GDA_SERVER_STORE_TURN_RECORD_H_
#define GDA_SERVER_STORE_TURN_RECORD_H_

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace gda::store {

// Mass a stored distribution keeps per value: under 1 in 2,000 is noise
// (B_x's 1e-8 tails) that neither the policy nor the learning jobs act on.
constexpr double kMinMass = 0.0005;

// Appends the stored form of `record` to `*out` (cleared first; its capacity is reused).
void WriteStoredRecord(const nlohmann::json& record, std::string* out);
// The same with the "belief" and "understanding" members given as their stored
// text (WriteStoredBelief, WriteStoredUnderstanding) instead of members of
// `record` (one there is ignored); an empty text: the record's member as above.
void WriteStoredRecord(const nlohmann::json& record, std::string_view stored_belief,
                       std::string_view stored_understanding, std::string* out);

// One role of a belief, as the record's "belief" holds it ({"mass": value -> mass,
// "confirmed", "denied", "named"}), for writing it without building its JSON.
struct StoredBeliefRole {
  std::string_view role;
  const std::vector<std::string>* values = nullptr;  // in a map's key order
  const std::vector<double>* mass = nullptr;          // mass[i] of values[i]
  bool confirmed = false;
  const std::set<std::string>* denied = nullptr;    // may be null: none
  const std::vector<std::string>* named = nullptr;  // may be null: none
};
// The stored form of a belief (`*out` cleared first): exactly what
// WriteStoredRecord writes for the "belief" member the JSON of these roles would be.
void WriteStoredBelief(const std::vector<StoredBeliefRole>& roles, std::string* out);

// An understanding of one utterance, as the record's "understanding" holds it
// ({"bx": role -> value -> mass, "perceptual_predicates", "readings":
// [{"category", "form", "groundings": [{"confidence", "denotation"}], "score",
// "weight"}], "tokens", "unknown_words", "yes_no"}), for writing it without its JSON.
struct StoredReading {
  std::string_view category, form;
  double score = 0, weight = 0;
  const std::vector<std::pair<std::string, double>>* groundings = nullptr;  // (denotation, confidence)
};
struct StoredUnderstanding {
  const std::vector<std::string>* tokens = nullptr;
  const std::vector<std::string>* unknown_words = nullptr;
  std::vector<StoredReading> readings;
  std::vector<std::pair<std::string_view, const std::map<std::string, double>*>> bx;  // role name -> distribution
  std::optional<bool> yes_no;
  const std::vector<std::string>* perceptual_predicates = nullptr;
};
// The stored form of an understanding (`*out` cleared first): exactly what
// WriteStoredRecord writes for the "understanding" member its JSON would be.
void WriteStoredUnderstanding(const StoredUnderstanding& u, std::string* out);

// A turn's output (dialog::ToJson(DialogOutput), what the page was sent) as
// stored: the members at their default (no action, not done, no objects,
// options or spans, an empty task, value or word) left out.
void WriteStoredOutput(const nlohmann::json& output, std::string* out);
// The output as it was sent (null for empty or unreadable text).
nlohmann::json ReadStoredOutput(const std::string& stored);

// `s` as a JSON string, appended: escaped, invalid UTF-8 replaced, as the
// service's replies are (for text written without a JSON tree).
void WriteJsonString(std::string_view s, std::string* out);

// The record as a reader wants it: `stored` with "input" and "output" from
// the turn's columns where it lacks them (null input: the opening).
nlohmann::json ReadStoredRecord(const std::string& stored, const std::string& input, const std::string& output);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_TURN_RECORD_H_
