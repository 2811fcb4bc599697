#include "agent/dialog/question.h"

namespace gda::dialog {
namespace {

constexpr std::pair<QuestionKind, const char*> kKinds[] = {
    {QuestionKind::kOpenTask, "open_task"},
    {QuestionKind::kRephraseTask, "rephrase_task"},
    {QuestionKind::kOpenRole, "open_role"},
    {QuestionKind::kConfirmRole, "confirm_role"},
    {QuestionKind::kConfirmTask, "confirm_task"},
    {QuestionKind::kChooseRole, "choose_role"},
    {QuestionKind::kNewWordIsPerceptual, "new_word_is_perceptual"},
    {QuestionKind::kNewWordSynonym, "new_word_synonym"},
    {QuestionKind::kConceptShow, "concept_show"},
    {QuestionKind::kConceptYesNo, "concept_yes_no"},
    {QuestionKind::kDone, "done"},
};

// Builds text with role-tagged spans.
class Text {
 public:
  Text& operator<<(const std::string& s) {
    out_.text += s;
    return *this;
  }
  // A phrase standing for a role's value: "this" (an object), "this person", "here"/"there" (rooms),
  // as in the original, so that workers describe what they see rather than copy the agent's words.
  Text& Ref(Role role, const std::string& value, const std::string& phrase) {
    size_t begin = out_.text.size();
    out_.text += phrase;
    out_.spans.push_back({RoleName(role), begin, out_.text.size(), value});
    return *this;
  }
  DialogOutput& out() { return out_; }

