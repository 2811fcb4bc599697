#include "server/store/study_import.h"

#include <ctime>
#include <filesystem>
#include <set>
#include <variant>

#include "agent/util/strings.h"
#include "server/store/phase_tables.h"

namespace gda::store {
namespace {

namespace fs = std::filesystem;
using learning::StudyDialog;
using learning::StudySession;
using learning::StudyShape;
using learning::StudyTurn;

// Study text may hold Python byte escapes that are not UTF-8; they become U+FFFD.
std::string Dump(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

SqlValue JsonOrNull(const std::optional<learning::RoleValues>& v) {
  if (!v) return nullptr;
  return Dump(learning::TaskJson(*v));
}

// A study uid is PHP's uniqid(): 8 hex digits of Unix seconds, 5 of microseconds.
std::string UidTime(const std::string& uid) {
  std::time_t t = 0;
  if (uid.size() >= 8) {
    try {
      t = static_cast<std::time_t>(std::stoll(uid.substr(0, 8), nullptr, 16));
    } catch (const std::exception&) {
    }
  }
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S.000Z", &tm);
  return buf;
}

Status EnsurePhase(Database& db, const StudyImportOptions& o, StudyShape shape, const std::string& folder) {
  auto existing = FindPhase(db, o.phase);
  if (!existing.ok()) return existing.status();
  if (*existing) return Status::Ok();
  PhaseRow p;
  p.name = o.phase;
  p.shape = learning::ToString(shape);
  p.split = shape == StudyShape::kInit ? "init" : "train";
  p.nearby = StudyNearbyObjects(folder);
  p.conditions = {{o.condition, o.snapshot}};
  return InsertPhase(db, p);
}

Result<std::set<std::string>> ImportedIds(Database& db, const std::string& prefix) {
  auto st = db.Prepare("SELECT assignment_id FROM assignments WHERE substr(assignment_id, 1, ?) = ?");
  if (!st.ok()) return st.status();
  st->Bind(1, static_cast<int64_t>(prefix.size())).Bind(2, prefix);
  std::set<std::string> out;
  while (st->Step()) out.insert(st->ColumnText(0));
  if (!st->status().ok()) return st->status();
  return out;
}

class SessionWriter {
 public:
  SessionWriter(Database& db, const StudyImportOptions& o, StudyImportCounts& counts) : db_(db), o_(o), counts_(counts) {}

  // Writes one uid; the caller holds the transaction.
  Status Write(const StudySession& s, const std::string& assignment_id, const std::string& imported_from) {
    const std::string when = UidTime(s.uid);
    const std::string worker = "study:" + s.uid;
    GDA_RETURN_IF_ERROR(InsertRows(db_, "INSERT OR IGNORE INTO workers(id, first_seen_at) VALUES ", 2, {worker, when}));
    int done = 0;
    for (const StudyDialog& d : s.dialogs) done += d.status == "done" || d.status == "answered";
    const bool submitted = s.survey.has_value();
    GDA_RETURN_IF_ERROR(InsertRows(
        db_,
        "INSERT INTO assignments(assignment_id, hit_id, worker_id, phase, mode, condition, snapshot_id, seed, stage, "
        "task_index, created_at, submitted_at, imported_from) VALUES ",
        13,
        {assignment_id, std::string(), worker, o_.phase, std::string("mturk"), o_.condition, o_.snapshot, int64_t{0},
         std::string(submitted ? "submitted" : "tasks"), int64_t{done}, when, submitted ? SqlValue(when) : SqlValue(nullptr),
         imported_from}));
    const int64_t assignment = db_.LastInsertId();
    GDA_RETURN_IF_ERROR(InsertRows(
        db_, "INSERT INTO sessions(assignment, remote, user_agent, started_at, ended_at, end_reason) VALUES ", 6,
        {assignment, std::string(), std::string("gda import-study"), when, when, std::string("imported")}));
    const int64_t session = db_.LastInsertId();
    ++counts_.sessions;
    if (!s.dialogs.empty()) GDA_RETURN_IF_ERROR(WriteDialogs(s, assignment, session, when));
    if (s.survey) {
      std::vector<SqlValue> v = {assignment};
      for (const auto& a : s.survey->answers) v.push_back(a ? SqlValue(int64_t{*a}) : SqlValue(nullptr));
      v.push_back(s.survey->comment);
      v.push_back(when);
      GDA_RETURN_IF_ERROR(InsertRows(db_,
                                     "INSERT INTO surveys(assignment, tasks_easy, understood, frustrated, object_qs, "
                                     "use_navigation, use_delivery, use_relocation, comment, submitted_at) VALUES ",
                                     10, v));
      ++counts_.surveys;
    }
    counts_.unattached_labels += static_cast<int64_t>(s.labels_unattached.size());
    counts_.unattached_synonymy += static_cast<int64_t>(s.synonymy_unattached.size());
    return Status::Ok();
  }

 private:
  Status WriteDialogs(const StudySession& s, int64_t assignment, int64_t session, const std::string& when) {
    std::vector<SqlValue> rows;
    for (const StudyDialog& d : s.dialogs) {
      const int stored = static_cast<int>(d.turns.size()) + (d.opening ? 1 : 0);
      const bool started = stored > 0;
      rows.insert(rows.end(), {assignment, int64_t{d.position}, d.task_type, Dump(learning::TaskJson(d.task)), d.status,
                               int64_t{stored}, JsonOrNull(d.chosen),
                               d.command.empty() ? SqlValue(nullptr) : SqlValue(d.command),
                               d.rephrasing.empty() ? SqlValue(nullptr) : SqlValue(d.rephrasing),
                               started ? SqlValue(when) : SqlValue(nullptr), started ? SqlValue(when) : SqlValue(nullptr)});
    }
    GDA_RETURN_IF_ERROR(InsertRows(db_,
                                   "INSERT INTO dialogs(assignment, position, task_type, task, status, turns, chosen, "
                                   "command, rephrasing, started_at, ended_at) VALUES ",
                                   11, rows));
    counts_.dialogs += static_cast<int64_t>(s.dialogs.size());
    // Dialog ids by position, then every turn of the uid in one statement per chunk.
    std::map<int, int64_t> dialog_ids;
    {
      auto st = db_.Prepare("SELECT position, id FROM dialogs WHERE assignment = ?");
      if (!st.ok()) return st.status();
      st->Bind(1, assignment);
      while (st->Step()) dialog_ids[static_cast<int>(st->ColumnInt(0))] = st->ColumnInt(1);
      GDA_RETURN_IF_ERROR(st->status());
    }
    std::vector<SqlValue> turns;
    int64_t turn_count = 0;
    for (const StudyDialog& d : s.dialogs) {
      const int64_t id = dialog_ids[d.position];
      if (d.opening) {
        turns.insert(turns.end(), {id, int64_t{0}, session, nullptr, Dump(dialog::ToJson(*d.opening)),
                                   Dump(learning::OpeningRecord(*d.opening)), when, when});
        ++turn_count;
      }
      for (size_t i = 0; i < d.turns.size(); ++i) {
        const StudyTurn& t = d.turns[i];
        const int n = static_cast<int>(i) + 1;
        turns.insert(turns.end(), {id, int64_t{n}, session, Dump(dialog::ToJson(t.input)), Dump(dialog::ToJson(t.output)),
                                   Dump(learning::TurnRecord(t, n)), when, when});
        ++turn_count;
      }
    }
    if (turns.empty()) return Status::Ok();
    GDA_RETURN_IF_ERROR(InsertRows(
        db_, "INSERT INTO turns(dialog, turn, session, input, output, record, received_at, replied_at) VALUES ", 8, turns));
    counts_.turns += turn_count;
    // Labels and synonymy answers point at their turns' ids.
    std::map<std::pair<int64_t, int>, int64_t> turn_ids;
    {
      auto st = db_.Prepare(
          "SELECT t.dialog, t.turn, t.id FROM turns t JOIN dialogs d ON d.id = t.dialog WHERE d.assignment = ?");
      if (!st.ok()) return st.status();
      st->Bind(1, assignment);
      while (st->Step()) turn_ids[{st->ColumnInt(0), static_cast<int>(st->ColumnInt(1))}] = st->ColumnInt(2);
      GDA_RETURN_IF_ERROR(st->status());
    }
    std::vector<SqlValue> labels, synonymy;
    for (const StudyDialog& d : s.dialogs)
      for (size_t i = 0; i < d.turns.size(); ++i) {
        const int64_t turn = turn_ids[{dialog_ids[d.position], static_cast<int>(i) + 1}];
        for (const auto& l : d.turns[i].labels)
          labels.insert(labels.end(), {turn, l.predicate, int64_t{l.oidx}, int64_t{l.label ? 1 : 0}});
        for (const auto& a : d.turns[i].synonymy)
          synonymy.insert(synonymy.end(), {turn, a.new_word, a.neighbor, int64_t{a.answer ? 1 : 0}});
      }
    if (!labels.empty())
      GDA_RETURN_IF_ERROR(
          InsertRows(db_, "INSERT INTO concept_labels(turn, predicate, oidx, label) VALUES ", 4, labels));
    if (!synonymy.empty())
      GDA_RETURN_IF_ERROR(
          InsertRows(db_, "INSERT INTO synonymy_answers(turn, new_word, neighbor, answer) VALUES ", 4, synonymy));
    counts_.labels += static_cast<int64_t>(labels.size() / 4);
    counts_.synonymy += static_cast<int64_t>(synonymy.size() / 4);
    return Status::Ok();
  }

  Database& db_;
  const StudyImportOptions& o_;
  StudyImportCounts& counts_;
};

}  // namespace

nlohmann::json StudyImportCounts::ToJson() const {
  return {{"sessions", sessions},
          {"dialogs", dialogs},
          {"turns", turns},
          {"labels", labels},
          {"synonymy", synonymy},
          {"surveys", surveys},
          {"skipped_files", skipped_files},
          {"already_imported", already_imported},
          {"unattached_labels", unattached_labels},
          {"unattached_synonymy", unattached_synonymy}};
}

std::string StudyFolderName(const std::string& folder) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) p = fs::path(folder).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::vector<std::string> parts;
  for (const fs::path& part : p) parts.push_back(part.string());
  for (size_t i = parts.size(); i-- > 0;) {
    if (parts[i] != "study" || i + 1 >= parts.size()) continue;
    std::vector<std::string> below(parts.begin() + static_cast<long>(i) + 1, parts.end());
    return Join(below, "/");
  }
  return p.string();
}

