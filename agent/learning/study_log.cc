// The log half of study_log.h: noise removal, the log's line kinds, question
// classification and the turns' JSON. The files half is study_session.cc.
#include "agent/learning/study_log.h"

#include "agent/dialog/roles.h"
#include "agent/learning/python_literal.h"
#include "agent/util/strings.h"

namespace gda::learning {
namespace {

using dialog::DialogInput;
using dialog::DialogOutput;
using dialog::InputKind;
using dialog::Question;
using dialog::QuestionKind;
using dialog::Role;

// What the original's process wrote to stderr into the same file, sometimes in
// the middle of a stdout line (which then goes on on the line after the noise).
constexpr std::string_view kNoiseMarkers[] = {
    "chmod: cannot access '",
    "No handlers could be found for logger",
    "/home/jesse/.local/lib/python",  // a Python warning; its source line follows, indented
};

struct CleanLine {
  int line = 0;
  std::string text;
  bool unterminated = false;  // the file's last line, cut off when the process was killed
};

std::vector<CleanLine> CleanLines(std::string_view text) {
  std::vector<CleanLine> out;
  std::optional<CleanLine> pending;  // a line's head, cut by noise
  bool skip_echo = false;
  int number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    bool terminated = nl != std::string_view::npos;
    std::string_view raw = text.substr(pos, terminated ? nl - pos : std::string_view::npos);
    pos = terminated ? nl + 1 : text.size();
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    if (skip_echo && StartsWith(raw, "  ")) {
      skip_echo = false;
      continue;
    }
    skip_echo = false;
    size_t cut = std::string_view::npos;
    size_t marker = 0;
    for (size_t m = 0; m < std::size(kNoiseMarkers); ++m) {
      size_t at = raw.find(kNoiseMarkers[m]);
      if (at < cut) {
        cut = at;
        marker = m;
      }
    }
    if (cut == std::string_view::npos) {
      CleanLine l = pending ? *pending : CleanLine{number, "", false};
      l.text += std::string(raw);
      l.unterminated = !terminated;
      pending.reset();
      out.push_back(std::move(l));
      continue;
    }
    skip_echo = marker == 2;
    if (cut > 0 || pending) {
      if (!pending) pending = CleanLine{number, "", false};
      pending->text += std::string(raw.substr(0, cut));
    }
  }
  if (pending) {
    pending->unterminated = true;
    out.push_back(std::move(*pending));
  }
  return out;
}

std::string Between(const std::string& s, std::string_view open, std::string_view close, size_t from = 0) {
  size_t a = s.find(open, from);
  if (a == std::string::npos) return "";
  a += open.size();
  size_t b = s.find(close, a);
  if (b == std::string::npos) return "";
  return s.substr(a, b - a);
}

// Non-null string values of a referent dict, by role name.
std::map<Role, std::string> Known(const nlohmann::json& referents) {
  std::map<Role, std::string> known;
  if (!referents.is_object()) return known;
  for (const auto& [k, v] : referents.items()) {
    auto role = dialog::RoleFromName(k);
    if (role && v.is_string() && !v.get<std::string>().empty()) known[*role] = v.get<std::string>();
  }
  return known;
}

Question Confirmation(const std::map<Role, std::string>& known) {
  Question q(QuestionKind::kConfirmRole);
  q.known = known;
  auto action = known.find(Role::kAction);
  std::vector<Role> named;
  for (Role r : {Role::kPatient, Role::kRecipient, Role::kSource, Role::kGoal})
    if (known.count(r)) named.push_back(r);
  if (action != known.end()) {
    bool all = true;
    for (Role r : dialog::RolesOfAction(action->second)) all = all && known.count(r) > 0;
    if (all) {
      q.kind = QuestionKind::kConfirmTask;
      q.role = Role::kAction;
      q.value = action->second;
      return q;
    }
  }
  q.role = named.empty() ? Role::kAction : named.front();
  auto v = known.find(q.role);
  if (v != known.end()) q.value = v->second;
  return q;
}

Question Open(QuestionKind kind, Role role, const std::map<Role, std::string>& known) {
  Question q(kind);
  q.role = role;
  q.known = known;
  return q;
}

bool IsYesNoKind(QuestionKind k) {
  return k == QuestionKind::kConfirmRole || k == QuestionKind::kConfirmTask || k == QuestionKind::kNewWordIsPerceptual ||
         k == QuestionKind::kNewWordSynonym || k == QuestionKind::kConceptYesNo;
}

dialog::Expects ExpectsOf(QuestionKind k) {
  if (k == QuestionKind::kConceptShow) return dialog::Expects::kObject;
  if (k == QuestionKind::kChooseRole) return dialog::Expects::kChoice;
  if (IsYesNoKind(k)) return dialog::Expects::kYesNo;
  return dialog::Expects::kText;
}

// The worker's text as the original printed it: '%s', quotes inside left as they are (not a repr).
std::optional<std::string> Quoted(std::string_view v) {
  if (v.size() < 2 || v.front() != '\'' || v.back() != '\'') return std::nullopt;
  return std::string(v.substr(1, v.size() - 2));
}

// One thing the agent said: its words (tags kept) and the referents printed with them.
struct Say {
  std::string text;
  nlohmann::json referents;
  int line = 0;
};

// The agent's words after an input, as the live agent's DialogOutput: tags
// become role spans, `next` (the question the words end with) gives what the
// agent expects and what it asks about.
DialogOutput Render(const std::vector<Say>& says, const std::optional<Question>& next,
                    const std::optional<RoleValues>& action) {
  DialogOutput out;
  for (const Say& s : says) {
    if (!out.text.empty()) out.text += " ";
    const std::string& t = s.text;
    for (size_t i = 0; i < t.size();) {
      if (t[i] == '<' && i + 2 < t.size() && t[i + 2] == '>' && std::string_view("prsg").find(t[i + 1]) != std::string_view::npos) {
        const std::string close = std::string("</") + t[i + 1] + ">";
        size_t end = t.find(close, i + 3);
        if (end != std::string::npos) {
          const char* role = t[i + 1] == 'p' ? "patient" : t[i + 1] == 'r' ? "recipient" : t[i + 1] == 's' ? "source" : "goal";
          dialog::RoleSpan span;
          span.role = role;
          span.begin = out.text.size();
          out.text += t.substr(i + 3, end - i - 3);
          span.end = out.text.size();
          auto ref = s.referents.is_object() ? s.referents.find(role) : s.referents.end();
          if (s.referents.is_object() && ref != s.referents.end() && ref->is_string()) span.referent = ref->get<std::string>();
          if (!span.referent.empty()) out.spans.push_back(span);
          i = end + close.size();
          continue;
        }
      }
      out.text += t[i++];
    }
  }
  if (action) {
    world::Task task;
    for (const auto& [role, value] : *action) {
      if (role == "action") task.action = value;
      else task.roles[role] = value;
    }
    out.action = task;
    out.done = true;
    out.expects = dialog::Expects::kNothing;
    out.question.kind = "done";
    out.question.task = *action;
    return out;
  }
  if (!next) {
    out.expects = dialog::Expects::kNothing;
    return out;
  }
  out.expects = ExpectsOf(next->kind);
  out.question.kind = dialog::ToString(next->kind);
  out.question.role = dialog::RoleName(next->role);
  out.question.value = next->kind == QuestionKind::kConceptYesNo     ? "oidx_" + std::to_string(next->oidx)
                       : next->kind == QuestionKind::kNewWordSynonym ? next->neighbour
                                                                     : next->value;
  for (const auto& [r, v] : next->known) out.question.task[dialog::RoleName(r)] = v;
  out.question.word = next->word;
  return out;
}

// Builds the dialogs of a log from its lines, in order.
class LogBuilder {
 public:
  explicit LogBuilder(std::string name) : name_(std::move(name)) {}

