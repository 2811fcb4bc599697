#include "server/hit/work_check.h"

namespace gda::hit {

namespace {

std::string Str(const nlohmann::json& j, const char* key) {
  auto it = j.is_object() ? j.find(key) : j.end();
  return j.is_object() && it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

bool IsOnTask(const nlohmann::json& input, const nlohmann::json& previous_output, const nlohmann::json& record) {
  const std::string kind = Str(input, "kind"), expects = Str(previous_output, "expects");
  if (kind == "yes" || kind == "no") return expects == "yes_no";
  // "none of them" is what a script clicks without reading: never on task.
  if (kind == "object") return expects == "object";
  if (kind == "choice") return expects == "choice";
  if (kind != "text") return false;
  // Text counts when the agent made something of it: a reading grounded to a
  // role, a yes/no, or a perceptual word. "asdf" gives none of these.
  auto u = record.is_object() ? record.find("understanding") : record.end();
  if (!record.is_object() || u == record.end() || !u->is_object()) return false;
  auto bx = u->find("bx");
  if (bx != u->end() && bx->is_object() && !bx->empty()) return true;
  auto yes_no = u->find("yes_no");
  if (yes_no != u->end() && yes_no->is_boolean()) return true;
  auto perceptual = u->find("perceptual_predicates");
  return perceptual != u->end() && perceptual->is_array() && !perceptual->empty();
}

WorkReport CheckWork(const WorkRule& rule, const std::vector<store::DialogRow>& dialogs,
                     const std::vector<std::vector<store::TurnRow>>& turns) {
  WorkReport report;
  report.earns_code = !dialogs.empty();
  for (size_t i = 0; i < dialogs.size(); ++i) {
    const store::DialogRow& d = dialogs[i];
    TaskWork w;
    w.position = d.position;
    w.task_type = d.task_type;
    w.status = d.status;
    w.action = nullptr;
    static const std::vector<store::TurnRow> kNone;
    const std::vector<store::TurnRow>& ts = i < turns.size() ? turns[i] : kNone;  // a reference, not a copy
    for (size_t t = 1; t < ts.size(); ++t) {
      ++w.worker_turns;
      if (IsOnTask(ts[t].input, ts[t - 1].output, ts[t].record)) ++w.on_task_turns;
    }
    for (const store::TurnRow& t : ts)
      if (t.output.is_object() && t.output.contains("action") && t.output["action"].is_object()) w.action = t.output["action"];
    w.action_matches = w.action.is_object() && w.action == d.task;
    const bool reached_action = d.status == "done" && w.action.is_object();
    w.counts = reached_action || d.status == "answered" || w.on_task_turns >= rule.min_on_task_turns;
    report.earns_code = report.earns_code && w.counts;
    report.tasks.push_back(std::move(w));
  }
  return report;
}

Result<std::vector<std::vector<store::TurnRow>>> LoadAllTurns(store::Database& db,
                                                             const std::vector<store::DialogRow>& dialogs) {
  std::vector<std::vector<store::TurnRow>> out;
  for (const store::DialogRow& d : dialogs) {
    auto t = store::LoadTurnsWithStoredRecords(db, d.id);  // IsOnTask reads what the stored form keeps
    if (!t.ok()) return t.status();
    out.push_back(std::move(*t));
  }
  return out;
}

nlohmann::json WorkReport::ToJson(const WorkRule& rule) const {
  nlohmann::json tasks_j = nlohmann::json::array();
  for (const TaskWork& w : tasks)
    tasks_j.push_back({{"position", w.position}, {"task_type", w.task_type}, {"status", w.status},
                       {"worker_turns", w.worker_turns}, {"on_task_turns", w.on_task_turns}, {"action", w.action},
                       {"action_matches", w.action_matches}, {"counts", w.counts}});
  return {{"earns_code", earns_code},
          {"rule", {{"reached_action_or_on_task_turns", rule.min_on_task_turns}}},
          {"tasks", tasks_j}};
}

}  // namespace gda::hit