 private:
  DialogOutput out_;
};

std::string Get(const std::map<Role, std::string>& m, Role r) {
  auto it = m.find(r);
  return it == m.end() ? "" : it->second;
}

void RefPatient(Text& t, const Question& q) { t.Ref(Role::kPatient, Get(q.known, Role::kPatient), "this"); }
void RefRecipient(Text& t, const Question& q) { t.Ref(Role::kRecipient, Get(q.known, Role::kRecipient), "this person"); }
void RefSource(Text& t, const Question& q) { t.Ref(Role::kSource, Get(q.known, Role::kSource), "here"); }
void RefGoal(Text& t, const Question& q, const char* phrase) { t.Ref(Role::kGoal, Get(q.known, Role::kGoal), phrase); }

void PatientOrSomething(Text& t, const Question& q, bool known) {
  if (known) RefPatient(t, q);
  else t << "something";
}

void OpenRole(Text& t, const Question& q) {
  const std::string action = Get(q.known, Role::kAction);
  bool p = !Get(q.known, Role::kPatient).empty(), r = !Get(q.known, Role::kRecipient).empty();
  bool s = !Get(q.known, Role::kSource).empty(), g = !Get(q.known, Role::kGoal).empty();
  if (q.variant > 0) t << (q.ambiguous ? "I'm not sure which one you mean. " : "Sorry, I didn't understand that. ");
  switch (q.role) {
    case Role::kAction:
      t << "What kind of task is it: should I go somewhere, deliver something to someone, or move something "
           "from one place to another?";
      return;
    case Role::kGoal:
      if (action == "walk") {
        t << (q.variant > 0 ? "Which room should I go to?" : "Where should I go?");
      } else {
        t << "Where should I move ";
        PatientOrSomething(t, q, p);
        if (s) {
          t << " to on its way from ";
          RefSource(t, q);
        }
        t << (s ? "?" : " to?");
      }
      return;
    case Role::kSource:
      t << "Where should I move ";
      PatientOrSomething(t, q, p);
      t << " from on its way to ";
      if (g) RefGoal(t, q, "there");
      else t << "somewhere else";
      t << "?";
      return;
    case Role::kPatient:
      if (action == "bring") {
        t << "What should I deliver";
        if (r) {
          t << " to ";
          RefRecipient(t, q);
        }
      } else {
        t << "What should I move";
        if (s) {
          t << " from ";
          RefSource(t, q);
        }
        if (g) {
          t << " to ";
          RefGoal(t, q, "there");
        }
      }
      t << "?";
      return;
    case Role::kRecipient:
      t << "Who should I deliver ";
      PatientOrSomething(t, q, p);
      t << " to?";
      return;
  }
}

void ConfirmRole(Text& t, const Question& q) {
  const std::string action = Get(q.known, Role::kAction);
  Question v = q;
  v.known[q.role] = q.value;
  switch (q.role) {
    case Role::kAction:
      if (q.value == "walk") t << "You want me to go somewhere?";
      else if (q.value == "bring") t << "You want me to deliver something to someone?";
      else t << "You want me to move something from one place to another?";
      return;
    case Role::kPatient:
      t << (action == "move" ? "You want me to move " : "You want me to deliver ");
      RefPatient(t, v);
      t << "?";
      return;
    case Role::kRecipient:
      t << "You want me to deliver something to ";
      RefRecipient(t, v);
      t << "?";
      return;
    case Role::kSource:
      t << "You want me to move something from ";
      RefSource(t, v);
      t << "?";
      return;
    case Role::kGoal:
      if (action == "walk") {
        t << "You want me to go to ";
        RefGoal(t, v, "here");
      } else {
        t << "You want me to move something to ";
        RefGoal(t, v, "there");
      }
      t << "?";
      return;
  }
}

void Task(Text& t, const Question& q, bool statement) {
  const std::string action = Get(q.known, Role::kAction);
  if (action == "walk") {
    t << (statement ? "I will go to " : "You want me to go to ");
    RefGoal(t, q, statement ? "this room" : "here");
    t << (statement ? "." : " (not manipulate any objects)?");
  } else if (action == "bring") {
    t << (statement ? "I will find " : "You want me to deliver ");
    RefPatient(t, q);
    t << (statement ? " and deliver it to " : " to ");
    RefRecipient(t, q);
    t << (statement ? "." : "?");
  } else {
    t << (statement ? "I will move " : "You want me to move ");
    RefPatient(t, q);
    t << " from ";
    RefSource(t, q);
    t << " to ";
    RefGoal(t, q, "there");
    t << (statement ? "." : " (not give it to someone)?");
  }
}

}  // namespace

const char* ToString(QuestionKind kind) {
  for (const auto& [k, name] : kKinds)
    if (k == kind) return name;
  return "?";
}

std::string Question::Key() const {
  std::string key = std::string(ToString(kind)) + ":" + RoleName(role) + ":" + value + ":" + word + ":" + neighbour +
                    ":" + std::to_string(oidx) + ":" + std::to_string(variant);
  if (kind == QuestionKind::kConfirmTask)
    for (const auto& [r, v] : known) key += ":" + v;
  return key;
}

nlohmann::json Question::ToJson() const {
  nlohmann::json k = nlohmann::json::object();
  for (const auto& [r, v] : known) k[RoleName(r)] = v;
  nlohmann::json j = {{"kind", ToString(kind)}, {"role", RoleName(role)}, {"value", value},     {"known", std::move(k)},
                      {"options", options},    {"word", word},          {"neighbour", neighbour}, {"oidx", oidx},
                      {"objects", objects},    {"variant", variant}};
  if (ambiguous) j["ambiguous"] = true;  // absent otherwise: earlier states read the same
  return j;
}

Result<Question> Question::FromJson(const nlohmann::json& j) {
  Question q;
  try {
    bool found = false;
    for (const auto& [k, name] : kKinds)
      if (j.at("kind") == name) q.kind = k, found = true;
    auto role = RoleFromName(j.at("role").get<std::string>());
    if (!found || !role) return Status::InvalidArgument("question: unknown kind or role");
    q.role = *role;
    q.value = j.at("value").get<std::string>();
    for (const auto& [r, v] : j.at("known").items()) {
      auto kr = RoleFromName(r);
      if (!kr) return Status::InvalidArgument("question: unknown role '" + r + "'");
      q.known[*kr] = v.get<std::string>();
    }
    q.options = j.at("options").get<std::vector<std::string>>();
    q.word = j.at("word").get<std::string>();
    q.neighbour = j.at("neighbour").get<std::string>();
    q.oidx = j.at("oidx").get<int>();
    q.objects = j.at("objects").get<std::vector<int>>();
    q.variant = j.at("variant").get<int>();
    q.ambiguous = j.value("ambiguous", false);
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("question: ") + e.what());
  }
  return q;
}