  Status Line(const CleanLine& l) {
    const std::string& t = l.text;
    if (t == "main: starting init phase dialog...") {
      log_.init_phase = true;
      return Status::Ok();
    }
    if (StartsWith(t, "main: running command dialog")) {
      StartDialog(l.line);
      return Status::Ok();
    }
    if (StartsWith(t, "say_to_user_with_referents: ")) {
      std::string body = t.substr(28);
      size_t brace = body.find('{');
      if (brace == std::string::npos) return Fail(l, "no referents after the agent's words");
      auto dict = ParseWholePythonLiteral(std::string_view(body).substr(brace));
      if (!dict.ok() || !dict->is_object()) return Fail(l, "bad referents: " + (dict.ok() ? "not a dict" : dict.status().message()));
      return AddSay({std::string(Trim(body.substr(0, brace))), *dict, l.line});
    }
    if (StartsWith(t, "say_to_user: ")) return AddSay({t.substr(13), nlohmann::json::object(), l.line});
    if (StartsWith(t, "get_from_user (raw): ")) {
      auto s = Quoted(std::string_view(t).substr(21));
      if (!s) return Fail(l, "raw input is not in quotes");
      raw_ = *s;
      return Status::Ok();
    }
    if (StartsWith(t, "get_from_user (processed): ")) {
      auto s = Quoted(std::string_view(t).substr(27));
      if (!s) return Fail(l, "processed input is not in quotes");
      DialogInput in;
      in.text = raw_ ? *raw_ : *s;
      raw_.reset();
      return AddInput(l, in, *s, Source::kText, -1);
    }
    if (StartsWith(t, "get_oidx_from_user: ")) {
      std::string v(Trim(std::string_view(t).substr(20)));
      DialogInput in;
      if (v == "None") {
        in.kind = InputKind::kNoneOfThem;
      } else if (auto n = ParseInt(v); n && *n >= 0) {
        in.kind = InputKind::kObject;
        in.oidx = *n;
      } else {
        return Fail(l, "object index '" + v + "' is neither a number nor None");
      }
      return AddInput(l, in, "", Source::kObject, -1);
    }
    if (StartsWith(t, "get_from_user_enum: ")) {
      std::string v(Trim(std::string_view(t).substr(20)));
      DialogInput in;
      in.kind = InputKind::kChoice;
      auto n = ParseInt(v);
      if (v != "None" && (!n || *n < 0)) return Fail(l, "choice index '" + v + "' is neither a number nor None");
      if (!n) in.kind = InputKind::kNoneOfThem;
      return AddInput(l, in, "", Source::kEnum, n ? *n : -1);
    }
    if (StartsWith(t, "perform_action: ")) {
      auto dict = ParseWholePythonLiteral(std::string_view(t).substr(16));
      if (!dict.ok() || !dict->is_object()) return Fail(l, "bad action: " + (dict.ok() ? "not a dict" : dict.status().message()));
      RoleValues action;
      for (const auto& [k, v] : dict->items())
        if (v.is_string()) action[k] = v.get<std::string>();
      if (!current_) StartDialog(l.line);
      current_->performed = action;
      return Status::Ok();
    }
    return Status::Ok();  // requests, main: progress lines, tracebacks of the killed process
  }

