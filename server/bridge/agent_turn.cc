#include "server/bridge/agent_turn.h"

#include <cctype>

namespace gda::bridge {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "Robert \"Bob\" Brown" -> Bob; "Dr. Heidi Hughes" -> Heidi; "Peggy Parker, Intern" -> Peggy.
void NamePerson(Person& p) {
  std::string name = p.name.substr(0, p.name.find(','));
  std::string nick;
  if (size_t q = name.find('"'); q != std::string::npos) {
    size_t e = name.find('"', q + 1);
    if (e != std::string::npos) nick = name.substr(q + 1, e - q - 1);
  }
  std::vector<std::string> words;
  std::string word;
  for (char c : name + " ") {
    if (std::isalpha(static_cast<unsigned char>(c))) word += c;
    else if (!word.empty()) words.push_back(word), word.clear();
  }
  if (!words.empty() && (words[0] == "Dr" || words[0] == "Doctor")) words.erase(words.begin());
  p.spoken = !nick.empty() ? nick : words.empty() ? p.id : words[0];
  for (const std::string& w : words) p.words.push_back(Lower(w));
}

}  // namespace

Result<AgentTurn> AgentTurnFromJson(const nlohmann::json& j, int turn) {
  if (!j.is_object() || !j.contains("text") || !j["text"].is_string() || !j.contains("expects") ||
      !j["expects"].is_string())
    return Status::InvalidArgument("agent output needs a string 'text' and 'expects'");
  AgentTurn t;
  t.turn = turn;
  try {
    t.text = j["text"].get<std::string>();
    t.expects = j["expects"].get<std::string>();
    for (const auto& s : j.value("spans", nlohmann::json::array()))
      t.spans.push_back({s.at("role").get<std::string>(), s.at("begin").get<size_t>(), s.at("end").get<size_t>(),
                         s.at("referent").get<std::string>()});
    t.options = j.value("options", std::vector<std::string>{});
    t.objects = j.value("objects", std::vector<int>{});
    t.done = j.value("done", false);
    if (j.contains("action") && j["action"].is_object())
      for (const auto& [k, v] : j["action"].items()) t.action[k] = v.get<std::string>();
    if (j.contains("question") && j["question"].is_object()) t.question_kind = j["question"].value("kind", "");
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("malformed agent output: ") + e.what());
  }
  for (const RoleSpan& s : t.spans)
    if (s.begin > s.end || s.end > t.text.size()) return Status::InvalidArgument("agent output: span outside the text");
  return t;
}

Result<Directory> Directory::FromJson(const nlohmann::json& world) {
  Directory d;
  try {
    for (const auto& p : world.at("people")) {
      Person person{p.at("id").get<std::string>(), p.at("name").get<std::string>(), p.value("office", ""), "", {}};
      NamePerson(person);
      d.people_.push_back(person);
    }
    for (const auto& r : world.at("rooms")) d.rooms_.push_back(r.at("id").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("/api/world: ") + e.what());
  }
  if (d.rooms_.empty()) return Status::InvalidArgument("/api/world lists no rooms");
  return d;
}

const Person* Directory::FindPerson(const std::string& id) const {
  for (const Person& p : people_)
    if (p.id == id) return &p;
  return nullptr;
}

const Person* Directory::OwnerOf(const std::string& room) const {
  for (const Person& p : people_)
    if (p.office == room) return &p;
  return nullptr;
}

bool Directory::HasRoom(const std::string& room) const {
  for (const std::string& r : rooms_)
    if (r == room) return true;
  return false;
}

}  // namespace gda::bridge
