// Reads one worker's conversation from the original studies' files (a condition
// folder's logs/<uid>.log and user_data/<uid>.*) into a StudySession: dialogs
// with the drawn and the performed task, every turn in the live agent's terms
// (the question asked, the worker's DialogInput, the agent's next output), the
// concept labels and synonymy answers attached to the turns that got them, and
// the survey. Pure (files in, values out); thread-safe.
#ifndef GDA_AGENT_LEARNING_STUDY_LOG_H_
#define GDA_AGENT_LEARNING_STUDY_LOG_H_

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/dialog/dialog_io.h"
#include "agent/dialog/question.h"
#include "agent/util/status.h"

namespace gda::learning {

// The HIT a condition folder holds: icra2019 folds walk, deliver, relocate in
// order (paper); v2 one task per worker (random); icra2019/init a command and
// a rephrasing per task, no clarification dialog (init).
enum class StudyShape { kPaper, kRandom, kInit };
const char* ToString(StudyShape shape);  // "paper", "random", "init"
std::optional<StudyShape> StudyShapeFromName(const std::string& name);
// From the folder's path: ".../init" is init, a path through "v2" is random, else paper.
StudyShape GuessStudyShape(const std::string& condition_dir);

using RoleValues = std::map<std::string, std::string>;  // "action" and role -> constant

struct ConceptLabel {
  std::string predicate;
  int oidx = -1;
  bool label = false;
};

struct SynonymyAnswer {
  std::string new_word, neighbor;
  bool answer = false;
};

// One worker input and what the agent said after it.
struct StudyTurn {
  dialog::Question question;     // what the input answered
  bool negative = false;         // concept_show in its "could not use the word" form
  std::string question_text;     // the agent's words, <p>..</p> tags kept
  dialog::DialogInput input;
  std::string processed;         // the original's normalised text of a typed input
  int enum_index = -1;           // get_from_user_enum's N (an index into a list the log does not show)
  dialog::DialogOutput output;   // everything the agent said next; `action` set when it acted
  int line = 0;                  // log line of the input
  std::vector<ConceptLabel> labels;
  std::vector<SynonymyAnswer> synonymy;
};

struct StudyDialog {
  int position = 0;               // 0-based order in the HIT
  int task_number = 0;            // N of <uid>.N.drawn.txt (1 walking, 2 delivery, 3 relocation)
  std::string task_type;          // walking, delivery, relocation
  RoleValues task;                // the drawn task; for init only the action
  std::optional<RoleValues> chosen;  // the task performed (chosen.txt, else the log's perform_action)
  std::string status;             // done, exited; answered for init
  std::optional<dialog::DialogOutput> opening;  // turn 0, when the log has it
  std::vector<StudyTurn> turns;
  std::string command, rephrasing;  // init: the worker's two texts
};

struct StudySurvey {
  std::array<std::optional<int>, 7> answers;  // 0..6 in the order of store::kSurveyItems; nullopt = not asked
  std::string comment;
};

struct StudySession {
  std::string uid;
  StudyShape shape = StudyShape::kPaper;
  std::vector<StudyDialog> dialogs;
  std::optional<StudySurvey> survey;
  std::vector<ConceptLabel> labels_unattached;     // in <uid>.json but no turn in the log to hold them
  std::vector<SynonymyAnswer> synonymy_unattached;
  int log_lines = 0;
  int files = 0;  // files read
};

// The files of one uid in a condition folder (paths; empty when absent).
struct StudyFiles {
  std::string uid;
  std::string log, json, survey;
  std::map<int, std::string> drawn, chosen;  // task number -> path
};

// Every uid of `condition_dir` (logs/*.log and user_data/<uid>.*), sorted by uid.
// NotFound when the folder has neither logs/ nor user_data/.
Result<std::vector<StudyFiles>> ListStudyFiles(const std::string& condition_dir);

// Reads one uid. Errors read "path:line: what is wrong"; nothing is returned then.
Result<StudySession> ReadStudySession(const StudyFiles& files, StudyShape shape);

// The parts, for tests and fuzzing.
struct LogDialog {
  std::optional<dialog::DialogOutput> opening;
  std::vector<StudyTurn> turns;
  std::optional<RoleValues> performed;
  int line = 0;  // where it starts
};
struct ParsedLog {
  bool init_phase = false;
  std::vector<LogDialog> dialogs;
  int lines = 0;
};
// Parses a log's text; `name` prefixes error messages ("name:line: what").
Result<ParsedLog> ParseStudyLog(std::string_view text, const std::string& name);
// "action:walk;goal:3512" (None values dropped); empty text gives an empty map.
Result<RoleValues> ParseTaskLine(std::string_view text);
// Classifies what the agent said into a question (nullopt for prefaces such as
// "Thanks. Now, back to business."); `referents` is the dict printed after it.
std::optional<dialog::Question> ClassifyQuestion(const std::string& text, const nlohmann::json& referents,
                                                 bool* negative);

// The live agent's JSON shapes of an imported turn: ToJson(input), ToJson(output)
// and the record {"turn", "question", "input", "labels", "synonymy", "output", ...}.
nlohmann::json TurnRecord(const StudyTurn& turn, int n);
nlohmann::json OpeningRecord(const dialog::DialogOutput& opening);
nlohmann::json TaskJson(const RoleValues& task);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_STUDY_LOG_H_
