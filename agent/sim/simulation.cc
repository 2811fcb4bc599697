#include "agent/sim/simulation.h"

#include <chrono>
#include <cstdio>

#include "agent/dialog/task_dialog.h"
#include "agent/sim/simulated_worker.h"
#include "agent/util/proportion.h"
#include "agent/util/strings.h"

namespace gda::sim {

SimulationReport Simulate(const dialog::AgentModel& model, const std::vector<StudyCommand>& commands,
                          const SimulationOptions& options) {
  SimulationReport report;
  for (size_t i = 0; i < commands.size(); ++i) {
    const StudyCommand& command = commands[i];
    DialogOutcome outcome;
    outcome.type = TaskType(command.task);
    dialog::TaskDialog dialog(&model, {options.nearby, options.seed + i, {}, {}});
    SimulatedWorker worker(&model.world(), command, options.worker_model,
                           (options.seed + i) * 0x9E3779B97F4A7C15ULL);
    worker.set_wrong_noes(options.wrong_noes);
    dialog::DialogOutput out = dialog.Open();
    outcome.transcript = "task: " + command.task.ToString() + "\n";
    auto say = [&](const dialog::DialogOutput& o) {
      outcome.transcript += "agent: " + o.text;
      for (const dialog::RoleSpan& s : o.spans) outcome.transcript += " [" + s.role + "=" + s.referent + "]";
      outcome.transcript += "\n";
    };
    say(out);
    while (true) {
      std::optional<dialog::DialogInput> input = worker.Reply(out);
      if (!input) {
        outcome.gave_up = !out.done;
        break;
      }
      auto start = std::chrono::steady_clock::now();
      auto next = dialog.Respond(*input);
      outcome.turn_millis.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      ++outcome.turns;
      outcome.transcript += "worker: " + dialog::ToJson(*input).dump() + "\n";
      if (!next.ok()) {
        outcome.transcript += "error: " + next.status().message() + "\n";
        break;
      }  // the simulator answered out of turn: a bug, counted as a failure
      out = *next;
      say(out);
      const std::string& kind = out.question.kind;
      if (kind == "concept_show" || kind == "concept_yes_no") ++outcome.perception_questions;
      else if (kind != "done") ++outcome.clarification_questions;
    }
    if (out.action) {
      outcome.performed = out.action->ToString();
      outcome.success = outcome.performed == command.task.ToString();
    }
    report.dialogs.push_back(std::move(outcome));
  }
  return report;
}

nlohmann::json SimulationReport::Summary() const {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string type : {"walking", "delivery", "relocation", "all"}) {
    int n = 0, ok = 0, abandoned = 0, acted = 0;
    double clar = 0, perc = 0, turns = 0;
    for (const DialogOutcome& d : dialogs) {
      if (type != "all" && d.type != type) continue;
      ++n;
      abandoned += d.gave_up;
      acted += !d.performed.empty();
      perc += d.perception_questions;
      turns += d.turns;
      if (d.success) {
        ++ok;
        clar += d.clarification_questions;
      }
    }
    if (n == 0) continue;
    auto [low, high] = WilsonInterval(ok, acted);
    out[type] = {{"dialogs", n},
                 {"acted", acted},
                 {"abandoned", abandoned},
                 {"success", acted ? static_cast<double>(ok) / acted : 0.0},
                 {"success_low", low},
                 {"success_high", high},
                 {"success_rate", static_cast<double>(ok) / n},
                 {"clarification_questions", ok ? clar / ok : 0.0},
                 {"perception_questions", perc / n},
                 {"turns", turns / n}};
  }
  return out;
}

std::string SimulationReport::Table() const {
  std::string out =
      "type        dialogs  abandoned  success  95% interval     of all  clarification(successful)  perception  turns\n";
  nlohmann::json s = Summary();
  for (const std::string type : {"walking", "delivery", "relocation", "all"}) {
    if (!s.contains(type)) continue;
    const auto& r = s[type];
    char line[160];
    std::snprintf(line, sizeof line, "%-11s %7d  %9d  %7.3f  [%5.3f, %5.3f]  %6.3f  %25.2f  %10.2f  %5.2f\n",
                  type.c_str(), r["dialogs"].get<int>(), r["abandoned"].get<int>(), r["success"].get<double>(),
                  r["success_low"].get<double>(), r["success_high"].get<double>(), r["success_rate"].get<double>(),
                  r["clarification_questions"].get<double>(),
                  r["perception_questions"].get<double>(), r["turns"].get<double>());
    out += line;
  }
  return out;
}

}  // namespace gda::sim