  ParsedLog Finish(int lines) {
    EndDialog();
    log_.lines = lines;
    return std::move(log_);
  }

 private:
  Status Fail(const CleanLine& l, const std::string& what) const { return Status::AtLine(name_, l.line, what); }

  void StartDialog(int line) {
    EndDialog();
    current_ = LogDialog{};
    current_->line = line;
  }

  Status AddSay(Say s) {
    // The init phase has no dialog markers: each "What should I do?" after an action starts a task.
    if (!current_ || (log_.init_phase && current_->performed && StartsWith(s.text, "What should I do")))
      StartDialog(s.line);
    says_.push_back(std::move(s));
    return Status::Ok();
  }

  enum class Source { kText, kObject, kEnum };  // get_from_user, get_oidx_from_user, get_from_user_enum

  Status AddInput(const CleanLine& l, DialogInput in, const std::string& processed, Source source, int enum_index) {
    if (!current_) StartDialog(l.line);
    StudyTurn turn;
    turn.line = l.line;
    turn.processed = processed;
    turn.enum_index = enum_index;
    // The question is the last thing said that is one; what came before it were prefaces.
    const Say* asked = nullptr;
    std::optional<Question> q;
    for (auto it = says_.rbegin(); it != says_.rend() && !q; ++it) {
      q = ClassifyQuestion(it->text, it->referents, &turn.negative);
      if (q) asked = &*it;
    }
    if (!q && last_question_) {  // asked again without words (or its words were lost)
      q = last_question_->question;
      turn.negative = last_question_->negative;
      turn.question_text = last_question_->question_text;
    } else if (asked) {
      turn.question_text = asked->text;
    }
    if (!q) return Fail(l, "a worker input with no question before it");
    if (source == Source::kEnum) {
      q->kind = QuestionKind::kChooseRole;
    } else if (source == Source::kObject) {
      if (q->kind != QuestionKind::kConceptShow) return Fail(l, "an object pointed at, but the agent asked '" + turn.question_text + "'");
    } else if (IsYesNoKind(q->kind) && (processed == "yes" || processed == "no")) {
      in.kind = processed == "yes" ? InputKind::kYes : InputKind::kNo;
      in.text.clear();
    }
    turn.question = *q;
    turn.input = in;
    CloseSegment(*q);
    current_->turns.push_back(std::move(turn));
    last_question_ = current_->turns.back();
    return Status::Ok();
  }

