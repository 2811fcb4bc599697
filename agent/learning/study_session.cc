// The files half of study_log.h: which files a uid has, the drawn and chosen
// tasks, <uid>.json's labels and synonymy answers (attached to the turns that
// asked for them), the survey, and the dialogs in HIT order.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/learning/study_log.h"
#include "agent/util/strings.h"

namespace gda::learning {
namespace {

namespace fs = std::filesystem;
using dialog::QuestionKind;

constexpr const char* kTaskTypes[] = {"walking", "delivery", "relocation"};
constexpr const char* kTaskActions[] = {"walk", "bring", "move"};
constexpr const char* kSurveyItems[] = {"tasks_easy",     "understood",   "frustrated",    "object_qs",
                                        "use_navigation", "use_delivery", "use_relocation"};
constexpr int kNearbyObjects = 8;  // objects a shake of the head labels, in every study phase

Result<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ":0: cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Status::IoError(path + ":0: cannot read");
  return ss.str();
}

Result<std::optional<RoleValues>> ReadTaskFile(const std::string& path) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  if (Trim(*text).empty()) return std::optional<RoleValues>();
  auto task = ParseTaskLine(*text);
  if (!task.ok()) return Status::AtLine(path, 1, task.status().message());
  return std::optional<RoleValues>(std::move(*task));
}

Result<StudySurvey> ReadSurvey(const std::string& path) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  std::vector<std::string> lines = Split(*text, '\n');
  StudySurvey s;
  for (int i = 0; i < 7; ++i) {
    if (i >= static_cast<int>(lines.size())) return Status::AtLine(path, i + 1, std::string("missing ") + kSurveyItems[i]);
    const std::string& l = lines[i];
    size_t comma = l.find(',');
    if (comma == std::string::npos || l.substr(0, comma) != kSurveyItems[i])
      return Status::AtLine(path, i + 1, std::string("expected '") + kSurveyItems[i] + ",N', found '" + l + "'");
    std::string_view v = Trim(std::string_view(l).substr(comma + 1));
    if (v.empty()) continue;  // not asked (v2 asks only about the task it gave)
    auto n = ParseInt(v);
    if (!n || *n < 0 || *n > 6) return Status::AtLine(path, i + 1, "answer '" + std::string(v) + "' is not in 0..6");
    s.answers[i] = *n;
  }
  std::vector<std::string> rest(lines.begin() + 7, lines.end());
  while (!rest.empty() && Trim(rest.back()).empty()) rest.pop_back();
  s.comment = Join(rest, "\n");
  return s;
}

struct JsonData {
  std::vector<ConceptLabel> labels;
  std::vector<SynonymyAnswer> synonymy;
};

Result<JsonData> ReadJson(const std::string& path) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  auto fail = [&](const std::string& what) { return Status::AtLine(path, 1, what); };
  if (j.is_discarded()) return fail("not JSON");
  if (!j.is_array() || j.size() < 4) return fail("expected [actions, utterances, labels, synonymy, ...]");
  JsonData out;
  if (!j[2].is_array()) return fail("labels (element 3) is not a list");
  for (const auto& l : j[2]) {
    if (!l.is_array() || l.size() != 3 || !l[0].is_string() || !l[1].is_number_integer() ||
        !(l[2].is_number_integer() || l[2].is_boolean()))
      return fail("a label is not [predicate, oidx, 0|1]: " + l.dump());
    int label = l[2].is_boolean() ? l[2].get<bool>() : l[2].get<int>();
    if (label != 0 && label != 1) return fail("a label is not 0 or 1: " + l.dump());
    out.labels.push_back({l[0].get<std::string>(), l[1].get<int>(), label == 1});
  }
  if (!j[3].is_array()) return fail("synonymy (element 4) is not a list");
  for (const auto& s : j[3]) {
    if (!s.is_array() || s.size() != 3 || !s[0].is_string() || !s[1].is_string() ||
        !(s[2].is_boolean() || s[2].is_number_integer()))
      return fail("a synonymy answer is not [new_word, neighbour, bool]: " + s.dump());
    out.synonymy.push_back({s[0].get<std::string>(), s[1].get<std::string>(),
                            s[2].is_boolean() ? s[2].get<bool>() : s[2].get<int>() != 0});
  }
  return out;
}

// A turn that can hold answers, with room for how many it produced.
struct Slot {
  StudyTurn* turn;
  StudyDialog* dialog;
  int room;
};

// Whether a concept answer could have given `l`: the object pointed at (or
// asked about) and the label its answer implies; a shake of the head labels
// every nearby object. Words may differ: the agent stored a known synonym's
// predicate ('box' asked, 'container' labelled).
bool ConceptFits(const StudyTurn& t, const ConceptLabel& l) {
  using dialog::InputKind;
  if (t.question.kind == QuestionKind::kConceptShow) {
    const bool positive = !t.negative;
    if (t.input.kind == InputKind::kObject) return t.input.oidx == l.oidx && l.label == positive;
    return l.label != positive;  // none of them: the word fits none (or, negated, all)
  }
  if (t.input.kind == InputKind::kYes || t.input.kind == InputKind::kNo)
    return t.question.oidx == l.oidx && l.label == (t.input.kind == InputKind::kYes);
  return t.question.oidx == l.oidx;  // an answer in words: the original read it
}

