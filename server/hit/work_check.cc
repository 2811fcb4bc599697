#include "server/hit/work_check.h"

namespace gda::hit {

namespace {

std::string Str(const nlohmann::json& j, const char* key) {
  auto it = j.is_object() ? j.find(key) : j.end();
  return j.is_object() && it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

bool IsOnTask(const nlohmann::json& input, const nlohmann::json& previous_output, const nlohmann::json& record,
              std::optional<bool> text_understood) {
  const std::string kind = Str(input, "kind"), expects = Str(previous_output, "expects");
  if (kind == "yes" || kind == "no") return expects == "yes_no";
  // "none of them" is what a script clicks without reading: never on task.
  if (kind == "object") return expects == "object";
  if (kind == "choice") return expects == "choice";
  if (kind != "text") return false;
  // Text counts when the agent made something of it: a reading grounded to a
  // role, a yes/no, or a perceptual word. "asdf" gives none of these.
  if (text_understood) return *text_understood;
  auto u = record.is_object() ? record.find("understanding") : record.end();
  if (!record.is_object() || u == record.end() || !u->is_object()) return false;
  auto bx = u->find("bx");
  if (bx != u->end() && bx->is_object() && !bx->empty()) return true;
  auto yes_no = u->find("yes_no");
  if (yes_no != u->end() && yes_no->is_boolean()) return true;
  auto perceptual = u->find("perceptual_predicates");
  return perceptual != u->end() && perceptual->is_array() && !perceptual->empty();
}

void DialogTally::Add(int turn, const nlohmann::json& input, const nlohmann::json& previous_output,
                      const nlohmann::json& output, const nlohmann::json& record,
                      std::optional<bool> text_understood) {
  if (turn > 0) {
    ++worker_turns;
    if (IsOnTask(input, previous_output, record, text_understood)) ++on_task_turns;
  }
  if (output.is_object())
    if (auto a = output.find("action"); a != output.end() && a->is_object()) action = *a;
}

WorkReport CheckWork(const WorkRule& rule, const std::vector<store::DialogRow>& dialogs,
                     const std::vector<std::vector<store::TurnRow>>& turns) {
  std::vector<DialogTally> tallies(dialogs.size());
  for (size_t i = 0; i < dialogs.size() && i < turns.size(); ++i) {
    const std::vector<store::TurnRow>& ts = turns[i];  // a reference, not a copy
    for (size_t t = 0; t < ts.size(); ++t)
      tallies[i].Add(static_cast<int>(t), ts[t].input, t > 0 ? ts[t - 1].output : nlohmann::json(), ts[t].output,
                     ts[t].record);
  }
  return CheckTalliedWork(rule, dialogs, tallies);
}

WorkReport CheckTalliedWork(const WorkRule& rule, const std::vector<store::DialogRow>& dialogs,
                            const std::vector<DialogTally>& tallies) {
  WorkReport report;
  report.earns_code = !dialogs.empty();
  for (size_t i = 0; i < dialogs.size(); ++i) {
    const store::DialogRow& d = dialogs[i];
    TaskWork w;
    w.position = d.position;
    w.task_type = d.task_type;
    w.status = d.status;
    w.action = nullptr;
    if (i < tallies.size()) {
      w.worker_turns = tallies[i].worker_turns;
      w.on_task_turns = tallies[i].on_task_turns;
      if (tallies[i].action.is_object()) w.action = tallies[i].action;
    }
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