DialogOutput Render(const Question& q, const std::string& preface) {
  Text t;
  if (!preface.empty()) t << preface << " ";
  DialogOutput& out = t.out();
  out.objects = q.objects;
  switch (q.kind) {
    case QuestionKind::kOpenTask:
      t << "What should I do?";
      break;
    case QuestionKind::kRephraseTask:
      t << "Sorry, I didn't understand that. Could you tell me what to do in another way?";
      break;
    case QuestionKind::kOpenRole:
      OpenRole(t, q);
      break;
    case QuestionKind::kConfirmRole:
      ConfirmRole(t, q);
      out.expects = Expects::kYesNo;
      break;
    case QuestionKind::kConfirmTask:
      Task(t, q, /*statement=*/false);
      out.expects = Expects::kYesNo;
      break;
    case QuestionKind::kChooseRole: {
      Question open = q;
      open.variant = 0;
      t << (q.variant == 1 ? "Which of these do you mean? " : "I'm still not sure. Please pick one from this list. ");
      OpenRole(t, open);
      out.expects = Expects::kChoice;
      out.options = q.options;
      break;
    }
    case QuestionKind::kNewWordIsPerceptual:
      // In plain words, for nouns ("jar") as for adjectives: the paper's "Does it
      // refer to properties of things...?" left workers unsure what a noun was.
      t << "I haven't heard the word '" << q.word
        << "' before. Can it describe an object, the way 'can', 'yellow' or 'heavy' do?";
      out.expects = Expects::kYesNo;
      break;
    case QuestionKind::kNewWordSynonym:
      t << "Does '" << q.word << "' mean the same thing as '" << q.neighbour << "'?";
      out.expects = Expects::kYesNo;
      break;
    case QuestionKind::kConceptShow:
      t << "Among these nearby objects, could you show me one you would use the word '" << q.word
        << "' when describing, or say none of them?";
      out.expects = Expects::kObject;
      break;
    case QuestionKind::kConceptYesNo:
      t << "Would you use the word '" << q.word << "' when describing ";
      t.Ref(Role::kPatient, "oidx_" + std::to_string(q.oidx), "this");
      t << " object?";
      out.expects = Expects::kYesNo;
      break;
    case QuestionKind::kDone:
      Task(t, q, /*statement=*/true);
      out.expects = Expects::kNothing;
      out.done = true;
      break;
  }
  if (q.kind == QuestionKind::kOpenTask || q.kind == QuestionKind::kRephraseTask || q.kind == QuestionKind::kOpenRole)
    out.expects = Expects::kText;
  out.question.kind = ToString(q.kind);
  out.question.role = RoleName(q.role);
  out.question.value = q.kind == QuestionKind::kConceptYesNo   ? "oidx_" + std::to_string(q.oidx)
                       : q.kind == QuestionKind::kNewWordSynonym ? q.neighbour
                                                                 : q.value;
  for (const auto& [r, v] : q.known) out.question.task[RoleName(r)] = v;
  out.question.word = q.word;
  // Spans whose referent is unknown (a role shown only as "something") are dropped.
  std::vector<RoleSpan> spans;
  for (const RoleSpan& s : out.spans)
    if (!s.referent.empty()) spans.push_back(s);
  out.spans = spans;
  return out;
}

}  // namespace gda::dialog
