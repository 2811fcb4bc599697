// What goes into and out of one dialog turn, independent of any transport: the
// worker's input (text, yes/no, an object pointed at, a choice) and the agent's
// output (text with role-tagged spans and their referents, what input it
// expects next, options, and the action performed at the end). Plain values.
#ifndef GDA_AGENT_DIALOG_DIALOG_IO_H_
#define GDA_AGENT_DIALOG_DIALOG_IO_H_

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "agent/world/tasks.h"

namespace gda::dialog {

enum class InputKind { kText, kYes, kNo, kObject, kNoneOfThem, kChoice };

struct DialogInput {
  InputKind kind = InputKind::kText;
  std::string text;    // kText: what the worker typed or said
  int oidx = -1;       // kObject: the object pointed at
  std::string choice;  // kChoice: a constant from DialogOutput::options ("3510", "b", "oidx_6")
};

// What the agent waits for next; a page shows the matching controls.
enum class Expects { kText, kYesNo, kObject, kChoice, kNothing };

// A phrase of the agent's text that stands for a role's value ("<g>here</g>"
// in the original), so a page can highlight it and show its referent's picture.
struct RoleSpan {
  std::string role;      // action, patient, recipient, source, goal
  size_t begin = 0;      // byte offsets into DialogOutput::text
  size_t end = 0;
  std::string referent;  // the constant: "3510", "b", "oidx_6"
};

// What a question is about, for programs (the simulator, the robot bridge, a
// page that shows a picker): its kind ("open_role", "confirm_task", ...), the
// role and value asked about (the neighbour for a synonym question, the object
// for a concept yes/no), the task as the agent has it, the new or concept word.
struct QuestionInfo {
  std::string kind;
  std::string role;
  std::string value;
  std::map<std::string, std::string> task;  // role -> constant, including "action"
  std::string word;
};

struct DialogOutput {
  std::string text;
  std::vector<RoleSpan> spans;
  Expects expects = Expects::kText;
  std::vector<std::string> options;   // kChoice: constants to choose from, ranked by belief
  std::vector<int> objects;           // objects shown with the question (nearby objects, or the one asked about)
  std::optional<world::Task> action;  // set on the last turn: what the agent performs
  bool done = false;
  QuestionInfo question;
};

const char* ToString(InputKind kind);
const char* ToString(Expects expects);

nlohmann::json ToJson(const DialogInput& input);
nlohmann::json ToJson(const DialogOutput& output);
// Reads {"kind": "text"|"yes"|"no"|"object"|"none"|"choice", "text"?, "oidx"?, "choice"?};
// a malformed input gives InvalidArgument saying which field is wrong.
Result<DialogInput> InputFromJson(const nlohmann::json& j);
// An integer JSON value as an int when it is one as sent; nullopt for anything
// else, also an integer beyond int (get<int>() would wrap 2^32 + 6 into 6).
std::optional<int> IntIfFits(const nlohmann::json& j);
Result<DialogOutput> OutputFromJson(const nlohmann::json& j);

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_DIALOG_IO_H_