  // The words said since the last input become the previous turn's output (or
  // the opening); `next` is the question they asked, as the input showed it.
  void CloseSegment(const Question& next) {
    if (current_->turns.empty()) {
      if (!says_.empty()) current_->opening = Render(says_, next, std::nullopt);
    } else {
      StudyTurn& prev = current_->turns.back();
      prev.output = Render(says_, next, std::nullopt);
      ResolveChoice(prev, says_);
    }
    says_.clear();
  }

  // An enumeration answer names its value only through what the agent does next.
  static void ResolveChoice(StudyTurn& turn, const std::vector<Say>& after) {
    if (turn.question.kind != QuestionKind::kChooseRole || turn.input.kind != InputKind::kChoice) return;
    const std::string role = dialog::RoleName(turn.question.role);
    for (const Say& s : after) {
      auto it = s.referents.find(role);
      if (it != s.referents.end() && it->is_string()) {
        turn.input.choice = it->get<std::string>();
        return;
      }
    }
  }

  void EndDialog() {
    if (!current_) return;
    std::vector<Say> rest = std::move(says_);
    says_.clear();
    // The init phase "performs" init_phase: the end of a task, not an action.
    std::optional<RoleValues> action = current_->performed;
    if (action && action->count("action") && action->at("action") == "init_phase") action.reset();
    // Nothing answered the last words: what they asked is read from them alone.
    std::optional<Question> next;
    for (auto it = rest.rbegin(); it != rest.rend() && !next && !action; ++it) {
      bool negative = false;
      next = ClassifyQuestion(it->text, it->referents, &negative);
    }
    if (current_->turns.empty()) {
      if (!rest.empty() || action) current_->opening = Render(rest, next, action);
    } else {
      StudyTurn& last = current_->turns.back();
      last.output = Render(rest, next, action);
      ResolveChoice(last, rest);
      if (action && last.question.kind == QuestionKind::kChooseRole && last.input.choice.empty()) {
        auto v = action->find(dialog::RoleName(last.question.role));
        if (v != action->end()) last.input.choice = v->second;
      }
    }
    log_.dialogs.push_back(std::move(*current_));
    current_.reset();
    last_question_.reset();
  }

  std::string name_;
  ParsedLog log_;
  std::optional<LogDialog> current_;
  std::vector<Say> says_;
  std::optional<std::string> raw_;
  std::optional<StudyTurn> last_question_;
};

}  // namespace