// Attaches `items` in order: each to the first slot with room that fits, from
// where the last one went (then from the start), preferring one whose word
// matches too; else to the last turn of the dialog where the last one went.
// With no turn at all to hold it, an item is returned.
template <typename Item, typename Fits, typename SameWord, typename Push>
std::vector<Item> Attach(const std::vector<Item>& items, std::vector<Slot> slots, std::vector<StudyDialog>& dialogs,
                         Fits fits, SameWord same_word, Push push) {
  std::vector<Item> unattached;
  size_t at = 0;
  StudyDialog* last_dialog = nullptr;
  for (const Item& item : items) {
    size_t found = slots.size();
    for (int pass = 0; pass < 4 && found == slots.size(); ++pass) {
      const size_t from = pass < 2 ? at : 0;
      const bool word = pass % 2 == 0;
      for (size_t i = from; i < slots.size(); ++i)
        if (slots[i].room > 0 && fits(*slots[i].turn, item) && (!word || same_word(*slots[i].turn, item))) {
          found = i;
          break;
        }
    }
    if (found < slots.size()) {
      push(*slots[found].turn, item);
      --slots[found].room;
      at = found;
      last_dialog = slots[found].dialog;
      continue;
    }
    StudyDialog* d = last_dialog;
    if (!d)
      for (StudyDialog& cand : dialogs)
        if (!cand.turns.empty()) d = &cand;
    if (d && !d->turns.empty()) push(d->turns.back(), item);
    else unattached.push_back(item);
  }
  return unattached;
}

void AttachJson(StudySession& s, const JsonData& data) {
  std::vector<Slot> concept_slots, synonym_slots;
  for (StudyDialog& d : s.dialogs)
    for (StudyTurn& t : d.turns) {
      if (t.question.kind == QuestionKind::kConceptShow)
        concept_slots.push_back({&t, &d, t.input.kind == dialog::InputKind::kObject ? 1 : kNearbyObjects});
      else if (t.question.kind == QuestionKind::kConceptYesNo)
        concept_slots.push_back({&t, &d, 1});
      else if (t.question.kind == QuestionKind::kNewWordSynonym)
        synonym_slots.push_back({&t, &d, 1});
    }
  s.labels_unattached = Attach(
      data.labels, concept_slots, s.dialogs, ConceptFits,
      [](const StudyTurn& t, const ConceptLabel& l) { return t.question.word == l.predicate; },
      [](StudyTurn& t, const ConceptLabel& l) { t.labels.push_back(l); });
  s.synonymy_unattached = Attach(
      data.synonymy, synonym_slots, s.dialogs,
      [](const StudyTurn& t, const SynonymyAnswer& a) {
        using dialog::InputKind;
        return t.input.kind == InputKind::kText || a.answer == (t.input.kind == InputKind::kYes);
      },
      [](const StudyTurn& t, const SynonymyAnswer& a) {
        return t.question.word == a.new_word && t.question.neighbour == a.neighbor;
      },
      [](StudyTurn& t, const SynonymyAnswer& a) { t.synonymy.push_back(a); });
}

}  // namespace

const char* ToString(StudyShape shape) {
  switch (shape) {
    case StudyShape::kPaper: return "paper";
    case StudyShape::kRandom: return "random";
    case StudyShape::kInit: return "init";
  }
  return "?";
}

std::optional<StudyShape> StudyShapeFromName(const std::string& name) {
  for (StudyShape s : {StudyShape::kPaper, StudyShape::kRandom, StudyShape::kInit})
    if (name == ToString(s)) return s;
  return std::nullopt;
}

StudyShape GuessStudyShape(const std::string& condition_dir) {
  fs::path p = fs::path(condition_dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.filename() == "init") return StudyShape::kInit;
  for (const fs::path& part : p)
    if (part == "v2") return StudyShape::kRandom;
  return StudyShape::kPaper;
}