std::vector<int> StudyNearbyObjects(const std::string& folder) {
  const std::string name = StudyFolderName(folder);
  if (name.find("fold1") != std::string::npos) return {5, 14, 8, 15, 1, 30, 29, 31};
  if (name.find("fold2") != std::string::npos) return {21, 24, 19, 23, 16, 0, 4, 9};
  return {10, 3, 27, 7, 18, 2, 20, 17};
}

Result<StudyImportCounts> ImportStudyFolders(Database& db, const std::vector<std::string>& folders,
                                             const StudyImportOptions& options, const StudyImportProgress& progress) {
  StudyImportCounts counts;
  struct Folder {
    std::string path, name;
    StudyShape shape;
    std::vector<learning::StudyFiles> files;
  };
  std::vector<Folder> all;
  size_t total = 0;
  for (const std::string& path : folders) {
    auto files = learning::ListStudyFiles(path);
    if (!files.ok()) return files.status();
    total += files->size();
    all.push_back({path, StudyFolderName(path), options.shape.value_or(learning::GuessStudyShape(path)), std::move(*files)});
  }
  if (!all.empty()) GDA_RETURN_IF_ERROR(EnsurePhase(db, options, all.front().shape, all.front().path));
  SessionWriter writer(db, options, counts);
  size_t done = 0;
  for (const Folder& f : all) {
    const std::string prefix = "study:" + f.name + ":";
    auto imported = ImportedIds(db, prefix);
    if (!imported.ok()) return imported.status();
    for (const learning::StudyFiles& files : f.files) {
      if (progress) progress(done, total);
      ++done;
      const std::string assignment_id = prefix + files.uid;
      if (imported->count(assignment_id)) {
        ++counts.already_imported;
        continue;
      }
      auto session = learning::ReadStudySession(files, f.shape);
      if (!session.ok()) {
        ++counts.skipped_files;
        counts.errors.push_back(session.status().message());
        continue;
      }
      GDA_RETURN_IF_ERROR(db.Exec("BEGIN IMMEDIATE"));
      StudyImportCounts before = counts;
      Status s = writer.Write(*session, assignment_id, f.name + "/" + files.uid);
      if (!s.ok()) {
        // The worker's rows go with the transaction; a failed ROLLBACK is
        // reported beside the error, which stays the one that matters.
        Status rollback = db.Exec("ROLLBACK");
        counts = before;
        return Status::IoError(assignment_id + ": " + s.message() +
                               (rollback.ok() ? "" : " (rollback: " + rollback.message() + ")"));
      }
      GDA_RETURN_IF_ERROR(db.Exec("COMMIT"));
    }
  }
  if (progress) progress(done, total);
  return counts;
}

}  // namespace gda::store