std::optional<Question> ClassifyQuestion(const std::string& text, const nlohmann::json& referents, bool* negative) {
  const std::map<Role, std::string> known = Known(referents);
  *negative = false;
  if (StartsWith(text, "What should I do")) return Open(QuestionKind::kOpenTask, Role::kAction, known);
  if (StartsWith(text, "What's another way you could phrase") || StartsWith(text, "Please rephrase"))
    return Open(QuestionKind::kRephraseTask, Role::kAction, known);
  if (StartsWith(text, "Where should I go")) return Open(QuestionKind::kOpenRole, Role::kGoal, known);
  if (StartsWith(text, "What should I find to deliver") || StartsWith(text, "What should I deliver") ||
      StartsWith(text, "What should I move"))
    return Open(QuestionKind::kOpenRole, Role::kPatient, known);
  if (StartsWith(text, "To whom should I deliver") || StartsWith(text, "Who should receive"))
    return Open(QuestionKind::kOpenRole, Role::kRecipient, known);
  if (StartsWith(text, "Where should I move")) return Open(QuestionKind::kOpenRole, Role::kSource, known);
  if (StartsWith(text, "To where should I move")) return Open(QuestionKind::kOpenRole, Role::kGoal, known);
  if (StartsWith(text, "You want me to ") || StartsWith(text, "I should move ")) return Confirmation(known);
  if (StartsWith(text, "I haven't heard the word '")) {
    Question q(QuestionKind::kNewWordIsPerceptual);
    q.word = Between(text, "word '", "' before");
    return q;
  }
  if (StartsWith(text, "Does '") && text.find("' mean the same thing as '") != std::string::npos) {
    Question q(QuestionKind::kNewWordSynonym);
    size_t mid = text.find("' mean the same thing as '");
    q.word = text.substr(6, mid - 6);
    size_t from = mid + 26;
    size_t end = text.rfind("'?");
    q.neighbour = end != std::string::npos && end >= from ? text.substr(from, end - from) : text.substr(from);
    return q;
  }
  if (StartsWith(text, "Among these nearby objects, could you show me one you ")) {
    Question q(QuestionKind::kConceptShow);
    *negative = text.find("one you could not use the word '") != std::string::npos;
    q.word = Between(text, "the word '", "' when describing");
    q.variant = *negative ? 1 : 0;
    return q;
  }
  if (StartsWith(text, "Would you use the word '")) {
    Question q(QuestionKind::kConceptYesNo);
    q.word = Between(text, "the word '", "' when describing");
    auto p = known.find(Role::kPatient);
    if (p != known.end() && StartsWith(p->second, "oidx_")) q.oidx = ParseInt(p->second.substr(5)).value_or(-1);
    q.known = known;
    return q;
  }
  return std::nullopt;
}

Result<ParsedLog> ParseStudyLog(std::string_view text, const std::string& name) {
  std::vector<CleanLine> lines = CleanLines(text);
  LogBuilder b(name);
  int count = 0;
  for (const CleanLine& l : lines) {
    count = std::max(count, l.line);
    // A cut-off input may hold a cut value ("get_oidx_from_user: 1" of 17): it is dropped.
    if (l.unterminated && StartsWith(l.text, "get_")) continue;
    Status s = b.Line(l);
    if (!s.ok() && !l.unterminated) return s;  // a cut-off last line is dropped
  }
  return b.Finish(count);
}

Result<RoleValues> ParseTaskLine(std::string_view text) {
  RoleValues out;
  std::string_view t = Trim(text);
  if (t.empty()) return out;
  for (const std::string& part : Split(t, ';')) {
    size_t colon = part.find(':');
    if (colon == std::string::npos) return Status::InvalidArgument("'" + part + "' is not role:value");
    std::string role(Trim(std::string_view(part).substr(0, colon)));
    std::string value(Trim(std::string_view(part).substr(colon + 1)));
    if (role != "action" && !dialog::RoleFromName(role)) return Status::InvalidArgument("unknown role '" + role + "'");
    if (value == "None" || value.empty()) continue;
    out[role] = value;
  }
  if (!out.count("action")) return Status::InvalidArgument("no action in '" + std::string(t) + "'");
  return out;
}

nlohmann::json TaskJson(const RoleValues& task) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : task) j[k] = v;
  return j;
}

nlohmann::json OpeningRecord(const DialogOutput& opening) {
  return {{"turn", 0}, {"output", dialog::ToJson(opening)}, {"source", "study"}};
}

nlohmann::json TurnRecord(const StudyTurn& t, int n) {
  nlohmann::json question = t.question.ToJson();
  question["text"] = t.question_text;
  if (t.question.kind == QuestionKind::kConceptShow) question["negative"] = t.negative;
  nlohmann::json labels = nlohmann::json::array(), synonymy = nlohmann::json::array();
  for (const ConceptLabel& l : t.labels) labels.push_back({{"predicate", l.predicate}, {"oidx", l.oidx}, {"label", l.label}});
  for (const SynonymyAnswer& s : t.synonymy)
    synonymy.push_back({{"new_word", s.new_word}, {"neighbor", s.neighbor}, {"answer", s.answer}});
  nlohmann::json j = {{"turn", n},           {"question", question}, {"input", dialog::ToJson(t.input)},
                      {"labels", labels},    {"synonymy", synonymy}, {"output", dialog::ToJson(t.output)},
                      {"source", "study"},   {"log_line", t.line}};
  if (!t.processed.empty()) j["processed"] = t.processed;
  if (t.enum_index >= 0) j["enum_index"] = t.enum_index;
  return j;
}

}  // namespace gda::learning