Result<std::vector<StudyFiles>> ListStudyFiles(const std::string& dir) {
  std::map<std::string, StudyFiles> by_uid;
  std::error_code ec;
  bool any = false;
  auto files_of = [&](const std::string& uid) -> StudyFiles& {
    StudyFiles& f = by_uid[uid];
    f.uid = uid;
    return f;
  };
  if (fs::is_directory(dir + "/logs", ec)) {
    any = true;
    for (const auto& e : fs::directory_iterator(dir + "/logs", ec)) {
      std::string name = e.path().filename().string();
      if (EndsWith(name, ".log")) files_of(name.substr(0, name.size() - 4)).log = e.path().string();
    }
    if (ec) return Status::IoError(dir + "/logs: " + ec.message());
  }
  if (fs::is_directory(dir + "/user_data", ec)) {
    any = true;
    for (const auto& e : fs::directory_iterator(dir + "/user_data", ec)) {
      std::string name = e.path().filename().string();
      std::vector<std::string> parts = Split(name, '.');
      if (parts.size() < 2 || parts[0].empty()) continue;
      StudyFiles& f = files_of(parts[0]);
      if (parts.size() == 2 && parts[1] == "json") f.json = e.path().string();
      else if (parts.size() == 3 && parts[1] == "survey" && parts[2] == "txt") f.survey = e.path().string();
      else if (parts.size() == 4 && parts[3] == "txt" && (parts[2] == "drawn" || parts[2] == "chosen")) {
        auto n = ParseInt(parts[1]);
        if (!n || *n < 1 || *n > 3) continue;
        (parts[2] == "drawn" ? f.drawn : f.chosen)[*n] = e.path().string();
      }
    }
    if (ec) return Status::IoError(dir + "/user_data: " + ec.message());
  }
  if (!any) return Status::NotFound(dir + ": neither logs/ nor user_data/ (not a study condition folder)");
  std::vector<StudyFiles> out;
  for (auto& [uid, f] : by_uid) out.push_back(std::move(f));
  return out;
}

Result<StudySession> ReadStudySession(const StudyFiles& files, StudyShape shape) {
  StudySession s;
  s.uid = files.uid;
  s.shape = shape;
  ParsedLog log;
  if (!files.log.empty()) {
    auto text = ReadFile(files.log);
    if (!text.ok()) return text.status();
    auto parsed = ParseStudyLog(*text, files.log);
    if (!parsed.ok()) return parsed.status();
    log = std::move(*parsed);
    s.log_lines = log.lines;
    ++s.files;
  }
  if (log.init_phase) s.shape = shape = StudyShape::kInit;
  // Task numbers: the drawn and chosen files; for paper HITs also the log's dialogs, in order.
  std::map<int, StudyDialog> by_number;
  for (const auto& [n, path] : files.drawn) {
    auto task = ReadTaskFile(path);
    if (!task.ok()) return task.status();
    ++s.files;
    if (*task) by_number[n].task = **task;
  }
  for (const auto& [n, path] : files.chosen) {
    auto task = ReadTaskFile(path);
    if (!task.ok()) return task.status();
    ++s.files;
    by_number[n].chosen = *task;
  }
  std::vector<int> numbers;
  for (const auto& [n, d] : by_number) numbers.push_back(n);
  for (size_t i = 0; i < log.dialogs.size(); ++i) {
    // paper and init: the i-th dialog is task i+1; random: the one task drawn.
    int n = shape == StudyShape::kRandom && numbers.size() == 1 && i == 0 ? numbers[0] : static_cast<int>(i) + 1;
    if (shape == StudyShape::kRandom && !(numbers.size() == 1 && i == 0) && !numbers.empty())
      return Status::AtLine(files.log, log.dialogs[i].line, "a second dialog in a one-task HIT");
    StudyDialog& d = by_number[n];
    LogDialog& ld = log.dialogs[i];
    d.opening = std::move(ld.opening);
    d.turns = std::move(ld.turns);
    if (!d.chosen && ld.performed && ld.performed->count("action") && ld.performed->at("action") != "init_phase") {
      RoleValues performed;
      for (const auto& [k, v] : *ld.performed)
        if (!v.empty()) performed[k] = v;
      d.chosen = performed;
    }
  }
  for (auto& [n, d] : by_number) {
    if (n < 1 || n > 3) return Status::InvalidArgument(files.uid + ": task number " + std::to_string(n) + " is not 1..3");
    d.task_number = n;
    d.task_type = kTaskTypes[n - 1];
    d.position = shape == StudyShape::kRandom ? 0 : n - 1;
    if (d.task.empty()) d.task = {{"action", kTaskActions[n - 1]}};
    if (shape == StudyShape::kInit) {
      d.status = "answered";
      for (const StudyTurn& t : d.turns) {
        if (t.question.kind == QuestionKind::kOpenTask && d.command.empty()) d.command = t.input.text;
        if (t.question.kind == QuestionKind::kRephraseTask && d.rephrasing.empty()) d.rephrasing = t.input.text;
      }
      if (d.command.empty()) d.status = "exited";
    } else {
      d.status = d.chosen ? "done" : "exited";
    }
    s.dialogs.push_back(std::move(d));
  }
  if (shape == StudyShape::kRandom && s.dialogs.size() > 1)
    return Status::InvalidArgument(files.uid + ": " + std::to_string(s.dialogs.size()) + " tasks in a one-task HIT");
  if (!files.json.empty()) {
    auto data = ReadJson(files.json);
    if (!data.ok()) return data.status();
    ++s.files;
    AttachJson(s, *data);
  }
  if (!files.survey.empty()) {
    auto survey = ReadSurvey(files.survey);
    if (!survey.ok()) return survey.status();
    ++s.files;
    s.survey = std::move(*survey);
  }
  return s;
}

}  // namespace gda::learning
