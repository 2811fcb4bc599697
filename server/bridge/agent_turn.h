// What the bridge needs of the server's messages: the agent's output for one
// turn (text, role spans, what it expects, options, objects, the final task)
// and the office directory of /api/world (people's spoken names, offices,
// rooms). Plain values read from the protocol's JSON (server/http/PROTOCOL.md).
#ifndef GDA_SERVER_BRIDGE_AGENT_TURN_H_
#define GDA_SERVER_BRIDGE_AGENT_TURN_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/util/status.h"

namespace gda::bridge {

struct RoleSpan {
  std::string role;
  size_t begin = 0, end = 0;  // UTF-8 byte offsets into AgentTurn::text
  std::string referent;       // "3510", "b", "oidx_6"
};

struct AgentTurn {
  int turn = 0;                 // the turn this output made (0: the opening)
  std::string text;
  std::vector<RoleSpan> spans;
  std::string expects;          // text, yes_no, object, choice, nothing
  std::vector<std::string> options;
  std::vector<int> objects;     // objects shown with the question
  std::map<std::string, std::string> action;  // on the last turn: "action" and its roles
  bool done = false;
  std::string question_kind;
};

// Reads a DialogOutput object; a malformed one gives InvalidArgument.
Result<AgentTurn> AgentTurnFromJson(const nlohmann::json& output, int turn);

struct Person {
  std::string id, name, office;
  std::string spoken;             // what the robot says: the nickname, else the first name
  std::vector<std::string> words; // lower-case words a speaker may use for them
};

// The office as /api/world lists it. Lookups of unknown ids give nullptr.
class Directory {
 public:
  static Result<Directory> FromJson(const nlohmann::json& world);
  const Person* FindPerson(const std::string& id) const;
  const Person* OwnerOf(const std::string& room) const;
  bool HasRoom(const std::string& room) const;
  const std::vector<std::string>& rooms() const { return rooms_; }
  const std::vector<Person>& people() const { return people_; }

 private:
  std::vector<Person> people_;
  std::vector<std::string> rooms_;
};

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_AGENT_TURN_H_
