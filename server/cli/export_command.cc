// `gda export --format jsonl|csv [--phase P] [--out DIR]`: the study's data as
// files that pandas and the sqlite3 shell read: assignments, dialogs (one per
// task, with the task, what the agent did, the init phase's command and
// rephrasing), turns (input, output, the agent's record, timestamps), concept
// labels, synonymy answers and surveys (Likert 1..7 as the worker saw them;
// stored 0..6). Dialogs carry a success column and the worker's turn count,
// turns the plain text typed and said. JSON columns stay JSON text in CSV.
// Pilot-mode rows are left out unless --include-pilot.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/store_flags.h"
#include "server/store/turn_record.h"

namespace gda::cli {

namespace {

struct Table {
  const char* file;
  const char* sql;  // ?1 is the phase, or NULL for all; ?2 is 1 to keep pilot rows
};

// Each query filters by phase through its assignment.
const Table kTables[] = {
    {"assignments",
     "SELECT a.id, a.assignment_id, a.hit_id, a.worker_id, a.phase, a.mode, a.condition, a.snapshot_id, a.stage, "
     "a.completion_code, a.created_at, a.submitted_at FROM assignments a WHERE (?1 IS NULL OR a.phase = ?1) AND (?2 = 1 OR a.mode <> 'pilot') ORDER BY a.id"},
    // success: 1 the agent performed the drawn task (every role equal, none extra), 0 it
    // performed another, NULL it performed none. worker_turns: inputs (the opening is no turn).
    {"dialogs",
     "SELECT d.id, a.assignment_id, a.worker_id, a.phase, a.condition, d.position, d.task_type, d.task, d.status, "
     "(SELECT COUNT(*) FROM turns t WHERE t.dialog = d.id AND t.turn > 0) AS worker_turns, d.chosen, "
     "CASE WHEN d.chosen IS NULL THEN NULL WHEN (SELECT COUNT(*) FROM json_each(d.task) WHERE value IS NOT NULL) = "
     "(SELECT COUNT(*) FROM json_each(d.chosen) WHERE value IS NOT NULL) AND NOT EXISTS (SELECT 1 FROM "
     "json_each(d.task) k WHERE k.value IS NOT NULL AND json_extract(d.chosen, '$.' || k.key) IS NOT k.value) THEN 1 "
     "ELSE 0 END AS success, d.command, d.rephrasing, d.started_at, d.ended_at FROM dialogs d JOIN assignments a ON "
     "a.id = d.assignment WHERE (?1 IS NULL OR a.phase = ?1) AND (?2 = 1 OR a.mode <> 'pilot') ORDER BY d.id"},
    // worker_text / agent_text: what was typed or done and what the agent said, as plain text.
    {"turns",
     "SELECT t.id, t.dialog, a.assignment_id, d.task_type, t.turn, CASE json_extract(t.input, '$.kind') WHEN 'text' "
     "THEN json_extract(t.input, '$.text') WHEN 'yes' THEN 'yes' WHEN 'no' THEN 'no' WHEN 'none' THEN 'none of them' "
     "WHEN 'object' THEN 'object ' || json_extract(t.input, '$.oidx') WHEN 'choice' THEN 'choice ' || "
     "json_extract(t.input, '$.choice') END AS worker_text, json_extract(t.output, '$.text') AS agent_text, t.input, "
     "t.output, t.record, t.received_at, "
     "t.replied_at, t.agent_ms FROM turns t JOIN dialogs d ON d.id = t.dialog JOIN assignments a ON a.id = "
     "d.assignment WHERE (?1 IS NULL OR a.phase = ?1) AND (?2 = 1 OR a.mode <> 'pilot') ORDER BY t.dialog, t.turn"},
    // What a robot bridge reported it did for a dialog's task (protocol action_result); workers' dialogs have none.
    {"action_results",
     "SELECT r.id, r.dialog, a.assignment_id, d.position, r.outcome, r.steps, r.reported_at FROM action_results r "
     "JOIN dialogs d ON d.id = r.dialog JOIN assignments a ON a.id = d.assignment WHERE (?1 IS NULL OR a.phase = ?1) "
     "AND (?2 = 1 OR a.mode <> 'pilot') ORDER BY r.id"},
    {"concept_labels",
     "SELECT l.id, t.dialog, t.turn, a.assignment_id, l.predicate, l.oidx, l.label FROM concept_labels l JOIN turns t "
     "ON t.id = l.turn JOIN dialogs d ON d.id = t.dialog JOIN assignments a ON a.id = d.assignment WHERE (?1 IS NULL "
     "OR a.phase = ?1) AND (?2 = 1 OR a.mode <> 'pilot') ORDER BY l.id"},
    {"synonymy_answers",
     "SELECT s.id, t.dialog, t.turn, a.assignment_id, s.new_word, s.neighbor, s.answer FROM synonymy_answers s JOIN "
     "turns t ON t.id = s.turn JOIN dialogs d ON d.id = t.dialog JOIN assignments a ON a.id = d.assignment WHERE (?1 "
     "IS NULL OR a.phase = ?1) AND (?2 = 1 OR a.mode <> 'pilot') ORDER BY s.id"},
    {"surveys",
     // Likert answers on the 1..7 scale the worker saw (the store keeps 0..6, as the original files).
     "SELECT a.assignment_id, a.worker_id, a.phase, a.condition, s.tasks_easy + 1 AS tasks_easy, s.understood + 1 AS "
     "understood, s.frustrated + 1 AS frustrated, s.object_qs + 1 AS object_qs, s.use_navigation + 1 AS "
     "use_navigation, s.use_delivery + 1 AS use_delivery, s.use_relocation + 1 AS use_relocation, s.comment, "
     "s.submitted_at FROM surveys s JOIN "
     "assignments a ON a.id = s.assignment WHERE (?1 IS NULL OR a.phase = ?1) AND (?2 = 1 OR a.mode <> 'pilot') ORDER BY a.id"},
};

// A text cell that a spreadsheet would run as a formula (= + - @, or a tab or
// CR before one) gets a leading ' so that it shows as text: a worker's survey
// comment "=HYPERLINK(...)" must not become a live link in surveys.csv.
std::string CsvText(const std::string& s) {
  if (!s.empty() && (s[0] == '=' || s[0] == '+' || s[0] == '-' || s[0] == '@' || s[0] == '\t' || s[0] == '\r'))
    return "'" + s;
  return s;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

class ExportCommand : public Command {
 public:
  std::string Name() const override { return "export"; }
  std::string Synopsis() const override { return "gda export --format jsonl|csv [--phase P] [--out DIR] [--include-pilot]"; }
  std::string Summary() const override { return "export conversations, turns, labels and surveys as JSONL or CSV"; }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("format", &format_, "jsonl (one JSON object a line) or csv (RFC 4180, header row)");
    flags.Add("phase", &phase_, "only this phase (default: all)");
    flags.Add("out", &out_, "folder for <table>.<format> files (created)");
    flags.Add("include-pilot", &include_pilot_, "keep pilot-mode assignments (gda serve --pilot); left out by default");
    store_.Define(flags);
  }

  int Run() override {
    if (format_ != "jsonl" && format_ != "csv") return Fail("--format must be jsonl or csv");
    auto db = store_.Open();
    if (!db.ok()) return Fail(db.status().message());
    std::error_code ec;
    std::filesystem::create_directories(out_, ec);
    if (ec) return Fail("cannot create --out " + out_ + ": " + ec.message());
    for (const Table& t : kTables) {
      auto st = (*db)->Prepare(t.sql);
      if (!st.ok()) return Fail(st.status().message());
      if (phase_.empty()) st->BindNull(1);
      else st->Bind(1, phase_);
      st->Bind(2, static_cast<int64_t>(include_pilot_ ? 1 : 0));
      const std::string path = out_ + "/" + t.file + "." + format_;
      std::ofstream out(path);
      if (!out) return Fail("cannot write " + path);
      int rows = 0;
      bool header = false;
      while (st->Step()) {
        const int n = st->ColumnCount();
        if (format_ == "csv" && !header) {
          for (int c = 0; c < n; ++c) out << (c ? "," : "") << CsvField(st->ColumnName(c));
          out << "\r\n";
          header = true;
        }
        nlohmann::json row = nlohmann::json::object();
        for (int c = 0; c < n; ++c) {
          if (format_ == "csv") {
            // Numbers go as they are (-1 stays a number); text is neutralised.
            const bool number = st->ColumnIsInteger(c) || st->ColumnIsReal(c);
            out << (c ? "," : "")
                << (st->ColumnIsNull(c) ? "" : CsvField(number ? st->ColumnText(c) : CsvText(st->ColumnText(c))));
            continue;
          }
          const std::string name = st->ColumnName(c);
          if (st->ColumnIsNull(c)) row[name] = nullptr;
          else if (st->ColumnIsInteger(c)) row[name] = st->ColumnInt(c);
          else if (st->ColumnIsReal(c)) row[name] = st->ColumnDouble(c);
          else {
            std::string text = st->ColumnText(c);
            // JSON columns become nested JSON in JSONL; other text stays text.
            bool json_column = name == "task" || name == "chosen" || name == "input" || name == "output" || name == "record";
            // A turn's record as readers see it (labels, groundings and defaults written out again).
            auto parsed = name == "record"   ? store::ReadStoredRecord(text, "", "")
                          : name == "output" ? store::ReadStoredOutput(text)
                          : json_column      ? nlohmann::json::parse(text, nullptr, false)
                                             : nlohmann::json();
            row[name] = json_column && !parsed.is_discarded() ? parsed : nlohmann::json(text);
          }
        }
        if (format_ == "csv") out << "\r\n";
        else out << row.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        ++rows;
      }
      if (!st->status().ok()) return Fail(st->status().message());
      std::cout << path << ": " << rows << " rows\n";
    }
    return 0;
  }

 private:
  static int Fail(const std::string& m) {
    std::cerr << "gda export: " << m << "\n";
    return 1;
  }
  std::string format_ = "jsonl", phase_, out_ = "export";
  bool include_pilot_ = false;
  StoreFlags store_;
};

GDA_DEFINE_COMMAND_FACTORY(ExportCommand)

}  // namespace gda::cli
